// The suspension balance model's algebra (src/suspensionMigration/
// MigrationLaw.hpp) against frames and tensors written down by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "MigrationLaw.hpp"

using namespace suspension;

namespace {

Mat matmul(const Mat& a, const Mat& b) {
  Mat c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}
Mat transpose(const Mat& a) {
  Mat t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = a[j][i];
  return t;
}
/// rotation by angle t about the unit axis n (Rodrigues)
Mat rotation(Vec n, double t) {
  const double c = std::cos(t), s = std::sin(t);
  Mat r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = (1 - c) * n[i] * n[j] + (i == j ? c : 0.0);
  r[0][1] -= s * n[2];
  r[0][2] += s * n[1];
  r[1][0] += s * n[2];
  r[1][2] -= s * n[0];
  r[2][0] -= s * n[1];
  r[2][1] += s * n[0];
  return r;
}
void expectNear(const Mat& a, const Mat& b, double tol) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(a[i][j], b[i][j], tol) << "entry " << i << j;
}

}  // namespace

// u = gammaDot y e_x: L = gammaDot e_x e_y^T, flow x, gradient y, vorticity z,
// and A = 3 diag(1, lambda2, lambda3)/(1 + lambda2 + lambda3)
TEST(MigrationLaw, SimpleShearFrameAndAnisotropy) {
  Mat L{};
  L[0][1] = -2.5;  // the sign of the rate does not matter
  const ShearFrame f = shearFrame(L);
  ASSERT_TRUE(f.defined);
  EXPECT_NEAR(f.rate, 2.5, 1e-14);
  EXPECT_NEAR(std::fabs(f.flow[0]), 1.0, 1e-14);
  EXPECT_NEAR(std::fabs(f.gradient[1]), 1.0, 1e-14);
  EXPECT_NEAR(std::fabs(f.vorticity[2]), 1.0, 1e-14);
  const double l2 = 0.8, l3 = 0.5, k = 3.0 / (1 + l2 + l3);
  const Mat A = normalisedAnisotropy(f, l2, l3);
  expectNear(A, Mat{{{k, 0, 0}, {0, k * l2, 0}, {0, 0, k * l3}}}, 1e-14);
  EXPECT_NEAR(A[0][0] + A[1][1] + A[2][2], 3.0, 1e-14);
}

// The same shear seen in a rotated frame, x' = R x: L' = R L R^T, and A
// turns with it, A' = R A R^T, for rotations about several axes
TEST(MigrationLaw, RotatedShearGivesRotatedAnisotropy) {
  Mat L{};
  L[0][1] = 1.7;
  const double l2 = 0.6, l3 = 0.9;
  const Mat A0 = normalisedAnisotropy(shearFrame(L), l2, l3);
  const Vec axes[] = {{{0, 0, 1}}, {{1, 0, 0}}, {{0.48, 0.6, 0.64}}};
  for (const Vec& n : axes)
    for (double t : {0.3, 1.1, 2.9}) {
      const Mat R = rotation(n, t);
      const Mat Lr = matmul(matmul(R, L), transpose(R));
      const ShearFrame f = shearFrame(Lr);
      ASSERT_TRUE(f.defined);
      EXPECT_NEAR(f.rate, 1.7, 1e-12);
      expectNear(normalisedAnisotropy(f, l2, l3), matmul(matmul(R, A0), transpose(R)), 1e-12);
    }
}

// Wide-gap Taylor-Couette with the inner cylinder turning, omega = a + b/r^2
// with the outer wall at rest: at the point (r, 0) the velocity gradient is
// [[0, -omega], [omega + r omega', 0]]; the shear is along e_theta = e_y,
// varying along e_r = e_x, although a rigid rotation rides on it
TEST(MigrationLaw, TaylorCouetteFrameIsAzimuthalFlowRadialGradient) {
  const double Ri = 0.01, Ro = 0.03, Omega = 5.0;
  const double b = Omega / (1 / (Ri * Ri) - 1 / (Ro * Ro)), a = -b / (Ro * Ro);
  for (double r : {0.011, 0.02, 0.029}) {
    const double omega = a + b / (r * r), dOmega = -2 * b / (r * r * r);
    Mat L{};
    L[0][1] = -omega;
    L[1][0] = omega + r * dOmega;
    const ShearFrame f = shearFrame(L);
    ASSERT_TRUE(f.defined);
    EXPECT_NEAR(std::fabs(f.flow[1]), 1.0, 1e-12) << "r " << r;
    EXPECT_NEAR(std::fabs(f.gradient[0]), 1.0, 1e-12) << "r " << r;
  }
}

// No velocity gradient, or a pure extension: no shear plane, A = I
TEST(MigrationLaw, NoShearFallsBackToIsotropic) {
  const Mat zero{};
  Mat ext{};
  ext[0][0] = 1.0;
  ext[1][1] = -0.5;
  ext[2][2] = -0.5;
  for (const Mat& L : {zero, ext}) {
    const ShearFrame f = shearFrame(L);
    EXPECT_FALSE(f.defined);
    expectNear(normalisedAnisotropy(f, 0.8, 0.5), Mat{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, 0.0);
  }
}

TEST(MigrationLaw, HindranceFunctions) {
  EXPECT_NEAR(hindrance(Hindrance::RichardsonZaki, 0.4, 5.1, 0.64), std::pow(0.6, 5.1), 1e-15);
  EXPECT_NEAR(hindrance(Hindrance::MorrisBoulay, 0.4, 5.1, 0.64), (1 - 0.4 / 0.64) * std::pow(0.6, 4.1), 1e-15);
  EXPECT_EQ(hindrance(Hindrance::MorrisBoulay, 0.64, 5.1, 0.64), 0.0);
  EXPECT_EQ(hindrance(Hindrance::RichardsonZaki, 0.0, 5.1, 0.64), 1.0);
}

// The dilute limit of the migration's pressure factor, against the smooth
// step t^2 (6 - 8t + 3t^2) evaluated by hand: zero at and below phi = 0,
// 6 t^2 near zero (P ~ phi^2), exactly 1 with zero slope at and above
// phiDilute, and 1 everywhere for phiDilute = 0 (the law's P).
TEST(MigrationLaw, DilutePressureFactor) {
  const double pd = 0.25;
  EXPECT_EQ(dilutePressureFactor(0.0, pd).value, 0.0);
  EXPECT_EQ(dilutePressureFactor(-0.1, pd).value, 0.0);
  EXPECT_EQ(dilutePressureFactor(0.0, pd).slope, 0.0);
  // t = 0.5: 0.25 * 2.75 = 0.6875, slope 12 * 0.5 * 0.25 / 0.25 = 6
  EXPECT_DOUBLE_EQ(dilutePressureFactor(0.125, pd).value, 0.6875);
  EXPECT_DOUBLE_EQ(dilutePressureFactor(0.125, pd).slope, 6.0);
  // t = 0.2: 0.04 * 4.52 = 0.1808, slope 12 * 0.2 * 0.64 / 0.25 = 6.144
  EXPECT_DOUBLE_EQ(dilutePressureFactor(0.05, pd).value, 0.1808);
  EXPECT_DOUBLE_EQ(dilutePressureFactor(0.05, pd).slope, 6.144);
  // phi^2 at low phi: the factor over 6 t^2 tends to 1
  EXPECT_NEAR(dilutePressureFactor(1e-6, pd).value / (6.0 * 1.6e-11), 1.0, 1e-5);
  for (double phi : {0.25, 0.3, 0.45, 0.6}) {
    EXPECT_EQ(dilutePressureFactor(phi, pd).value, 1.0) << phi;
    EXPECT_EQ(dilutePressureFactor(phi, pd).slope, 0.0) << phi;
  }
  // continuous at phiDilute from below, the slope too
  EXPECT_NEAR(dilutePressureFactor(pd * (1 - 1e-9), pd).value, 1.0, 1e-12);
  EXPECT_NEAR(dilutePressureFactor(pd * (1 - 1e-9), pd).slope, 0.0, 1e-6);
  for (double phi : {0.0, 0.1, 0.5}) EXPECT_EQ(dilutePressureFactor(phi, 0.0).value, 1.0) << phi;
}

// d ln(A_gg)/d phi against a central difference of A_gg = 3 lambda2/(1 +
// lambda2 + lambda3) with lambda2 = 0.9 + 2 (phi - 0.5), lambda3 = 0.6 + 4 (phi - 0.5)
TEST(MigrationLaw, GradientShareLogSlope) {
  auto share = [](double phi) {
    const double l2 = 0.9 + 2 * (phi - 0.5), l3 = 0.6 + 4 * (phi - 0.5);
    return 3 * l2 / (1 + l2 + l3);
  };
  const double h = 1e-6, numeric = (std::log(share(0.5 + h)) - std::log(share(0.5 - h))) / (2 * h);
  EXPECT_NEAR(suspension::gradientShareLogSlope(0.9, 0.6, 2.0, 4.0), numeric, 1e-8);
  EXPECT_EQ(suspension::gradientShareLogSlope(0.8, 0.5, 0.0, 0.0), 0.0);
}
