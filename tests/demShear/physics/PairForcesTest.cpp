// Pair forces against exact solutions and hand calculations.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/ForceField.hpp"
#include "physics/Integrator.hpp"
#include "physics/PairForces.hpp"
#include "state/NeighbourList.hpp"

using namespace demShear;

namespace {

// Two spheres on the x axis in a large periodic box with no shear
struct Pair {
  Particles p;
  LeesEdwardsBox box;
  NeighbourList list;
  ForceField ff;
  Pair(double ai, double aj, double gap, double u0) {
    p.resize(2);
    p.setRadius(0, ai);
    p.setRadius(1, aj);
    box.L = Vec3(40, 40, 40);
    p.x[0] = 10.0;
    p.x[1] = 10.0 + ai + aj + gap;
    p.y[0] = p.y[1] = p.z[0] = p.z[1] = 20.0;
    p.vx[0] = 0.5 * u0;  // approaching at relative speed u0
    p.vx[1] = -0.5 * u0;
    list.cutoff = 3.0;
    list.skin = 0.5;
  }
  /// the list of the force field as it is now set (with or without lubrication)
  void build() {
    list.gapFactor = ff.gapFactor();
    list.build(p, box);
  }
};

}  // namespace

// m_eff du/dt = -K u/h with K = 3 pi eta d_ij^2/2 integrates to
// u(h) = u0 + (K/m_eff) ln(h/h0) (u: approach speed): the exact solution of
// the normal lubrication ODE. Both treatments of the normal force: the
// explicit force and the implicit pair damper.
TEST(Lubrication, TwoSpheresApproachAsTheExactODE) {
  const double a = 0.5, h0 = 0.02, u0 = 0.05, eta = 0.01, hEnd = 0.01;
  const double dij = a;  // d_i d_j/(d_i + d_j) with d = 2a
  const double K = 1.5 * M_PI * eta * dij * dij;
  const double mEff = 0.5 * M_PI / 6.0;
  for (bool implicit : {false, true}) {
    SCOPED_TRACE(implicit ? "implicit" : "explicit");
    Pair s(a, a, h0, u0);
    s.ff.lubrication.etaF = eta;
    s.ff.lubrication.hInner = 1e-4;
    s.ff.lubrication.hOuter = 0.1;
    s.ff.contact.friction = 0.0;
    s.ff.implicitNormalLubrication = implicit;
    Integrator integ;
    integ.dt = 1e-4;
    s.build();
    s.ff.compute(s.p, s.box, s.list, 0.0);
    double h = h0;
    while (h > hEnd) {
      integ.step(s.p, s.box, s.list, s.ff, false);
      h = s.p.x[1] - s.p.x[0] - 2 * a;
    }
    const double u = s.p.vx[0] - s.p.vx[1];
    const double exact = u0 + K / mEff * std::log(h / h0);
    EXPECT_GT(exact, 0.0);
    EXPECT_NEAR(u / exact, 1.0, 2e-3);
    // momentum is conserved exactly
    EXPECT_NEAR(s.p.mass[0] * s.p.vx[0] + s.p.mass[1] * s.p.vx[1], 0.0, 1e-15);
  }
}

// A stiff damper on a pushed pair: two spheres overlapping by delta0, pushed
// apart by the contact spring against the normal lubrication at hInner, with
// c dt/m_eff = 10 (five times the explicit limit). Exact: the overdamped
// oscillator m_eff delta'' + c delta' + kn delta = 0, delta'(0) = 0. The
// implicit damper follows its slow mode (the squeeze-flow mobility) although
// it does not resolve the fast one; the explicit force at this dt diverges.
TEST(Lubrication, ImplicitDamperKeepsTheMobilityFarBeyondTheExplicitLimit) {
  const double a = 0.5, delta0 = 0.01, dt = 0.05, kn = 1.0;
  const double mEff = 0.5 * M_PI / 6.0;
  const double c = 10.0 * mEff / dt;
  const double hInner = 1e-3, dij = a;
  const double eta = c * hInner * dij / (1.5 * M_PI * dij * dij);  // eq. 1a at h = hInner d_ij
  auto pair = [&](bool implicit) {
    Pair s(a, a, -delta0, 0.0);
    s.ff.lubrication.etaF = eta;
    s.ff.lubrication.hInner = hInner;
    s.ff.lubrication.hOuter = 0.05;
    s.ff.contact.kn = kn;
    s.ff.contact.friction = 0.0;
    s.ff.implicitNormalLubrication = implicit;
    s.build();
    s.ff.compute(s.p, s.box, s.list, 0.0);
    return s;
  };
  const double b = c / mEff, w2 = kn / mEff;
  const double r1 = 0.5 * (-b + std::sqrt(b * b - 4.0 * w2)), r2 = 0.5 * (-b - std::sqrt(b * b - 4.0 * w2));
  auto exact = [&](double t) { return delta0 * (r2 * std::exp(r1 * t) - r1 * std::exp(r2 * t)) / (r2 - r1); };
  Integrator integ;
  integ.dt = dt;
  Pair s = pair(true);
  for (int k = 1; k <= 600; ++k) {  // t = 30: the overlap relaxes to about 0.56 delta0
    integ.step(s.p, s.box, s.list, s.ff, false);
    const double delta = 2 * a - (s.p.x[1] - s.p.x[0]);
    if (k % 100 == 0) {
      EXPECT_NEAR(delta / exact(k * dt), 1.0, 0.02) << "t = " << k * dt;
    }
  }
  EXPECT_NEAR(s.p.mass[0] * s.p.vx[0] + s.p.mass[1] * s.p.vx[1], 0.0, 1e-15);
  Pair e = pair(false);
  double worst = 0.0;
  for (int k = 0; k < 50; ++k) {
    integ.step(e.p, e.box, e.list, e.ff, false);
    worst = std::max(worst, std::fabs(2 * a - (e.p.x[1] - e.p.x[0])));
  }
  EXPECT_GT(worst, 10.0 * delta0);
}

TEST(Lubrication, TangentialForceIsEquation1bByHand) {
  LubricationParams lp;
  lp.etaF = 0.3;
  const double ai = 0.5, aj = 0.7, h = 0.01;
  const Vec3 rij(ai + aj + h, 0, 0);  // i right of j
  const PairGeometry g = pairGeometry(rij, ai, aj);
  const Vec3 dv(0, 0.2, -0.1);  // purely tangential, no spin
  const Vec3 vt = tangentialSurfaceVelocity(g, dv, Vec3::Zero(), Vec3::Zero());
  const PairForce f = lubrication(lp, g, dv, vt);
  const double di = 1.0, dj = 1.4, dij = di * dj / (di + dj);
  const double coeff = 4.0 * M_PI * 0.3 * dij / 5.0 *
                       (1.0 + dij / (di + dj) + std::pow((di - dj) / (di + dj), 2)) *
                       std::log(dij / h);
  EXPECT_NEAR(f.tangential.y(), -coeff * 0.2, 1e-13);
  EXPECT_NEAR(f.tangential.z(), coeff * 0.1, 1e-13);
  EXPECT_NEAR(f.normal.norm(), 0.0, 1e-15);
  // normal part, eq. 1a, for an approach along n
  const Vec3 dvn(-0.2, 0, 0);
  const PairForce fn = lubrication(lp, g, dvn, Vec3::Zero());
  EXPECT_NEAR(fn.normal.x(), 1.5 * M_PI * 0.3 * dij * dij / h * 0.2, 1e-12);
}

// The readings of eq. 1b by hand, for a pair of unequal spheres at gap h
// whose centres move apart tangentially and that spin: "surface" resists the
// sliding of the surfaces, "centres" the centres' relative velocity, "none"
// nothing; the torque -a n x F_t only with `torque`.
TEST(Lubrication, TangentialReadingsOfEquation1bByHand) {
  const double ai = 0.5, aj = 0.7, h = 0.01;
  const PairGeometry g = pairGeometry(Vec3(ai + aj + h, 0, 0), ai, aj);  // n = +x
  const Vec3 dv(0.05, 0.2, 0.0), wi(0, 0, 0.3), wj(0, 0, -0.1);
  // surfaces' sliding velocity: dv - (ai wi + aj wj) x n, tangential part
  const double vsy = 0.2 - (ai * 0.3 + aj * -0.1);  // (w x x)_y = w_z
  const Vec3 vs = tangentialSurfaceVelocity(g, dv, wi, wj);
  EXPECT_NEAR(vs.y(), vsy, 1e-15);
  EXPECT_NEAR(vs.x(), 0.0, 1e-15);
  const double di = 1.0, dj = 1.4, dij = di * dj / (di + dj);
  const double ct = 4.0 * M_PI * 0.3 * dij / 5.0 *
                    (1.0 + dij / (di + dj) + std::pow((di - dj) / (di + dj), 2)) * std::log(dij / h);
  struct Case {
    TangentialLubrication t;
    bool torque;
    double fy;  // expected tangential force on i
  };
  for (const Case& c : {Case{TangentialLubrication::Surface, true, -ct * vsy},
                        Case{TangentialLubrication::Surface, false, -ct * vsy},
                        Case{TangentialLubrication::Centres, false, -ct * 0.2},
                        Case{TangentialLubrication::Centres, true, -ct * 0.2},
                        Case{TangentialLubrication::None, true, 0.0}}) {
    LubricationParams lp;
    lp.etaF = 0.3;
    lp.tangential = c.t;
    lp.torque = c.torque;
    const PairForce f = lubrication(lp, g, dv, vs);
    EXPECT_NEAR(f.tangential.y(), c.fy, 1e-13);
    EXPECT_NEAR(f.tangential.x(), 0.0, 1e-15);
    EXPECT_NEAR(f.tangential.z(), 0.0, 1e-15);
    // the normal part (eq. 1a) is the same in every reading
    EXPECT_NEAR(f.normal.x(), -1.5 * M_PI * 0.3 * dij * dij / h * 0.05, 1e-13);
    // torque on i: -ai n x F_t = -ai F_y z for n = x; none without `torque`
    EXPECT_NEAR(f.torqueI(g).z(), c.torque ? -ai * c.fy : 0.0, 1e-13);
    EXPECT_NEAR(f.torqueJ(g).z(), c.torque ? -aj * c.fy : 0.0, 1e-13);
  }
}

// What a pair in rigid rotation Omega about z feels (dv = Omega x r, both
// spins Omega): on the surfaces' velocity only the gap's share h Omega, on
// the centres' the whole r Omega; spheres rolling on each other without
// sliding feel nothing on the surfaces' velocity.
TEST(Lubrication, RigidRotationAndRollingByReading) {
  const double a = 0.5, h = 0.004, omega = 0.7;
  const PairGeometry g = pairGeometry(Vec3(2 * a + h, 0, 0), a, a);
  const Vec3 w(0, 0, omega);
  const Vec3 dv = w.cross(Vec3(2 * a + h, 0, 0));  // (0, Omega r, 0)
  LubricationParams lp;
  lp.etaF = 0.1;
  const double ct = tangentialLubricationCoefficient(lp, g);
  const Vec3 vs = tangentialSurfaceVelocity(g, dv, w, w);
  EXPECT_NEAR(lubrication(lp, g, dv, vs).tangential.y(), -ct * h * omega, 1e-14);
  lp.tangential = TangentialLubrication::Centres;
  EXPECT_NEAR(lubrication(lp, g, dv, vs).tangential.y(), -ct * (2 * a + h) * omega, 1e-14);
  // rolling: the centres at rest, the spheres spinning opposite ways
  const Vec3 rollI(0, 0, 0.2), rollJ(0, 0, -0.2);
  const Vec3 vr = tangentialSurfaceVelocity(g, Vec3::Zero(), rollI, rollJ);
  EXPECT_NEAR(vr.norm(), 0.0, 1e-15);
}

TEST(Lubrication, InnerCutOffCapsTheForceIncludingOverlaps) {
  LubricationParams lp;
  lp.etaF = 1.0;
  const PairGeometry g1 = pairGeometry(Vec3(1.0 - 0.01, 0, 0), 0.5, 0.5);  // overlap
  const PairGeometry g2 = pairGeometry(Vec3(1.0 + 0.5 * 0.001 * 0.5, 0, 0), 0.5, 0.5);
  const Vec3 dv(-1, 0, 0);
  const double atInner = 1.5 * M_PI * 0.25 / (0.001 * 0.5);
  EXPECT_NEAR(lubrication(lp, g1, dv, Vec3::Zero()).normal.x(), atInner, 1e-9 * atInner);
  EXPECT_NEAR(lubrication(lp, g2, dv, Vec3::Zero()).normal.x(), atInner, 1e-9 * atInner);
  EXPECT_TRUE(lubricationActs(lp, pairGeometry(Vec3(1.0 + 0.049 * 0.5, 0, 0), 0.5, 0.5)));
  EXPECT_FALSE(lubricationActs(lp, pairGeometry(Vec3(1.0 + 0.051 * 0.5, 0, 0), 0.5, 0.5)));
}

// Undamped head-on elastic collision: a linear spring gives back all energy.
TEST(Contact, HeadOnElasticCollisionConservesEnergy) {
  const double a = 0.5, u0 = 0.01;
  Pair s(a, a, 0.005, u0);
  s.ff.withLubrication = false;
  s.ff.contact.friction = 0.0;
  Integrator integ;
  integ.dt = 1e-3;
  s.build();
  s.ff.compute(s.p, s.box, s.list, 0.0);
  auto energy = [&] {
    double e = 0.0;
    for (int i = 0; i < 2; ++i) e += 0.5 * s.p.mass[i] * s.p.vx[i] * s.p.vx[i];
    return e;
  };
  const double e0 = energy();
  bool touched = false;
  for (int k = 0; k < 200000; ++k) {
    integ.step(s.p, s.box, s.list, s.ff, false);
    const double h = s.p.x[1] - s.p.x[0] - 2 * a;
    if (h < 0) touched = true;
    if (touched && h > 0.001) break;
  }
  EXPECT_TRUE(touched);
  EXPECT_NEAR(energy() / e0, 1.0, 1e-5);
  EXPECT_NEAR(s.p.vx[0] - s.p.vx[1], -u0, 1e-5 * u0);  // reversed
}

TEST(Contact, SlidesAtTheCoulombLimit) {
  ContactParams cp;
  cp.kn = 1.0;
  cp.kt = 2.0 / 7.0;
  cp.friction = 0.4;
  const PairGeometry g = pairGeometry(Vec3(0.99, 0, 0), 0.5, 0.5);  // overlap 0.01
  Vec3 hist = Vec3::Zero();
  PairForce f;
  for (int k = 0; k < 1000; ++k) f = contact(cp, g, Vec3(0, 1.0, 0), 1e-3, hist);
  EXPECT_NEAR(f.normal.x(), 0.01, 1e-15);
  EXPECT_NEAR(f.tangential.norm(), 0.4 * 0.01, 1e-15);
  EXPECT_LT(f.tangential.y(), 0.0);  // opposes the sliding
  // the spring was cut back to the limit: kt |u| = mu |Fn|
  EXPECT_NEAR(cp.kt * hist.norm(), 0.4 * 0.01, 1e-15);
  // below the limit the spring is elastic: F = -kt u
  Vec3 h2 = Vec3::Zero();
  const PairForce e = contact(cp, g, Vec3(0, 1.0, 0), 1e-3, h2);
  EXPECT_NEAR(e.tangential.y(), -cp.kt * 1e-3, 1e-15);
}

TEST(Contact, HistoryIsRotatedIntoTheTangentPlane) {
  ContactParams cp;
  cp.friction = 10.0;
  // stored displacement along y; the normal has turned to (1,1,0)/sqrt2
  const PairGeometry g = pairGeometry(Vec3(0.7, 0.7, 0), 0.5, 0.5);
  Vec3 hist(0, 0.01, 0);
  contact(cp, g, Vec3::Zero(), 0.0, hist);
  EXPECT_NEAR(hist.dot(g.n), 0.0, 1e-15);
  EXPECT_NEAR(hist.norm(), 0.01, 1e-15);
}

// Every pair force is equal and opposite; the torques are -a n x F_t.
TEST(ForceField, ForcesAreEqualAndOppositeAndTorquesConsistent) {
  Pair s(0.5, 0.7, -0.02, 0.03);  // overlapping unequal pair
  s.p.vy[0] = 0.02;
  s.p.wz[0] = 0.3;
  s.p.wx[1] = -0.2;
  s.ff.lubrication.etaF = 0.05;
  s.ff.contact.friction = 0.5;
  s.build();
  s.ff.compute(s.p, s.box, s.list, 1e-3);
  EXPECT_NEAR(s.ff.fx[0] + s.ff.fx[1], 0.0, 1e-16);
  EXPECT_NEAR(s.ff.fy[0] + s.ff.fy[1], 0.0, 1e-16);
  EXPECT_NEAR(s.ff.fz[0] + s.ff.fz[1], 0.0, 1e-16);
  // torques: T_i / a_i = T_j / a_j = -n x F_t
  const Vec3 Ti(s.ff.tx[0], s.ff.ty[0], s.ff.tz[0]), Tj(s.ff.tx[1], s.ff.ty[1], s.ff.tz[1]);
  EXPECT_GT(Ti.norm(), 0.0);
  EXPECT_NEAR((Ti / 0.5 - Tj / 0.7).norm(), 0.0, 1e-14);
  // angular momentum about the origin changes only by h n x F_t (the
  // contact point is placed at the radii): here h < 0 and small
  const Vec3 ri = s.p.position(0), rj = s.p.position(1);
  const Vec3 Fi(s.ff.fx[0], s.ff.fy[0], s.ff.fz[0]);
  const Vec3 L = ri.cross(Fi) + rj.cross(-Fi) + Ti + Tj;
  const Vec3 n = (ri - rj).normalized();
  const Vec3 Ft = Fi - Fi.dot(n) * n;
  EXPECT_NEAR((L - (-0.02) * n.cross(Ft)).norm(), 0.0, 1e-14);
}

// The time step resolves the stiffest explicit damper: eq. 1b at hInner on
// the velocity it resists, over that velocity's inertia, (2/7) m_eff for the
// sliding of two solid spheres that the force also turns, m_eff for a force
// on the centres only; without tangential lubrication the contact time.
TEST(Integrator, TimeStepFollowsTheInertiaTheTangentialLubricationMoves) {
  Particles p;
  p.resize(2);
  p.setRadius(0, 0.5);
  p.setRadius(1, 0.7);
  const double mEff = 0.5 * M_PI / 6.0, eta = 0.1, safety = 0.1;
  // eq. 1b for two small spheres at hInner = 0.001 d_ij: d_ij = 1/2
  const double ct = 0.8 * M_PI * eta * 0.5 * 1.25 * std::log(1000.0);
  struct Case {
    TangentialLubrication t;
    bool torque;
    double dt;
  };
  for (const Case& c : {Case{TangentialLubrication::Surface, true, safety * (2.0 / 7.0) * mEff / ct},
                        Case{TangentialLubrication::Surface, false, safety * mEff / ct},
                        Case{TangentialLubrication::Centres, false, safety * mEff / ct},
                        Case{TangentialLubrication::None, true, safety * std::sqrt(mEff)}}) {
    ForceField ff;
    ff.lubrication.etaF = eta;
    ff.lubrication.tangential = c.t;
    ff.lubrication.torque = c.torque;
    EXPECT_NEAR(stableTimeStep(p, ff, safety), c.dt, 1e-12 * c.dt);
  }
}
