// Semi-analytic steady profiles of a uniform-phi suspension obeying the
// Ness & Sun law, for the tutorials' validation: the law (one copy, in
// src/rheology) gives sigma_xy(gammaDot); these flows have a known stress
// distribution, so the rate follows by inverting the law point by point and
// the velocity by integrating the rate.
//
//   planar Couette:  tau uniform, tau = sigma(phi, U/H), U linear
//   channel:         tau(s) = rho G s at distance s from the centreline
//                    (G: kinematic pressure gradient), U(y) = int_0^y gd dy
//   pipe:            tau(r) = rho G r / 2, U(r) = int_r^R gd dr, and the
//                    flow rate Q = pi int_0^R r^2 gd dr against rho G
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

/// Pressure-driven flow in a pipe of radius R (the Buckingham-Reiner problem
/// for this law), driven by the kinematic pressure gradient G [m/s^2]:
/// tau(r) = rho G r / 2, a plug r < rPlug = 2 tau_y/(rho G) above phiC, and
///   U(r) = int_max(r, rPlug)^R gd(tau(s)) ds,
///   Q = int_0^R 2 pi r U dr = pi int_rPlug^R r^2 gd(tau(r)) dr
/// (by parts, with U(R) = 0). Delta p / L = rho G.
class PipeProfile {
 public:
  PipeProfile(const NessSunLaw& law, double phi, double G, double R)
      : law_(law), phi_(phi), G_(G), R_(R) {
    const double rho = law.material().rho;
    tauWall_ = 0.5 * rho * G * R;
    rPlug_ = std::min(R, 2.0 * law.yieldStress(phi) / (rho * G));
  }

  double wallShearStress() const { return tauWall_; }  ///< [Pa]
  double plugRadius() const { return rPlug_; }          ///< [m]
  double pressureGradient() const { return law_.material().rho * G_; }  ///< -dp/dx [Pa/m]
  double shearRateAt(double r) const {
    return shearRateForStress(law_, phi_, 0.5 * law_.material().rho * G_ * r);
  }
  /// U at radius r in [0, R]
  double velocity(double r) const {
    auto gd = [this](double s) { return shearRateAt(s); };
    return integrate(gd, std::max(std::fabs(r), rPlug_), R_);
  }
  /// Volume flow rate [m^3/s]
  double flowRate() const {
    auto f = [this](double r) { return r * r * shearRateAt(r); };
    return M_PI * integrate(f, rPlug_, R_);
  }

 private:
  const NessSunLaw& law_;
  double phi_, G_, R_;
  double tauWall_ = 0.0, rPlug_ = 0.0;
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

/// Steady shear-induced migration in the plane channel of ChannelProfile,
/// by the suspension balance model (src/suspensionMigration): at steady
/// state the gradient-direction particle stress is uniform across the gap,
/// so P(phi(s), gammaDot(s)) = P0 everywhere, while the momentum balance
/// gives sigma_xy = rho G s. With sigma = mu(K) P the two fix the state at
/// each s: mu(K) = rho G s/P0 gives K, K = (etaHat gHat + alphaK gHat^2)/PHat0
/// gives gHat, and P(phi, gHat) = P0 gives phi. Where rho G s < mu(0) P0 the
/// material is a plug at rest relative to itself, with PQS(phi) = P0. P0 is
/// set by the mean solid fraction. Independent of lambda2, lambda3, the
/// mobility and the hindrance, and of any mesh or transport scheme.
class ChannelMigrationProfile {
 public:
  ChannelMigrationProfile(const NessSunLaw& law, double phiMean, double G, double h)
      : law_(law), G_(G), h_(h) {
    if (!(phiMean > 0.0 && phiMean < 1.0)) throw std::invalid_argument("ChannelMigrationProfile: phi in (0, 1)");
    // the mean phi grows with P0: bisect in ln P0 between bracketing values
    double lo = 1e-12, hi = 1e-12;
    while (meanPhi(hi) < phiMean) {
      hi *= 4.0;
      if (hi > 1e12) throw std::runtime_error("ChannelMigrationProfile: no particle pressure gives this mean phi");
    }
    for (int it = 0; it < 200 && hi / lo > 1 + 1e-14; ++it) {
      const double m = std::sqrt(lo * hi);
      (meanPhi(m) < phiMean ? lo : hi) = m;
    }
    PHat0_ = std::sqrt(lo * hi);
  }

  double pressure() const { return PHat0_ * law_.stressScale(); }  ///< P0 [Pa]
  /// half-width of the plug [m]: rho G s < mu(0) P0
  double plugHalfWidth() const { return std::min(h_, mu0() * pressure() / (law_.material().rho * G_)); }
  /// gammaDot [1/s] at distance s from the centreline
  double shearRateAt(double s) const { return gHat(s, PHat0_) / law_.timeScale(); }
  /// phi at y in [0, 2h]
  double solidFraction(double y) const { return phiAt(std::fabs(y - h_), PHat0_); }
  /// U at y in [0, 2h] (no slip at the walls)
  double velocity(double y) const {
    const double s0 = std::max(std::fabs(y - h_), plugHalfWidth());
    return integrate([this](double s) { return shearRateAt(s); }, s0, h_);
  }

 private:
  double mu0() const { return stressRatio(law_.coefficients().stressRatio, 0.0).mu; }

  /// gHat at s for a pressure PHat0 (0 in the plug)
  double gHat(double s, double PHat0) const {
    const double mu = law_.material().rho * G_ * s / (PHat0 * law_.stressScale());
    const StressRatioParams& sr = law_.coefficients().stressRatio;
    if (mu <= mu0()) return 0.0;
    double klo = 0.0, khi = 1.0;
    while (stressRatio(sr, khi).mu < mu) {
      khi *= 4.0;
      if (khi > 1e30) throw std::runtime_error("ChannelMigrationProfile: the stress ratio law cannot reach this shear/pressure ratio");
    }
    for (int it = 0; it < 200 && khi - klo > 1e-15 * khi; ++it) {
      const double m = 0.5 * (klo + khi);
      (stressRatio(sr, m).mu < mu ? klo : khi) = m;
    }
    const double K = 0.5 * (klo + khi), eta = law_.etaHat(), aK = sr.alphaK;
    if (aK <= 0.0) return K * PHat0 / eta;
    // aK g^2 + eta g - K P = 0, the positive root without cancellation
    const double disc = std::sqrt(eta * eta + 4.0 * aK * K * PHat0);
    return 2.0 * K * PHat0 / (eta + disc);
  }

  /// phi with PHat(phi, gHat(s)) = PHat0 (P grows with phi at fixed rate)
  double phiAt(double s, double PHat0) const {
    const double g = gHat(s, PHat0);
    const NessSunCoefficients& c = law_.coefficients();
    const double eta = law_.etaHat();
    auto P = [&](double phi) { return evaluateNessSun(c, phi, std::max(g, 1e-300), eta).PHat; };
    double lo = 0.0, hi = 0.999999;
    if (P(lo) >= PHat0) return 0.0;  // the law's P does not vanish at phi -> 0
    if (P(hi) <= PHat0) return hi;
    for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
      const double m = 0.5 * (lo + hi);
      (P(m) < PHat0 ? lo : hi) = m;
    }
    return 0.5 * (lo + hi);
  }

  double meanPhi(double PHat0) const {
    const double sy = std::min(h_, mu0() * PHat0 * law_.stressScale() / (law_.material().rho * G_));
    const double plug = sy > 0.0 ? phiAt(0.0, PHat0) * sy : 0.0;
    return (plug + integrate([&](double s) { return phiAt(s, PHat0); }, sy, h_, 32)) / h_;
  }

  const NessSunLaw& law_;
  double G_, h_;
  double PHat0_ = 0.0;
};

/// The shape at rest of a yield-stress material (yield stress tau_y, density
/// rho) released from a cylinder of radius R0 and height H0 on a plate, with
/// no inertia and no surface tension, in the two limits of Roussel & Coussot
/// (J. Rheol. 49, 705, 2005):
///  - spread (final height << final radius): the shallow layer is at yield on
///    the plate, rho g h |dh/dr| = tau_y, so h(r) = sqrt(2 tau_y (R - r)/(rho g))
///    and its volume 2 pi int_0^R r h dr = Omega gives
///    R = (225 rho g Omega^2 / (128 pi^2 tau_y))^(1/5);
///  - slump (Pashias et al. 1996): the column yields below the depth where its
///    axial stress reaches sigma_y = c tau_y and each yielded layer spreads
///    until it is at yield, s/H0 = 1 - c t (1 - ln(c t)), t = tau_y/(rho g H0),
///    for c t < 1 (no slump above). Pashias took c = 2 (Tresca); a
///    generalised-Newtonian model (stress 2 mu D, gammaDot = sqrt(2 D:D))
///    yields in uniaxial compression at sqrt(3) tau_y (von Mises).
class SlumpPrediction {
 public:
  SlumpPrediction(double tauY, double rho, double g, double R0, double H0)
      : tauY_(tauY), rho_(rho), g_(g), R0_(R0), H0_(H0) {
    if (!(tauY > 0 && rho > 0 && g > 0 && R0 > 0 && H0 > 0))
      throw std::invalid_argument("SlumpPrediction: tau_y, rho, g, R0 and H0 must be positive");
  }

  double volume() const { return M_PI * R0_ * R0_ * H0_; }  ///< Omega [m^3]
  /// t = tau_y / (rho g H0)
  double dimensionlessYieldStress() const { return tauY_ / (rho_ * g_ * H0_); }

  /// Final radius of the spread regime [m]
  double spreadRadius() const {
    const double omega = volume();
    return std::pow(225.0 * rho_ * g_ * omega * omega / (128.0 * M_PI * M_PI * tauY_), 0.2);
  }
  /// Height of the spread layer at radius r [m] (0 beyond the spread radius)
  double spreadHeight(double r) const {
    const double R = spreadRadius();
    return r < R ? std::sqrt(2.0 * tauY_ * (R - r) / (rho_ * g_)) : 0.0;
  }

  /// Final slump over the initial height, s/H0, yield in compression at c tau_y
  double slump(double c) const {
    const double ct = c * dimensionlessYieldStress();
    return ct < 1.0 ? 1.0 - ct * (1.0 - std::log(ct)) : 0.0;
  }

 private:
  double tauY_, rho_, g_, R0_, H0_;
};

}  // namespace suspension

#endif
