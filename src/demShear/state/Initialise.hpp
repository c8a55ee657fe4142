// Initial states: N bidisperse spheres (diameters 1 and sizeRatio, about
// equal total volume of each size) at random positions in a cubic box of
// volume fraction phi, made non-overlapping by growth: the radii are scaled
// up from half their size in steps, and after each step overlapping pairs
// are pushed apart (Jacobi sweeps) until the largest overlap is below
// 1e-3 d. Above random close packing (about 0.65 for this mixture) overlaps
// cannot all be removed; the state keeps the smallest it reached and the
// contact springs carry it from there. Reproducible from the seed.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>

#include "Box.hpp"
#include "CellGrid.hpp"
#include "NeighbourList.hpp"
#include "Particles.hpp"

namespace demShear {

/// Deterministic uniform double in [0, 1) from a 64-bit generator
inline double uniform01(std::mt19937_64& g) { return double(g() >> 11) * 0x1.0p-53; }

struct InitialState {
  double maxOverlap = 0.0;  ///< largest overlap left [d]
};

/// Number the particles cell by cell (cells of about 2 d, z, y, x order):
/// neighbours sit close in memory, and the threads' row ranges of the force
/// loop each hold a slab of the box with both sizes mixed (numbered by size,
/// the rows of the large spheres, with more interacting pairs, would fall to
/// one thread).
inline void sortSpatially(Particles& p, const LeesEdwardsBox& box) {
  const CellGrid grid(p, box, 2.0);
  std::vector<std::size_t> order;
  order.reserve(p.size());
  for (std::size_t c = 0; c < grid.cells(); ++c) order.insert(order.end(), grid.begin(c), grid.end(c));
  p.permute(order);
}

inline InitialState initialise(Particles& p, LeesEdwardsBox& box, std::size_t n, double phi,
                               double sizeRatio, std::uint64_t seed) {
  if (n < 2) throw std::invalid_argument("particles must be >= 2, got " + std::to_string(n));
  if (!(phi > 0.0 && phi < 0.74))
    throw std::invalid_argument("phi must lie in (0, 0.74) (0.74 is the densest packing of spheres), got " +
                                std::to_string(phi));
  // equal volumes: N_small * 1 = N_large * ratio^3
  const double r3 = sizeRatio * sizeRatio * sizeRatio;
  const std::size_t nLarge = std::size_t(std::llround(double(n) / (1.0 + r3)));
  p.resize(n);
  std::mt19937_64 rng(seed);
  for (std::size_t i = 0; i < n; ++i) p.setRadius(i, i < n - nLarge ? 0.5 : 0.5 * sizeRatio);
  const double L = std::cbrt(p.solidVolume() / phi);
  box.L = Vec3(L, L, L);
  box.strain = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i] = L * uniform01(rng);
    p.y[i] = L * uniform01(rng);
    p.z[i] = L * uniform01(rng);
  }

  std::vector<double> target = p.radius;
  NeighbourList list;
  list.skin = 0.1;  // rebuilt when the pushes since the build could reach it (NeighbourList's criterion)
  std::vector<double> dx(n), dy(n), dz(n);
  double maxOverlap = 0.0;
  for (double scale = 0.5;; scale = std::min(1.0, scale + 0.02)) {
    for (std::size_t i = 0; i < n; ++i) p.radius[i] = scale * target[i];
    list.cutoff = 2.0 * scale * 0.5 * sizeRatio;
    bool rebuild = true;  // the radii changed
    for (int sweep = 0; sweep < (scale < 1.0 ? 50 : 2000); ++sweep) {
      if (rebuild) list.build(p, box);
      std::fill(dx.begin(), dx.end(), 0.0);
      std::fill(dy.begin(), dy.end(), 0.0);
      std::fill(dz.begin(), dz.end(), 0.0);
      maxOverlap = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        for (std::uint32_t k = list.rowStart[i]; k < list.rowStart[i + 1]; ++k) {
          const std::size_t j = list.partner[k];
          Vec3 rij;
          double dvx;
          box.minimumImage(p.position(i), p.position(j), rij, dvx, 0.0);
          const double r = rij.norm();
          const double ov = p.radius[i] + p.radius[j] - r;
          if (ov <= 0.0 || r == 0.0) continue;
          maxOverlap = std::max(maxOverlap, ov);
          const Vec3 push = (0.5 * 0.5 * ov / r) * rij;  // half of each share: damped
          dx[i] += push.x(); dy[i] += push.y(); dz[i] += push.z();
          dx[j] -= push.x(); dy[j] -= push.y(); dz[j] -= push.z();
        }
      }
      if (maxOverlap < 1e-3) break;
      double maxu2 = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        Vec3 r(p.x[i] + dx[i], p.y[i] + dy[i], p.z[i] + dz[i]);
        double vx = 0.0;
        box.wrap(r, vx);
        p.x[i] = r.x(); p.y[i] = r.y(); p.z[i] = r.z();
        maxu2 = std::max(maxu2, list.addDisplacement(i, dx[i], dy[i], dz[i]));
      }
      rebuild = list.needsRebuild(n, maxu2, box);  // the box is not sheared: pushes only
    }
    if (scale >= 1.0) break;
  }
  p.radius = target;
  sortSpatially(p, box);
  return {maxOverlap};
}

}  // namespace demShear
