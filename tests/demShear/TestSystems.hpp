// Shared test set-ups for the demShear tests.
#pragma once

#include <cstdint>
#include <random>

#include "state/Box.hpp"
#include "state/Initialise.hpp"
#include "state/Particles.hpp"

namespace demShear::test {

/// Every particle at a uniformly random position in the box, drawn x, y, z
/// particle by particle from rng (overlaps allowed: for list, cell-search and
/// correlation checks, not for dynamics)
inline void scatter(Particles& p, const LeesEdwardsBox& box, std::mt19937_64& rng) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = box.L.x() * uniform01(rng);
    p.y[i] = box.L.y() * uniform01(rng);
    p.z[i] = box.L.z() * uniform01(rng);
  }
}

}  // namespace demShear::test
