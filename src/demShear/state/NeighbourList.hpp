// Verlet half neighbour list built from a cell list, for the Lees-Edwards
// box. Each pair is stored once, row by row (CSR), each row in order of the
// pairs' margins to their ranges at the build: in the row of the lower index
// (j > i), except a pair whose particles lie more than half the box apart in
// z (the nearest images across the periodic z boundary), which is in the row
// of the higher index (see holds()). Each pair carries its tangential
// contact history, which survives rebuilds (looked up by the particle ids,
// its sign turned when the pair changes rows) and is dropped when the pair
// leaves the list.
//
// Candidates come from a CellGrid (cells of the largest range plus the
// skin, sheared boundary included).
//
// Rebuild criterion, for the sheared box. Between builds a pair separation
// changes by u_i - u_j (the peculiar displacements, velocity minus the
// streaming velocity gammaDot (y - Ly/2), integrated) plus the affine part
// Delta(strain) * Delta y x-hat, for pairs inside the box and across the
// sheared boundary alike (the image offset moves with the same affine
// flow). A pair that comes within range has |Delta y| < cutoff + skin
// throughout, so no pair can have come within its range unseen while
//     2 max|u| + |Delta strain| (cutoff + skin) < skin.
// (Counting the streaming displacement itself, or rebuilding whenever a
// particle crosses the sheared boundary, would rebuild several times as
// often.) u takes the streaming velocity at the end of the drift, not along
// it: a difference of order gammaDot vy dt^2 per step, far inside the
// factor 2 of the criterion. Each pair is listed within its own range plus
// the skin; `cutoff` (the largest range) only sizes the cells.
//
// The same bound skips pairs in the force loop. Call D the left-hand side
// above, the most any listed pair's separation can have changed since the
// build (kept as its running maximum). A pair whose gap to its range was m
// at the build, r - range = m, cannot be within range while D < m: the
// force loop tests only pairs with m <= D, without loading their positions:
// a row's pairs are sorted by m, so it stops at the first pair with m > D.
// Right after a build that is the interacting pairs alone; all listed pairs
// only when D nears the skin and the list is rebuilt.
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <vector>

#include "Box.hpp"
#include "CellGrid.hpp"
#include "Particles.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace demShear {

class NeighbourList {
 public:
  std::vector<std::uint32_t> rowStart;  ///< pairs of i: [rowStart[i], rowStart[i+1])
  /// Estimated work before row i (cumulative): each listed pair counts 1,
  /// each pair within its interaction range at the build kInteractingWork
  /// more. The force loop splits the rows between threads by it: rows of
  /// large spheres hold more interacting pairs per listed pair than rows of
  /// small ones, so the pair count alone balances badly.
  std::vector<double> workStart;
  static constexpr double kInteractingWork = 5.0;
  std::vector<std::uint32_t> partner;   ///< j of each pair
  /// Squared interaction range of each pair, (a_i + a_j + gapFactor d_ij)^2:
  /// the force loop's test of a listed pair, without a division
  std::vector<double> range2;
  /// Distance of each pair from its range at the build, r - range [d]
  /// (negative: interacting then); ascending within each row
  std::vector<double> margin;
  std::vector<double> hx, hy, hz;       ///< tangential spring history of each pair

  double cutoff = 0.0;  ///< largest interaction range a_i + a_j + hOuter d_ij [d]
  double skin = 0.3;    ///< [d]
  /// A pair is listed when r < a_i + a_j + gapFactor d_ij + skin: its own
  /// range, not the largest one (for small-small pairs in a 1:1.4 mixture
  /// the global range would list about twice the pairs). d_ij = 2 a_i a_j/(a_i + a_j).
  double gapFactor = 0.0;
  long builds = 0;
  /// Changes whenever the pairs may have changed (every build, every
  /// markBuilt), unique among all lists: what a cache of per-pair data keys on
  std::uint64_t generation = 0;

  std::size_t pairs() const noexcept { return partner.size(); }

  /// Is the list tracking the displacements of these n particles (built for them)?
  bool tracks(std::size_t n) const noexcept { return rowStart.size() == n + 1 && ux_.size() == n; }

  /// Add the peculiar displacement of particle i over one step (its velocity
  /// minus the streaming velocity, times dt; or a push) to its displacement
  /// since the build; returns the squared length of that total. Particles
  /// may be done on any thread, each by one.
  double addDisplacement(std::size_t i, double dx, double dy, double dz) noexcept {
    ux_[i] += dx;
    uy_[i] += dy;
    uz_[i] += dz;
    return ux_[i] * ux_[i] + uy_[i] * uy_[i] + uz_[i] * uz_[i];
  }

  /// addDisplacement for particle i moving with its velocity over a step dt
  /// that has just ended: the velocity minus the streaming velocity at its
  /// new height (the affine part is the criterion's strain term)
  double addStep(const Particles& p, const LeesEdwardsBox& box, std::size_t i, double dt) noexcept {
    return addDisplacement(i, dt * (p.vx[i] - box.streaming(p.y[i])), dt * p.vy[i], dt * p.vz[i]);
  }

  /// After a step's addDisplacement of every particle: can a pair have come
  /// within its range unseen? maxU2 is the largest value they returned.
  /// Updates moved().
  bool needsRebuild(std::size_t n, double maxU2, const LeesEdwardsBox& box) noexcept {
    if (!tracks(n)) return true;
    const double affine = std::fabs(box.strain - strain0_) * (cutoff + skin);
    moved_ = std::max(moved_, 2.0 * std::sqrt(maxU2) + affine);
    return moved_ >= skin;
  }

  /// The most a listed pair's separation can have changed since the build
  /// (the running maximum of the rebuild bound) [d]: pairs with
  /// margin > moved() are out of range
  double moved() const noexcept { return moved_; }

  /// Advance the displacements since the build by one step dt from the
  /// velocities (call after the drift) and say whether the list must be
  /// rebuilt (the integrator does the same inside its drift)
  bool needsRebuild(const Particles& p, const LeesEdwardsBox& box, double dt) {
    if (!tracks(p.size())) return true;
    double maxU2 = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) maxU2 = std::max(maxU2, addStep(p, box, i, dt));
    return needsRebuild(p.size(), maxU2, box);
  }

  /// Does row i hold the pair (i, j)? The lower index's row, but across the
  /// periodic z boundary the higher index's: with the particles numbered by
  /// cell, z slowest, and the force loop's rows split between threads in
  /// order, two threads' halves of the box meet along the middle plane and
  /// the z boundary, and each thread then holds the pairs across one of
  /// them (rather than the lower half all of both: the pairs whose partner
  /// data must come from the other core)
  static bool holds(std::size_t i, std::size_t j, double zi, double zj, double Lz) noexcept {
    const bool across = std::fabs(zi - zj) > 0.5 * Lz;
    return across ? j < i : j > i;
  }

  /// Build from the current positions. The rows are found in parallel (an
  /// even split of the particles between the threads) and joined in row
  /// order: the list does not depend on the thread count.
  void build(const Particles& p, const LeesEdwardsBox& box) {
    const std::size_t n = p.size();
    const CellGrid grid(p, box, cutoff + skin);

    // old pairs, to carry the contact history over
    std::vector<std::uint32_t> oldStart, oldPartner;
    std::vector<double> ohx, ohy, ohz;
    oldStart.swap(rowStart);
    oldPartner.swap(partner);
    ohx.swap(hx);
    ohy.swap(hy);
    ohz.swap(hz);
    const bool haveOld = oldStart.size() == n + 1;

    rowStart.assign(n + 1, 0);
    std::vector<double> rowWork(n);
    struct Rows {
      std::vector<std::uint32_t> partner;
      std::vector<double> margin, range2, hx, hy, hz;
    };
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    std::vector<Rows> parts(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
    {
      int t = 0;
#ifdef _OPENMP
      t = omp_get_thread_num();
#endif
      Rows& mine = parts[std::size_t(t)];
      std::vector<std::size_t> cells;
      std::vector<std::tuple<double, std::uint32_t, double>> row;  // (margin, j, range)
      const std::size_t first = n * std::size_t(t) / std::size_t(threads);
      const std::size_t last = n * std::size_t(t + 1) / std::size_t(threads);
      for (std::size_t i = first; i < last; ++i) {
        row.clear();
        std::size_t interacting = 0;
        const double zi = p.z[i], Lz = box.L.z();
        auto mineToHold = [&](std::size_t j) { return holds(i, j, zi, p.z[j], Lz); };
        grid.forEachCandidate(p, box, i, cells, mineToHold, [&](std::size_t j, const Vec3& rij) {
          const double range = pairRange(p, i, j);
          const double r2 = rij.squaredNorm();
          if (r2 < (range + skin) * (range + skin)) row.emplace_back(rij.norm() - range, std::uint32_t(j), range);
          if (r2 < range * range) ++interacting;
        });
        // nearest to their range first: the force loop stops at the first
        // pair it may skip (margin > moved())
        std::sort(row.begin(), row.end());
        for (const auto& [m, j, range] : row) {
          mine.partner.push_back(j);
          mine.margin.push_back(m);
          mine.range2.push_back(range * range);
          // history carried over for pairs in range; out of range the force
          // loop skips the pair until it may be back, so it is dropped here,
          // as the loop would
          double h0 = 0.0, h1 = 0.0, h2 = 0.0;
          if (haveOld && m <= 0.0) {
            // in row i as before, or in row j when a particle crossed the z
            // boundary since: i and j swap roles, and the spring (the
            // tangential displacement of i's surface against j's) turns sign
            auto find = [&](std::size_t row, std::size_t other) -> std::ptrdiff_t {
              auto b = oldPartner.begin() + oldStart[row], e = oldPartner.begin() + oldStart[row + 1];
              auto it = std::find(b, e, std::uint32_t(other));  // rows are short
              return it == e ? -1 : it - oldPartner.begin();
            };
            std::ptrdiff_t k = find(i, j);
            double sign = 1.0;
            if (k < 0) {
              k = find(j, i);
              sign = -1.0;
            }
            if (k >= 0) {
              h0 = sign * ohx[std::size_t(k)];
              h1 = sign * ohy[std::size_t(k)];
              h2 = sign * ohz[std::size_t(k)];
            }
          }
          mine.hx.push_back(h0);
          mine.hy.push_back(h1);
          mine.hz.push_back(h2);
        }
        rowStart[i + 1] = std::uint32_t(row.size());
        rowWork[i] = double(row.size()) + kInteractingWork * double(interacting);
      }
    }
    // row counts to offsets, and the parts joined in row order
    workStart.assign(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      rowStart[i + 1] += rowStart[i];
      workStart[i + 1] = workStart[i] + rowWork[i];
    }
    for (auto* v : {&margin, &range2, &hx, &hy, &hz}) v->resize(rowStart[n]);
    partner.resize(rowStart[n]);
#pragma omp parallel for schedule(static, 1) num_threads(threads)
    for (int t = 0; t < threads; ++t) {
      const Rows& part = parts[std::size_t(t)];
      const std::size_t at = rowStart[n * std::size_t(t) / std::size_t(threads)];
      std::copy(part.partner.begin(), part.partner.end(), partner.begin() + long(at));
      std::copy(part.margin.begin(), part.margin.end(), margin.begin() + long(at));
      std::copy(part.range2.begin(), part.range2.end(), range2.begin() + long(at));
      std::copy(part.hx.begin(), part.hx.end(), hx.begin() + long(at));
      std::copy(part.hy.begin(), part.hy.end(), hy.begin() + long(at));
      std::copy(part.hz.begin(), part.hz.end(), hz.begin() + long(at));
    }
    markBuilt(p, box);
    ++builds;
  }

  /// Take the current state as the reference of the rebuild criterion and
  /// of the margins (a list read back from a checkpoint was built at exactly
  /// this state)
  void markBuilt(const Particles& p, const LeesEdwardsBox& box) {
    ux_.assign(p.size(), 0.0);
    uy_.assign(p.size(), 0.0);
    uz_.assign(p.size(), 0.0);
    strain0_ = box.strain;
    moved_ = 0.0;
    generation = nextGeneration();
  }

  /// Interaction range of a pair: a_i + a_j + gapFactor d_ij
  double pairRange(const Particles& p, std::size_t i, std::size_t j) const noexcept {
    const double ai = p.radius[i], aj = p.radius[j];
    return ai + aj + gapFactor * reducedDiameter(ai, aj);
  }

 private:
  static std::uint64_t nextGeneration() noexcept {
    static std::atomic<std::uint64_t> last{0};
    return ++last;
  }
  std::vector<double> ux_, uy_, uz_;  ///< peculiar displacements since the build [d]
  double strain0_ = 0.0;
  double moved_ = 0.0;  ///< see moved()
};

}  // namespace demShear
