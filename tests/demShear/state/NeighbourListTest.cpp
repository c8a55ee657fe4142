// The Verlet list in the sheared box: after every step of free streaming at
// a high shear rate (particles crossing the sheared boundary, the offset
// wrapping round the box), every pair within its own interaction range is
// in the list. Checked against all N(N-1)/2 pairs.
#include <gtest/gtest.h>

#include <random>
#include <utility>

#include "../TestSystems.hpp"
#include "state/Box.hpp"
#include "state/NeighbourList.hpp"
#include "state/Particles.hpp"

using namespace demShear;

namespace {

/// pairs (i < j) within a_i + a_j + gapFactor d_ij, by brute force
std::vector<std::pair<std::size_t, std::size_t>> closePairs(const Particles& p,
                                                            const LeesEdwardsBox& box,
                                                            double gapFactor) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      Vec3 rij;
      double dvx;
      box.minimumImage(p.position(i), p.position(j), rij, dvx);
      const double ai = p.radius[i], aj = p.radius[j];
      const double range = ai + aj + gapFactor * 2.0 * ai * aj / (ai + aj);
      if (rij.norm() < range) out.emplace_back(i, j);
    }
  return out;
}

/// The pair (i, j) in row i or in row j (see NeighbourList::holds), or -1
long entry(const NeighbourList& list, std::size_t i, std::size_t j) {
  for (int side = 0; side < 2; ++side, std::swap(i, j))
    for (std::uint32_t k = list.rowStart[i]; k < list.rowStart[i + 1]; ++k)
      if (list.partner[k] == j) return long(k);
  return -1;
}

bool listed(const NeighbourList& list, std::size_t i, std::size_t j) { return entry(list, i, j) >= 0; }

/// listed, and not among the pairs the force loop skips (margin > moved)
bool tested(const NeighbourList& list, std::size_t i, std::size_t j) {
  const long k = entry(list, i, j);
  return k >= 0 && list.margin[std::size_t(k)] <= list.moved();
}

}  // namespace

TEST(NeighbourList, HoldsEveryPairInRangeUnderStrongShear) {
  Particles p;
  const std::size_t n = 400;
  LeesEdwardsBox box;
  box.L = Vec3(7.0, 6.0, 6.5);
  box.gammaDot = 0.5;
  std::mt19937_64 rng(7);
  test::scatter(p, n, box, rng);
  std::uniform_real_distribution<double> vel(-0.3, 0.3);
  for (std::size_t i = 0; i < n; ++i) {
    p.setRadius(i, i % 2 ? 0.5 : 0.7);
    // peculiar velocity plus streaming: free flight crosses the boundaries
    p.vx[i] = box.streaming(p.y[i]) + vel(rng);
    p.vy[i] = vel(rng);
    p.vz[i] = vel(rng);
  }
  NeighbourList list;
  list.gapFactor = 0.05;
  list.cutoff = 1.4 + 0.05 * 0.7;
  list.skin = 0.3;
  const double dt = 0.01;
  long checked = 0, skipped = 0;
  for (int step = 0; step < 1200; ++step) {  // strain 6: the offset wraps round
    box.strain += box.gammaDot * dt;
    for (std::size_t i = 0; i < n; ++i) {
      Vec3 r(p.x[i] + dt * p.vx[i], p.y[i] + dt * p.vy[i], p.z[i] + dt * p.vz[i]);
      box.wrap(r, p.vx[i]);
      p.x[i] = r.x(); p.y[i] = r.y(); p.z[i] = r.z();
    }
    if (list.needsRebuild(p, box, dt)) list.build(p, box);
    for (const auto& [i, j] : closePairs(p, box, list.gapFactor)) {
      ASSERT_TRUE(listed(list, i, j)) << "pair " << i << "," << j << " missing at step " << step;
      ASSERT_TRUE(tested(list, i, j)) << "pair " << i << "," << j << " skipped at step " << step;
      ++checked;
    }
    for (double m : list.margin) skipped += m > list.moved();
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(skipped, 1200 * list.pairs() / 10);  // the force loop is spared a good part
  // the criterion is not rebuilding every step
  EXPECT_LT(list.builds, 600);
  EXPECT_GT(list.builds, 10);
}

TEST(NeighbourList, ListsEachPairWithinItsOwnRange) {
  // small spheres (range 1 d + skin 0.3 d): the pair at 1.2 d is listed, the
  // pair at 1.35 d is not, although the largest range plus skin (1.7 d) covers it
  Particles p;
  p.resize(4);
  for (std::size_t i = 0; i < 4; ++i) p.setRadius(i, 0.5);
  LeesEdwardsBox box;
  box.L = Vec3(10, 10, 10);
  p.x = {1.0, 2.2, 5.0, 6.35};
  p.y = {5.0, 5.0, 5.0, 5.0};
  p.z = {5.0, 5.0, 5.0, 5.0};
  NeighbourList list;
  list.cutoff = 1.4;
  list.skin = 0.3;
  list.build(p, box);
  EXPECT_TRUE(listed(list, 0, 1));
  EXPECT_FALSE(listed(list, 2, 3));
  EXPECT_EQ(list.pairs(), 1u);
}

#ifdef _OPENMP
#include <omp.h>

// The rows are found in parallel and joined in row order: the same list,
// histories carried over included, for any thread count
TEST(NeighbourList, SameListForAnyThreadCount) {
  Particles p;
  LeesEdwardsBox box;
  box.L = Vec3(9.0, 8.0, 8.5);
  box.strain = 0.37;
  std::mt19937_64 rng(3);
  test::scatter(p, 700, box, rng);
  for (std::size_t i = 0; i < p.size(); ++i) p.setRadius(i, i % 3 ? 0.5 : 0.7);
  auto make = [&](int threads) {
    omp_set_num_threads(threads);
    NeighbourList list;
    list.gapFactor = 0.05;
    list.cutoff = 1.4 + 0.05 * 0.7;
    list.build(p, box);
    for (std::size_t k = 0; k < list.pairs(); ++k) list.hx[k] = double(k % 7);  // some history
    Particles moved = p;
    for (std::size_t i = 0; i < p.size(); ++i) moved.x[i] = LeesEdwardsBox::intoBox(p.x[i] + 0.01 * double(i % 5), box.L.x());
    list.build(moved, box);  // carries the history over
    return list;
  };
  const NeighbourList one = make(1), three = make(3);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_GT(one.pairs(), 1000u);
  EXPECT_EQ(one.rowStart, three.rowStart);
  EXPECT_EQ(one.partner, three.partner);
  EXPECT_EQ(one.hx, three.hx);
  EXPECT_EQ(one.workStart, three.workStart);
  EXPECT_EQ(one.margin, three.margin);
}
#endif
