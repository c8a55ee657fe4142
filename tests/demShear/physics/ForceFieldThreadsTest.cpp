// The thread split of the force loop and of the implicit damper sweep: the
// thread count changes the forces only in the order of floating-point sums,
// and the dampers not at all (every particle sees the same sequence of
// updates). Three threads: particles split unevenly, partners of one
// thread's rows in another thread's particles, fewer damper slabs per colour
// than threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "physics/ForceField.hpp"
#include "physics/Integrator.hpp"
#include "state/Initialise.hpp"

#ifdef _OPENMP
#include <omp.h>

using namespace demShear;

namespace {

struct DenseShear {
  Particles p;
  LeesEdwardsBox box;
  ForceField ff;
  NeighbourList list;
  double dt = 0.0;
  DenseShear() {
    initialise(p, box, 600, 0.58, 1.4, 11);
    box.gammaDot = 1e-2;
    box.strain = 0.3;
    std::mt19937_64 rng(4);
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.vx[i] = box.streaming(p.y[i]) + 0.02 * (uniform01(rng) - 0.5);
      p.vy[i] = 0.02 * (uniform01(rng) - 0.5);
      p.vz[i] = 0.02 * (uniform01(rng) - 0.5);
      p.wz[i] = 0.05 * (uniform01(rng) - 0.5);
    }
    // squeezed a little: contacts as well as lubricated gaps
    for (std::size_t i = 0; i < p.size(); ++i) p.setRadius(i, 1.003 * p.radius[i]);
    ff.withLubrication = true;
    ff.implicitNormalLubrication = true;
    ff.lubrication.etaF = 2.15e-3;
    ff.contact.kt = 2.0 / 7.0;
    ff.contact.friction = 1.0;
    dt = stableTimeStep(p, ff, 0.1);
    list.cutoff = ff.range(0.7);
    list.gapFactor = ff.gapFactor();
    list.skin = 0.3;
    list.build(p, box);
  }
};

}  // namespace

TEST(ForceField, ThreadsChangeForcesOnlyByRoundOffAndDampersNotAtAll) {
  DenseShear one, three;
  omp_set_num_threads(1);
  const PairSums s1 = one.ff.compute(one.p, one.box, one.list, one.dt, true);
  omp_set_num_threads(3);
  const PairSums s3 = three.ff.compute(three.p, three.box, three.list, three.dt, true);
  ASSERT_GT(s1.contacts, 50);
  ASSERT_GT(s1.lubricated, 200);
  EXPECT_EQ(s3.contacts, s1.contacts);
  EXPECT_EQ(s3.lubricated, s1.lubricated);
  double fMax = 0.0;
  for (double f : one.ff.fx) fMax = std::max(fMax, std::fabs(f));
  ASSERT_GT(fMax, 0.0);
  const std::vector<double>* a[6] = {&one.ff.fx, &one.ff.fy, &one.ff.fz, &one.ff.tx, &one.ff.ty, &one.ff.tz};
  const std::vector<double>* b[6] = {&three.ff.fx, &three.ff.fy, &three.ff.fz,
                                     &three.ff.tx, &three.ff.ty, &three.ff.tz};
  for (int c = 0; c < 6; ++c)
    for (std::size_t i = 0; i < one.p.size(); ++i)
      ASSERT_NEAR((*b[c])[i], (*a[c])[i], 1e-12 * fMax) << "component " << c << " particle " << i;
  EXPECT_NEAR((s3.contactVirial - s1.contactVirial).norm(), 0.0, 1e-12 * s1.contactVirial.norm());

  // the same forces in both: the damper sweeps must then agree bit for bit
  for (int c = 0; c < 6; ++c) *const_cast<std::vector<double>*>(b[c]) = *a[c];
  const std::vector<double> vyBefore = one.p.vy;
  PairSums d1, d3;
  omp_set_num_threads(1);
  one.ff.dampNormalLubrication(one.p, d1, true);
  omp_set_num_threads(3);
  three.ff.dampNormalLubrication(three.p, d3, true);
  omp_set_num_threads(omp_get_num_procs());
  std::size_t moved = 0;
  for (std::size_t i = 0; i < one.p.size(); ++i) {
    ASSERT_EQ(three.p.vx[i], one.p.vx[i]) << i;
    ASSERT_EQ(three.p.vy[i], one.p.vy[i]) << i;
    ASSERT_EQ(three.p.vz[i], one.p.vz[i]) << i;
    if (one.p.vy[i] != vyBefore[i]) ++moved;
  }
  EXPECT_GT(moved, one.p.size() / 2);  // the dampers did act
  EXPECT_EQ(d3.fluidVirial, d1.fluidVirial);
}

// The force loop keeps each pair's d_ij, eq. 1a-1b factors and reduced mass
// per list build: its forces (implicit normal lubrication: contact and
// tangential lubrication here) equal the pair functions of PairForces.hpp
// summed over all N(N-1)/2 pairs by brute force, and stay so when the
// viscosity changes without a new list.
TEST(ForceField, CachedPairConstantsGiveThePairFunctionsForces) {
  DenseShear s;
  for (double eta : {2.15e-3, 6e-3}) {
    s.ff.lubrication.etaF = eta;
    NeighbourList list = s.list;  // fresh histories: zero
    s.ff.compute(s.p, s.box, list, s.dt, false);
    const std::size_t n = s.p.size();
    std::vector<Vec3> F(n, Vec3::Zero());
    long pairs = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        Vec3 rij;
        double dvx;
        s.box.minimumImage(s.p.position(i), s.p.position(j), rij, dvx);
        const PairGeometry g = pairGeometry(rij, s.p.radius[i], s.p.radius[j]);
        if (!lubricationActs(s.ff.lubrication, g)) continue;
        Vec3 dv = s.p.velocity(i) - s.p.velocity(j);
        dv.x() -= dvx;
        const Vec3 vt = tangentialSurfaceVelocity(g, dv, s.p.spin(i), s.p.spin(j));
        Vec3 f = -tangentialLubricationCoefficient(s.ff.lubrication, g) * vt;
        if (g.h < 0.0) {
          Vec3 hist = Vec3::Zero();
          f += contact(s.ff.contact, g, vt, s.dt, hist).force();
        }
        F[i] += f;
        F[j] -= f;
        ++pairs;
      }
    ASSERT_GT(pairs, 1000);
    double scale = 0.0;
    for (const Vec3& f : F) scale = std::max(scale, f.norm());
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_NEAR(s.ff.fx[i], F[i].x(), 1e-12 * scale) << "eta " << eta << ", particle " << i;
      ASSERT_NEAR(s.ff.fz[i], F[i].z(), 1e-12 * scale) << "eta " << eta << ", particle " << i;
    }
  }
}

// Kicks and drifts move each particle on the thread that owns it: with
// another thread count than the forces were split for, every particle is
// still moved exactly once, and the drift records each particle's peculiar
// displacement for the list once.
TEST(Integrator, EveryParticleMovesOnceWhateverTheThreadSplit) {
  DenseShear s;
  omp_set_num_threads(3);
  s.ff.compute(s.p, s.box, s.list, s.dt, false);
  const Particles before = s.p;
  Integrator in;
  in.dt = s.dt;
  for (int threads : {3, 2}) {  // as split, then another count
    omp_set_num_threads(threads);
    Particles p = before;
    in.kick(p, s.ff);
    // once: to round-off of the terms (a missed or a second kick is off by a whole term)
    auto once = [](double after, double before, double kick) {
      return std::fabs(after - (before + kick)) <= 1e-14 * (std::fabs(before) + std::fabs(kick));
    };
    for (std::size_t i = 0; i < p.size(); ++i) {
      ASSERT_TRUE(once(p.vx[i], before.vx[i], 0.5 * s.dt * s.ff.fx[i] / p.mass[i])) << i;
      ASSERT_TRUE(once(p.wz[i], before.wz[i], 0.5 * s.dt * s.ff.tz[i] / p.inertia[i])) << i;
    }
    // the drift: positions by dt v, wrapped; after k drifts the recorded
    // displacement of a particle moving at its peculiar velocity u is k u dt
    LeesEdwardsBox box = s.box;
    NeighbourList list = s.list;
    p = before;
    double u2max = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double ux = p.vx[i] - box.streaming(p.y[i]);
      u2max = std::max(u2max, ux * ux + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
    }
    in.drift(p, box, s.ff, list);
    for (std::size_t i = 0; i < p.size(); ++i) {
      Vec3 r = before.position(i) + s.dt * before.velocity(i);
      double vx = before.vx[i];
      s.box.wrap(r, vx);  // at the strain before the drift: no particle crosses y here
      ASSERT_NEAR(p.x[i], r.x(), 1e-12) << i;
      ASSERT_DOUBLE_EQ(p.z[i], r.z()) << i;
    }
    // the list rebuilds when 2 max|u| k dt + affine strain (cutoff + skin) reaches the skin
    const double perStep = 2.0 * std::sqrt(u2max) * s.dt + box.gammaDot * s.dt * (list.cutoff + list.skin);
    const long expected = long(std::ceil(list.skin / perStep));
    long k = 1;
    while (!in.drift(p, box, s.ff, list)) ++k;
    EXPECT_NEAR(double(k + 1), double(expected), 1.0) << threads << " threads";  // drifts in all
  }
  omp_set_num_threads(omp_get_num_procs());
}

// Integrator::step does its phases in two parallel regions (kick, sweep and
// drift in one; forces, kick and sweep in the other): the same state and
// sums, bit for bit, as the phases called one after the other, each in its
// own region, on 1 and 3 threads, with implicit, explicit and no lubrication.
TEST(Integrator, StepEqualsItsPhasesOneAfterTheOther) {
  for (const char* lub : {"implicit", "explicit", "none"}) {
    for (int threads : {1, 3}) {
      omp_set_num_threads(threads);
      DenseShear s;
      s.ff.withLubrication = std::string(lub) != "none";
      s.ff.implicitNormalLubrication = std::string(lub) == "implicit";
      s.list.gapFactor = s.ff.gapFactor();
      s.list.build(s.p, s.box);
      Integrator in;
      in.dt = stableTimeStep(s.p, s.ff, 0.1);
      s.ff.compute(s.p, s.box, s.list, in.dt, false);
      DenseShear& fused = s;
      DenseShear phases = s;
      for (int k = 0; k < 40; ++k) {
        const bool sampled = k % 3 == 0;
        const PairSums a = in.step(fused.p, fused.box, fused.list, fused.ff, sampled);
        PairSums unused;
        in.kick(phases.p, phases.ff);
        phases.ff.dampNormalLubrication(phases.p, unused, false);
        if (in.drift(phases.p, phases.box, phases.ff, phases.list)) phases.list.build(phases.p, phases.box);
        PairSums b = phases.ff.compute(phases.p, phases.box, phases.list, in.dt, sampled);
        in.kick(phases.p, phases.ff);
        phases.ff.dampNormalLubrication(phases.p, b, sampled);
        ASSERT_EQ(a.contactVirial, b.contactVirial) << lub << ", step " << k;
        ASSERT_EQ(a.fluidVirial, b.fluidVirial) << lub << ", step " << k;
        ASSERT_EQ(a.contacts, b.contacts) << lub << ", step " << k;
      }
      EXPECT_EQ(fused.p.x, phases.p.x) << lub << ", " << threads << " threads";
      EXPECT_EQ(fused.p.vx, phases.p.vx) << lub << ", " << threads << " threads";
      EXPECT_EQ(fused.p.vz, phases.p.vz) << lub << ", " << threads << " threads";
      EXPECT_EQ(fused.p.wy, phases.p.wy) << lub << ", " << threads << " threads";
      EXPECT_EQ(fused.box.strain, phases.box.strain);
      EXPECT_EQ(fused.list.hx, phases.list.hx) << lub << ", " << threads << " threads";
      // the run did something: contacts, and for the lubricated cases a fluid stress
      const PairSums last = in.step(fused.p, fused.box, fused.list, fused.ff, true);
      EXPECT_GT(last.contacts, 10) << lub;
      if (fused.ff.withLubrication) {
        EXPECT_GT(last.fluidVirial.norm(), 0.0) << lub;
      }
    }
  }
  omp_set_num_threads(omp_get_num_procs());
}

// What lets the damper sweep run two slabs of a colour at once: every damper
// of slab s joins spheres in slabs s and s+1 only (periodically; slab of z:
// floor(z S/Lz)), with an even number S of slabs no thinner than the
// cutoff, so slabs of the same parity share no sphere.
TEST(ForceField, DamperSlabsHoldPairsThatReachOnlyTheNextSlab) {
  DenseShear s;
  s.ff.compute(s.p, s.box, s.list, s.dt, false);
  const std::vector<double> packed = s.ff.packDampers();
  const int slabs = int(packed.at(0));
  ASSERT_GE(slabs, 2);
  EXPECT_EQ(slabs % 2, 0);
  EXPECT_GE(s.box.L.z() / slabs, s.list.cutoff);
  EXPECT_LT(s.box.L.z() / (slabs + 4), s.list.cutoff);  // as many as fit, in fours
  auto slabOf = [&](std::size_t i) { return std::min(slabs - 1, int(s.p.z[i] * slabs / s.box.L.z())); };
  std::size_t k = 2, dampers = 0, across = 0;
  for (int slab = 0; slab < slabs; ++slab) {
    const std::size_t count = std::size_t(packed.at(k++));
    for (std::size_t m = 0; m < count; ++m, k += 8) {
      const int a = slabOf(std::size_t(packed.at(k))), b = slabOf(std::size_t(packed.at(k + 1)));
      const int next = (slab + 1) % slabs;
      ASSERT_TRUE((a == slab || a == next) && (b == slab || b == next))
          << "damper in slab " << slab << " joins slabs " << a << " and " << b;
      across += a != b;
      ++dampers;
    }
  }
  EXPECT_EQ(k, packed.size());
  EXPECT_GT(dampers, 200u);
  EXPECT_GT(across, 20u);  // pairs across slab planes are there, and were placed by their lower sphere
}

// A pair across the periodic z boundary is held by the row of its higher
// index, otherwise by the lower (NeighbourList::holds). Carried 1 d up in z,
// a touching pair stops spanning the boundary and changes rows at the next
// build: its tangential spring must come along with its sign turned (i and j
// swap roles), so the forces are those of the same contact before the move.
TEST(ForceField, ContactSpringSurvivesARebuildThatMovesThePairToTheOtherRow) {
  Particles p;
  p.resize(2);
  for (std::size_t i = 0; i < 2; ++i) p.setRadius(i, 0.5);
  LeesEdwardsBox box;
  box.L = Vec3(6.0, 6.0, 6.0);
  p.x = {3.0, 3.3};
  p.y = {3.0, 3.1};
  p.z = {0.3, 5.45};  // nearest images 0.85 apart in z: overlapping by ~0.09
  p.vx = {0.05, -0.05};
  p.wz = {0.02, 0.0};
  ForceField ff;
  ff.withLubrication = false;
  ff.contact.kt = 2.0 / 7.0;
  ff.contact.friction = 1.0;
  NeighbourList list;
  list.cutoff = ff.range(0.5);
  list.gapFactor = ff.gapFactor();
  list.skin = 0.3;
  list.build(p, box);
  ASSERT_EQ(list.pairs(), 1u);
  ASSERT_EQ(list.rowStart[1], 0u);  // row 1 holds (1, 0)
  ASSERT_EQ(list.partner[0], 0u);
  const double dt = 0.01;
  for (int k = 0; k < 20; ++k) ff.compute(p, box, list, dt, false);  // the spring stretches
  ASSERT_GT(std::hypot(list.hx[0], list.hy[0]), 1e-3);

  Particles q = p;
  q.z = {1.3, 0.45};  // the same pair, 1 d higher: no longer across the boundary
  NeighbourList moved = list;
  moved.build(q, box);
  ASSERT_EQ(moved.pairs(), 1u);
  ASSERT_EQ(moved.rowStart[1], 1u);  // row 0 holds (0, 1)
  ForceField before = ff, after = ff;
  before.compute(p, box, list, dt, false);
  after.compute(q, box, moved, dt, false);
  const double scale = std::hypot(before.fx[0], before.fy[0], before.fz[0]);
  ASSERT_GT(scale, 0.0);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(after.fx[i], before.fx[i], 1e-12 * scale) << i;
    EXPECT_NEAR(after.fy[i], before.fy[i], 1e-12 * scale) << i;
    EXPECT_NEAR(after.fz[i], before.fz[i], 1e-12 * scale) << i;
    EXPECT_NEAR(after.tz[i], before.tz[i], 1e-12 * scale) << i;
  }
  // and the spring mattered: without it the tangential force is another
  NeighbourList fresh = moved;
  fresh.hx.assign(1, 0.0);
  fresh.hy.assign(1, 0.0);
  fresh.hz.assign(1, 0.0);
  ForceField none = ff;
  none.compute(q, box, fresh, dt, false);
  EXPECT_GT(std::fabs(none.fx[0] - before.fx[0]), 1e-4);
}
#endif
