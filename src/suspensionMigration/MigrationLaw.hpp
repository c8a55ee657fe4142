// The pieces of the suspension balance model (SBM) that are plain algebra,
// kept free of OpenFOAM types so that the unit tests check them by hand:
//
//   j = M(phi) div(Sigma_p),   M(phi) = 2 a^2 f(phi) / (9 etaF)
//   Sigma_p = -(3 P / (1 + lambda2 + lambda3)) Q
//   Q = e_f e_f + lambda2 e_g e_g + lambda3 e_v e_v        (Morris & Boulay 1999)
//
// e_f, e_g, e_v: the flow, gradient and vorticity directions of the local
// shear. They are read off the velocity gradient L (L_ij = du_i/dx_j) as its
// best rank-one part, L ~ s1 u1 v1^T (the largest singular value): a simple
// shear u = gammaDot y e_x has L = gammaDot e_x e_y^T exactly, so u1 = e_f
// (where the velocity changes) and v1 = e_g (along which it changes), and
// e_v = e_f x e_g. Q is quadratic in each direction, so the singular
// vectors' signs do not matter. The frame is ill-defined where the flow is not
// a shear: at zero velocity gradient, and where u1 is parallel to v1 (a pure
// extension); there Q falls back to the isotropic (1 + lambda2 + lambda3)/3 I,
// so that Sigma_p = -P I (see shearFrame's `defined`).
#ifndef SUSPENSION_MIGRATION_LAW_HPP
#define SUSPENSION_MIGRATION_LAW_HPP

#include <array>
#include <cmath>

namespace suspension {

using Vec = std::array<double, 3>;
using Mat = std::array<std::array<double, 3>, 3>;  ///< row-major, m[i][j]

/// Hindrance functions f(phi) of the mobility
enum class Hindrance { RichardsonZaki, MorrisBoulay };

/// f(phi): Richardson-Zaki (1 - phi)^n; Morris-Boulay (1 - phi/phiMax)(1 - phi)^(n - 1)
inline double hindrance(Hindrance h, double phi, double n, double phiMax) noexcept {
  const double open = std::pow(std::max(0.0, 1.0 - phi), h == Hindrance::RichardsonZaki ? n : n - 1.0);
  return h == Hindrance::RichardsonZaki ? open : std::max(0.0, 1.0 - phi / phiMax) * open;
}

/// phiDilute's default (the function object's and the semi-analytic
/// profiles'): below the phi of the tutorials' walls (0.315 and above) and
/// of the law's fitted range (0.47-0.65)
constexpr double kDefaultPhiDilute = 0.25;

/// The migration's particle pressure is the law's P times s(phi), which
/// takes it to zero with phi: the Ness & Sun P is fitted at phi 0.47-0.65
/// and its hard branch, a (phiC - phi)^-2 divergence, is not zero at phi = 0
/// (a clear fluid would push out solid it does not hold). The normal
/// stresses of a dilute suspension come from pair interactions and go as
/// phi^2 (the Morris & Boulay 1999 normal viscosity, K phi^2 (1 -
/// phi/phim)^-2, has the same divergence), so below phiDilute the factor is
/// the smooth step s = t^2 (6 - 8t + 3t^2), t = phi/phiDilute: s ~ 6 t^2 at
/// low phi, rising monotonically (s' = 12 t (1 - t)^2) to s = 1 with zero
/// first and second derivatives at phiDilute (so that the semi-analytic
/// profiles' quadratures and Newton's slopes see no kink), and exactly 1
/// above it (the law as fitted). phiDilute = 0: the law's P at every phi.
struct DiluteFactor {
  double value = 1.0;  ///< s(phi)
  double slope = 0.0;  ///< ds/dphi
};

inline DiluteFactor dilutePressureFactor(double phi, double phiDilute) noexcept {
  DiluteFactor s;
  if (!(phi < phiDilute)) return s;
  if (!(phi > 0.0)) {
    s.value = 0.0;
    return s;
  }
  const double t = phi / phiDilute;
  s.value = t * t * (6.0 + t * (3.0 * t - 8.0));
  s.slope = 12.0 * t * (1.0 - t) * (1.0 - t) / phiDilute;
  return s;
}

/// The local shear frame of a velocity gradient
struct ShearFrame {
  Vec flow{{1, 0, 0}}, gradient{{0, 1, 0}}, vorticity{{0, 0, 1}};
  double rate = 0.0;     ///< the largest singular value of L (gammaDot of a simple shear)
  bool defined = false;  ///< false: zero gradient or no shear plane (see above)
};

namespace detail {

inline Vec cross(const Vec& a, const Vec& b) noexcept {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
inline double dot(const Vec& a, const Vec& b) noexcept { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// Eigenvector of the largest eigenvalue of a symmetric 3x3 matrix (cyclic
/// Jacobi: exact to round-off in a few sweeps, no ordering conventions)
inline Vec largestEigenvector(Mat a, double& lambda) noexcept {
  Mat v{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1e-32 * diag || off == 0.0) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = 0.5 * (a[q][q] - a[p][p]) / a[p][q];
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k) {  // a <- a J (columns p, q)
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {  // a <- J^T a (rows p, q)
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {  // v <- v J
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (a[k][k] > a[best][best]) best = k;
  lambda = a[best][best];
  return {{v[0][best], v[1][best], v[2][best]}};
}

}  // namespace detail

/// The shear frame of L (L[i][j] = du_i/dx_j). `parallelTolerance`: u1 and
/// v1 closer to parallel than this (|u1 x v1| below it) count as no shear.
inline ShearFrame shearFrame(const Mat& L, double parallelTolerance = 1e-6) noexcept {
  ShearFrame f;
  Mat LtL{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) LtL[i][j] += L[k][i] * L[k][j];
  double s2 = 0.0;
  const Vec v1 = detail::largestEigenvector(LtL, s2);
  if (!(s2 > 0.0) || !std::isfinite(s2)) return f;
  const double s1 = std::sqrt(s2);
  Vec u1{};
  for (int i = 0; i < 3; ++i) u1[i] = (L[i][0] * v1[0] + L[i][1] * v1[1] + L[i][2] * v1[2]) / s1;
  Vec e = detail::cross(u1, v1);
  const double n = std::sqrt(detail::dot(e, e));
  f.rate = s1;
  if (!(n > parallelTolerance)) return f;
  for (double& x : e) x /= n;
  // the flow direction made exactly normal to the gradient one
  f.gradient = v1;
  f.vorticity = e;
  f.flow = detail::cross(v1, e);
  if (detail::dot(f.flow, u1) < 0)
    for (double& x : f.flow) x = -x;
  f.defined = true;
  return f;
}

/// A = 3 Q / (1 + lambda2 + lambda3), so that Sigma_p = -P A and tr A = 3;
/// the isotropic I where the frame is not defined
inline Mat normalisedAnisotropy(const ShearFrame& f, double lambda2, double lambda3) noexcept {
  Mat a{};
  if (!f.defined) {
    for (int i = 0; i < 3; ++i) a[i][i] = 1.0;
    return a;
  }
  const double k = 3.0 / (1.0 + lambda2 + lambda3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      a[i][j] = k * (f.flow[i] * f.flow[j] + lambda2 * f.gradient[i] * f.gradient[j] +
                     lambda3 * f.vorticity[i] * f.vorticity[j]);
  return a;
}

/// d ln(A_gg)/d phi of A_gg = 3 lambda2/(1 + lambda2 + lambda3), the
/// gradient-direction share of the particle stress, where the ratios vary
/// with phi (NormalStressRatios.hpp): the migration's Newton Jacobian takes
/// the normal flux of d(P A_gg)/dn, so its slope is P' + P d ln(A_gg)/dphi
inline double gradientShareLogSlope(double lambda2, double lambda3, double dLambda2, double dLambda3) noexcept {
  return dLambda2 / lambda2 - (dLambda2 + dLambda3) / (1.0 + lambda2 + lambda3);
}

}  // namespace suspension

#endif
