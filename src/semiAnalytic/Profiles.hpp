// Semi-analytic steady profiles of a uniform-phi suspension obeying the
// Ness & Sun law, for the tutorials' validation: the law (one copy, in
// src/rheology) gives sigma_xy(gammaDot); these flows have a known stress
// distribution, so the rate follows by inverting the law point by point and
// the velocity by integrating the rate.
//
//   planar Couette:  tau uniform, tau = sigma(phi, U/H), U linear
//   channel:         tau(s) = rho G s at distance s from the centreline
//                    (G: kinematic pressure gradient), U(y) = int_0^y gd dy
//   Taylor-Couette:  tau(r) = T/(2 pi r^2) per unit length; omega(r) =
//                    int_r^Ro gd(tau(r'))/r' dr', with the torque T set by
//                    omega(Ri) = Omega
//
// Integration: composite Gauss-Legendre (8 points) on panels that are split
// at the yield surface (the rate has a kink there), so the integrals are
// accurate to ~1e-12 relative, independent of any mesh.
#ifndef SUSPENSION_SEMI_ANALYTIC_PROFILES_HPP
#define SUSPENSION_SEMI_ANALYTIC_PROFILES_HPP

#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include "FlowCurve.hpp"
#include "NessSunLaw.hpp"

namespace suspension {

/// int_a^b f(x) dx, composite 8-point Gauss-Legendre on n panels
inline double integrate(const std::function<double(double)>& f, double a, double b,
                        int n = 64) {
  static const double x[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                              -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                              0.7966664774136267,  0.9602898564975363};
  static const double w[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                              0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                              0.2223810344533745, 0.1012285362903763};
  if (b == a) return 0.0;
  const double h = (b - a) / n;
  double sum = 0.0;
  for (int p = 0; p < n; ++p) {
    const double m = a + (p + 0.5) * h;
    for (int k = 0; k < 8; ++k) sum += w[k] * f(m + 0.5 * h * x[k]);
  }
  return 0.5 * h * sum;
}

/// Plane Poiseuille flow between walls at y = 0 and y = 2h driven by the
/// kinematic pressure gradient G [m/s^2] (force per unit mass).
class ChannelProfile {
 public:
  ChannelProfile(const NessSunLaw& law, double phi, double G, double h)
      : law_(law), phi_(phi), G_(G), h_(h) {
    const double rho = law.material().rho;
    tauWall_ = rho * G * h;
    const double tauY = law.yieldStress(phi);
    sYield_ = std::min(h, tauY / (rho * G));  // plug for s < sYield
  }

  double wallShearStress() const { return tauWall_; }          ///< [Pa]
  double plugHalfWidth() const { return sYield_; }             ///< [m]
  double shearRateAt(double s) const {                          ///< s from centreline
    return shearRateForStress(law_, phi_, law_.material().rho * G_ * s);
  }

  /// U at y in [0, 2h]: U(s0) = int_{max(s0, sYield)}^h gd(s) ds, with s0
  /// the distance of y from the centreline (no slip at s = h)
  double velocity(double y) const {
    const double s0 = std::fabs(y - h_);
    auto gd = [this](double s) { return shearRateAt(s); };
    return integrate(gd, std::max(s0, sYield_), h_);
  }

 private:
  const NessSunLaw& law_;
  double phi_, G_, h_;
  double tauWall_ = 0.0, sYield_ = 0.0;
};

/// Wide-gap Taylor-Couette flow, inner cylinder radius Ri rotating at Omega
/// [rad/s], outer Ro at rest. The stress falls as 1/r^2; above phiC the flow
/// localises in a band near the inner cylinder where tau > tau_y.
class TaylorCouetteProfile {
 public:
  TaylorCouetteProfile(const NessSunLaw& law, double phi, double Ri, double Ro, double Omega)
      : law_(law), phi_(phi), Ri_(Ri), Ro_(Ro) {
    tauY_ = law.yieldStress(phi);
    // omega(Ri) increases with the inner stress tauI = T/(2 pi Ri^2): bracket
    // and bisect in log space
    double lo = std::max(tauY_, 1e-300), hi = std::max(2.0 * tauY_, 1e-12);
    while (omegaInner(hi) < Omega) hi *= 2.0;
    if (tauY_ <= 0.0) {
      lo = hi;
      while (omegaInner(lo) > Omega) lo *= 0.5;
    }
    for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it) {
      const double m = 0.5 * (lo + hi);
      (omegaInner(m) < Omega ? lo : hi) = m;
    }
    tauInner_ = 0.5 * (lo + hi);
  }

  double innerWallShearStress() const { return tauInner_; }  ///< [Pa]
  double torquePerLength() const { return tauInner_ * 2.0 * M_PI * Ri_ * Ri_; }
  /// Radius beyond which the material is at rest (Ro if it shears everywhere)
  double bandEdge() const {
    if (tauY_ <= 0.0) return Ro_;
    return std::min(Ro_, Ri_ * std::sqrt(tauInner_ / tauY_));
  }
  /// Angular velocity at radius r
  double omega(double r) const { return omegaFrom(r, tauInner_); }
  /// Azimuthal velocity at radius r
  double velocity(double r) const { return r * omega(r); }

 private:
  double tau(double r, double tauI) const { return tauI * Ri_ * Ri_ / (r * r); }
  double omegaFrom(double r, double tauI) const {
    const double edge = tauY_ > 0.0 ? std::min(Ro_, Ri_ * std::sqrt(tauI / tauY_)) : Ro_;
    if (r >= edge) return 0.0;
    auto f = [&](double rr) { return shearRateForStress(law_, phi_, tau(rr, tauI)) / rr; };
    return integrate(f, r, edge);
  }
  double omegaInner(double tauI) const { return omegaFrom(Ri_, tauI); }

  const NessSunLaw& law_;
  double phi_, Ri_, Ro_;
  double tauY_ = 0.0, tauInner_ = 0.0;
};

}  // namespace suspension

#endif
