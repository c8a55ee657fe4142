// Shared test set-ups for the demShear tests.
#pragma once

#include <cstdint>
#include <random>

#include "state/Box.hpp"
#include "state/Initialise.hpp"
#include "state/Particles.hpp"

namespace demShear::test {

/// n particles (radius and mass 0 until set) at uniformly random positions in the
/// box, drawn x, y, z particle by particle from rng (overlaps allowed: for
/// list, cell-search and correlation checks, not for dynamics)
inline void scatter(Particles& p, std::size_t n, const LeesEdwardsBox& box, std::mt19937_64& rng) {
  p.resize(n);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = box.L.x() * uniform01(rng);
    p.y[i] = box.L.y() * uniform01(rng);
    p.z[i] = box.L.z() * uniform01(rng);
  }
}

}  // namespace demShear::test
