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
// and the steady states of shear-induced migration (the suspension balance
// model) in the channel and in Taylor-Couette, where phi varies too: the
// particle-stress balance fixes P along the gradient, migrationState the
// local (phi, gammaDot).
//
// Integration: composite Gauss-Legendre (8 points) on panels that are split
// at the yield surface (the rate has a kink there), so the integrals are
// accurate to ~1e-12 relative, independent of any mesh.
#ifndef SUSPENSION_SEMI_ANALYTIC_PROFILES_HPP
#define SUSPENSION_SEMI_ANALYTIC_PROFILES_HPP

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "FlowCurve.hpp"
#include "MigrationLaw.hpp"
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

/// int_a^b U(s) w(s) ds plus the plug's U(a) M0, with U(s) = int_s^b gd (a
/// no-slip wall at b, a plug of weight M0 = int_0^a w inside a): by parts
/// int_a^b gd(s) M(s) ds, M(s) = M0 + int_a^s w, cumulative over the panels.
/// The flow-weighted integrals of the migration profiles' delivered phi
inline double integrateByParts(const std::function<double(double)>& gd, const std::function<double(double)>& w,
                               double a, double b, double M0, int panels) {
  const double h = (b - a) / panels;
  double M = M0, sum = 0.0;
  for (int k = 0; k < panels; ++k) {
    const double lo = a + k * h;
    sum += integrate([&](double s) { return gd(s) * (M + integrate(w, lo, s, 1)); }, lo, lo + h, 1);
    M += integrate(w, lo, lo + h, 1);
  }
  return sum;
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

/// The steady state of the suspension balance model at a point where the
/// shear stress is tau and the particle pressure P (both from the momentum
/// and particle-stress balances of the flow): with sigma = mu(K) P,
/// mu(K) = tau/P gives K, K = (etaHat gHat + alphaK gHat^2)/PHat gives gHat,
/// and P(phi, gHat) = P gives phi. Where tau < mu(0) P the material is at
/// rest (gHat = 0) with PQS(phi) = P. It depends on the law alone: not on
/// lambda2, lambda3, the mobility or the hindrance.
struct MigrationState {
  double phi = 0.0;
  double gHat = 0.0;  ///< dimensionless shear rate (0 at rest)
};

/// mu(0): below this shear/pressure ratio the material is at rest
inline double restStressRatio(const NessSunLaw& law) {
  return stressRatio(law.coefficients().stressRatio, 0.0).mu;
}

/// The state where the shear stress is tau and the law's own pressure P
inline MigrationState lawMigrationState(const NessSunLaw& law, double tau, double P) {
  const StressRatioParams& sr = law.coefficients().stressRatio;
  const double PHat = P / law.stressScale(), mu = tau / P;
  MigrationState st;
  if (mu > restStressRatio(law)) {
    double klo = 0.0, khi = 1.0;
    while (stressRatio(sr, khi).mu < mu) {
      khi *= 4.0;
      if (khi > 1e30) throw std::runtime_error("migrationState: the stress ratio law cannot reach this shear/pressure ratio");
    }
    for (int it = 0; it < 200 && khi - klo > 1e-15 * khi; ++it) {
      const double m = 0.5 * (klo + khi);
      (stressRatio(sr, m).mu < mu ? klo : khi) = m;
    }
    const double K = 0.5 * (klo + khi), eta = law.etaHat(), aK = sr.alphaK;
    // aK g^2 + eta g - K P = 0, the positive root without cancellation
    st.gHat = aK <= 0.0 ? K * PHat / eta : 2.0 * K * PHat / (eta + std::sqrt(eta * eta + 4.0 * aK * K * PHat));
  }
  // phi with PHat(phi, gHat) = PHat (P grows with phi at a fixed rate)
  const NessSunCoefficients& c = law.coefficients();
  const double eta = law.etaHat(), g = std::max(st.gHat, 1e-300);
  auto Pof = [&](double phi) { return evaluateNessSun(c, phi, g, eta).PHat; };
  double lo = 0.0, hi = 0.999999;
  if (Pof(lo) >= PHat) return st;  // phi 0: the law's P does not vanish at phi -> 0
  if (Pof(hi) <= PHat) {
    st.phi = hi;
    return st;
  }
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double m = 0.5 * (lo + hi);
    (Pof(m) < PHat ? lo : hi) = m;
  }
  st.phi = 0.5 * (lo + hi);
  return st;
}

/// x > 0 with f(x) = target for f increasing, from a bracket [lo, hi] that
/// the call widens by factors of 4 (within [1e-300, 1e300]): the Illinois
/// variant of false position on ln x, to a relative 1e-14 in x
inline double solveIncreasing(const std::function<double(double)>& f, double target, double lo,
                              double hi, const char* what) {
  double flo = f(lo) - target, fhi = f(hi) - target;
  while (flo > 0.0) {
    if (lo < 1e-300) throw std::runtime_error(std::string(what) + ": no bracket below");
    hi = lo, fhi = flo, lo /= 4.0, flo = f(lo) - target;
  }
  while (fhi < 0.0) {
    if (hi > 1e300) throw std::runtime_error(std::string(what) + ": no bracket above");
    lo = hi, flo = fhi, hi *= 4.0, fhi = f(hi) - target;
  }
  double a = std::log(lo), b = std::log(hi);
  int side = 0;
  for (int it = 0; it < 200 && b - a > 1e-14; ++it) {
    double m = (fhi - flo) > 0.0 ? b - fhi * (b - a) / (fhi - flo) : 0.5 * (a + b);
    if (!(m > a && m < b)) m = 0.5 * (a + b);
    const double fm = f(std::exp(m)) - target;
    if (fm == 0.0) return std::exp(m);
    if (fm < 0.0) {
      a = m, flo = fm;
      if (side == -1) fhi *= 0.5;
      side = -1;
    } else {
      b = m, fhi = fm;
      if (side == 1) flo *= 0.5;
      side = 1;
    }
  }
  return std::exp(0.5 * (a + b));
}

/// The state where the shear stress is tau and the migration's pressure P:
/// the law's pressure Pl = P/s(phi) with s = dilutePressureFactor(phi,
/// phiDilute) (src/suspensionMigration/MigrationLaw.hpp, as in the function
/// object), so below phiDilute Pl is found such that s(phi(Pl)) Pl = P
/// (increasing in Pl: a larger law pressure at the same tau is a denser
/// state); the shear stress mu(K) Pl is the law's, as the viscosity's.
inline MigrationState migrationState(const NessSunLaw& law, double tau, double P,
                                     double phiDilute = kDefaultPhiDilute) {
  const MigrationState st = lawMigrationState(law, tau, P);
  if (!(st.phi < phiDilute)) return st;
  auto carried = [&](double Pl) {
    return dilutePressureFactor(lawMigrationState(law, tau, Pl).phi, phiDilute).value * Pl;
  };
  const double Pl = solveIncreasing(carried, P, P, 2.0 * P, "migrationState: the law's pressure below phiDilute");
  return lawMigrationState(law, tau, Pl);
}

/// A_gg = 3 lambda2/(1 + lambda2 + lambda3) at phi: the gradient-direction
/// share of the particle stress, -Sigma_gg = A_gg P (the law's ratios,
/// NormalStressRatios.hpp; a constant where they are)
inline double gradientShare(const NessSunLaw& law, double phi) {
  const NessSunCoefficients& c = law.coefficients();
  const RatiosAt a = normalStressRatios(c.normalStress, c.phiC, phi);
  return 3.0 * a.lambda2 / (1.0 + a.lambda2 + a.lambda3);
}

/// A state with its migration pressure P
struct StressedState {
  MigrationState state;
  double P = 0.0;
};

/// The state where the shear stress is tau and the gradient-direction
/// particle stress -Sigma_gg = A_gg(phi) P is Sigma: P = Sigma/A_gg where
/// the ratios are constant, else the fixed point P = Sigma/A_gg(phi(P))
/// (A_gg varies slowly with phi: d ln A_gg/d phi ~ 0.2 for demShear's
/// ratios, against d ln P/d phi ~ 20-50), to a relative 1e-15, or where that
/// does not settle in 30 iterations a bracketing solve of A_gg(phi(P)) P = Sigma
inline StressedState gradientStressState(const NessSunLaw& law, double tau, double Sigma, double phiDilute) {
  StressedState s;
  s.P = Sigma / gradientShare(law, law.coefficients().phiC);
  s.state = migrationState(law, tau, s.P, phiDilute);
  if (law.coefficients().normalStress.constant()) return s;
  for (int it = 0; it < 30; ++it) {
    const double next = Sigma / gradientShare(law, s.state.phi);
    const bool done = std::fabs(next - s.P) <= 1e-15 * s.P;
    s.P = next;
    s.state = migrationState(law, tau, s.P, phiDilute);
    if (done) return s;
  }
  // slow or cycling (near the ratios' kink at phiC, where phi moves fast
  // with P): A_gg(phi(P)) P increases with P, so bracket and solve
  s.P = solveIncreasing([&](double P) { return gradientShare(law, migrationState(law, tau, P, phiDilute).phi) * P; },
                        Sigma, s.P, s.P, "gradientStressState: A_gg(phi(P)) P = Sigma");
  s.state = migrationState(law, tau, s.P, phiDilute);
  return s;
}

/// Steady shear-induced migration in the plane channel of ChannelProfile,
/// by the suspension balance model (src/suspensionMigration): at steady
/// state the gradient-direction particle stress -Sigma_yy = A_gg(phi) P is
/// uniform across the gap (A_gg = 3 lambda2/(1 + lambda2 + lambda3), the
/// law's normal stress ratios), while the momentum balance gives sigma_xy =
/// rho G s at distance s from the centreline: gradientStressState(rho G s,
/// -Sigma_yy) at each s, a plug where rho G s < mu(0) P. Where the ratios
/// are constant, P itself is uniform and the profile does not depend on
/// them. Independent of the mobility and the hindrance, and of any mesh or
/// transport scheme. P0 follows from the mean phi: over the gap (a periodic
/// channel: what it holds) or weighted by the flow (Mean::Delivered: what
/// passes, the inflow's phi of a developing channel).
class ChannelMigrationProfile {
 public:
  enum class Mean { Area, Delivered };

  ChannelMigrationProfile(const NessSunLaw& law, double phiMean, double G, double h,
                          double phiDilute = kDefaultPhiDilute, Mean mean = Mean::Area)
      : law_(law), G_(G), h_(h), phiDilute_(phiDilute), shareC_(gradientShare(law, law.coefficients().phiC)) {
    if (!(phiMean > 0.0 && phiMean < 1.0)) throw std::invalid_argument("ChannelMigrationProfile: phi in (0, 1)");
    auto f = [&](double P) { return mean == Mean::Area ? meanPhi(P) : deliveredMean(P); };
    P0_ = solveIncreasing(f, phiMean, 1e-3 * law.stressScale(), 1e-3 * law.stressScale(),
                          "ChannelMigrationProfile: the mean phi");
  }

  /// the flow rate per unit depth [m^2/s]: 2 int_sy^h s gammaDot ds
  double flowRate() const { return flowRate(P0_); }
  double areaMeanSolidFraction() const { return meanPhi(P0_); }
  double deliveredSolidFraction() const { return deliveredMean(P0_); }

  /// P0 [Pa]: the plug's P (at phiC), and P everywhere where the ratios are
  /// constant; -Sigma_yy = A_gg(phiC) P0 across the gap
  double pressure() const { return P0_; }
  /// P at y in [0, 2h] [Pa]
  double pressure(double y) const { return state(std::fabs(y - h_), P0_).P; }
  /// half-width of the plug [m]: rho G s < mu(0) P0
  double plugHalfWidth() const { return plugHalfWidth(P0_); }
  /// gammaDot [1/s] at distance s from the centreline
  double shearRateAt(double s) const { return state(s, P0_).state.gHat / law_.timeScale(); }
  /// phi at y in [0, 2h]
  double solidFraction(double y) const { return state(std::fabs(y - h_), P0_).state.phi; }
  /// U at y in [0, 2h] (no slip at the walls)
  double velocity(double y) const {
    const double s0 = std::max(std::fabs(y - h_), plugHalfWidth());
    return integrate([this](double s) { return shearRateAt(s); }, s0, h_);
  }

 private:
  StressedState state(double s, double P0) const {
    return gradientStressState(law_, law_.material().rho * G_ * s, shareC_ * P0, phiDilute_);
  }
  // the plug edge is at phiC (the law's rate -> 0 there), so its P is P0
  double plugHalfWidth(double P0) const {
    return std::min(h_, restStressRatio(law_) * P0 / (law_.material().rho * G_));
  }
  double meanPhi(double P0) const {
    const double sy = plugHalfWidth(P0);
    const double plug = sy > 0.0 ? state(0.0, P0).state.phi * sy : 0.0;
    return (plug + integrate([&](double s) { return state(s, P0).state.phi; }, sy, h_, 32)) / h_;
  }
  // by parts, int_0^h U dy (a half) = int_sy^h s gammaDot ds
  double flowRate(double P0) const {
    const double sy = plugHalfWidth(P0);
    return 2.0 * integrate([&](double s) { return s * state(s, P0).state.gHat; }, sy, h_, 32) / law_.timeScale();
  }
  // int U phi ds / int U ds over the half gap (integrateByParts)
  double deliveredMean(double P0) const {
    const double sy = plugHalfWidth(P0);
    if (!(sy < h_)) return meanPhi(P0);  // no flow: what the channel holds
    const double plug = sy > 0.0 ? state(0.0, P0).state.phi * sy : 0.0;
    const double sum = integrateByParts([&](double s) { return state(s, P0).state.gHat; },
                                        [&](double s) { return state(s, P0).state.phi; }, sy, h_, plug, 32);
    return sum / law_.timeScale() / (0.5 * flowRate(P0));
  }

  const NessSunLaw& law_;
  double G_, h_, phiDilute_, shareC_;
  double P0_ = 0.0;
};

/// ln S(u) on [0, uEnd] from the ODE dy/du = f(u, y), y(0) = 0, by RK4 on
/// kSteps steps, and its cubic Hermite interpolant with the ODE's slopes at
/// the nodes: the radial balance of the particle stress of the
/// axisymmetric migrations (u = ln r/r0), where the normal stress ratios
/// vary with phi and so the exponent with the local state. The table is
/// kept for the last key (the profile's unknowns) and rebuilt for another.
class LogStressTable {
 public:
  static constexpr int kSteps = 64;

  /// y(u) for the table built for key (build(key, ...) first)
  double at(double u) const {
    const double h = uEnd_ / kSteps;
    const int k = std::min(kSteps - 1, std::max(0, int(u / h)));
    const double t = (u - k * h) / h, t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * y_[k] + (t3 - 2 * t2 + t) * h * slope_[k] + (-2 * t3 + 3 * t2) * y_[k + 1] +
           (t3 - t2) * h * slope_[k + 1];
  }
  /// the table of dy/du = f(u, y) over [0, uEnd], unless built for key already
  void build(const std::vector<double>& key, double uEnd, const std::function<double(double, double)>& f) {
    if (key == key_ && uEnd == uEnd_) return;
    const double h = uEnd / kSteps;
    y_.assign(kSteps + 1, 0.0);
    slope_.assign(kSteps + 1, 0.0);
    for (int k = 0; k < kSteps; ++k) {
      const double u = k * h, y = y_[k];
      const double k1 = f(u, y), k2 = f(u + 0.5 * h, y + 0.5 * h * k1), k3 = f(u + 0.5 * h, y + 0.5 * h * k2),
                   k4 = f(u + h, y + h * k3);
      slope_[k] = k1;
      y_[k + 1] = y + h * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0;
    }
    slope_[kSteps] = f(uEnd, y_[kSteps]);
    key_ = key, uEnd_ = uEnd;
  }

 private:
  std::vector<double> y_, slope_, key_;
  double uEnd_ = 0.0;
};

/// Steady shear-induced migration in the wide-gap Taylor-Couette cell of
/// TaylorCouetteProfile (inner cylinder Ri at Omega, outer Ro at rest), by
/// the suspension balance model. The particle stress Sigma_p = -(3P/(1 +
/// lambda2 + lambda3)) Q with Q = diag(lambda2, 1, lambda3) in (r, theta,
/// z) has a radial balance d Sigma_rr/dr + (Sigma_rr - Sigma_thetatheta)/r
/// = 0 at steady state. With S = -Sigma_rr = A_gg P and Sigma_thetatheta =
/// Sigma_rr/lambda2: d ln S/d ln r = beta = (1 - lambda2)/lambda2. Where the
/// ratios are constant (the law's defaults, or a --lambda2) S and P go as
/// (r/Ri)^beta; where they vary with phi (a calibration's,
/// NormalStressRatios.hpp) beta does too, and ln S(ln r) is integrated by
/// RK4 (64 steps across the gap, the local state at each stage). It depends
/// on lambda2 (and on lambda3 only through A_gg where the ratios vary), not
/// on the mobility or the hindrance. The torque balance gives tau(r) = taui
/// (Ri/r)^2. At each r the state is gradientStressState(tau(r), S(r)), at
/// rest beyond the band edge where tau/P falls to mu(0) (P there is S/
/// A_gg(phiC): the rate goes to zero at phiC). S(Ri) follows from the mean
/// phi (over the annulus' area) and taui from omega(Ri) = int_Ri^Ro
/// gammaDot/r dr = Omega.
class TaylorCouetteMigrationProfile {
 public:
  TaylorCouetteMigrationProfile(const NessSunLaw& law, double phiMean, double Ri, double Ro,
                                double Omega, double phiDilute = kDefaultPhiDilute)
      : law_(law), phiMean_(phiMean), Ri_(Ri), Ro_(Ro), phiDilute_(phiDilute),
        shareC_(gradientShare(law, law.coefficients().phiC)) {
    if (!(phiMean > 0.0 && phiMean < 1.0)) throw std::invalid_argument("TaylorCouetteMigrationProfile: phi in (0, 1)");
    if (!(Ro > Ri && Ri > 0.0)) throw std::invalid_argument("TaylorCouetteMigrationProfile: 0 < Ri < Ro");
    const double s = law.stressScale();
    tauI_ = solveIncreasing([this](double t) { return omegaInner(t); }, Omega, 1e-6 * s, 1e-6 * s,
                            "TaylorCouetteMigrationProfile: the inner rotation");
    Pi_ = innerPressure(tauI_);
  }

  /// S(Ri)/A_gg(phiC) [Pa]: P at the inner wall where the ratios are constant
  double innerPressure() const { return Pi_; }
  double pressure(double r) const { return state(r, tauI_, Pi_).P; }  ///< P(r) [Pa]
  double innerWallShearStress() const { return tauI_; }          ///< [Pa]
  double torquePerLength() const { return tauI_ * 2.0 * M_PI * Ri_ * Ri_; }  ///< [N]
  /// the radius beyond which the material is at rest (Ro if it shears everywhere)
  double bandEdge() const { return bandEdge(tauI_, Pi_); }
  double shearRateAt(double r) const { return state(r, tauI_, Pi_).state.gHat / law_.timeScale(); }
  double solidFraction(double r) const { return state(r, tauI_, Pi_).state.phi; }
  /// angular velocity at r: int_r^Ro gammaDot/r' dr' (outer wall at rest)
  double omega(double r) const { return omegaFrom(r, tauI_, Pi_); }
  double velocity(double r) const { return r * omega(r); }  ///< azimuthal [m/s]

 private:
  bool constantRatios() const { return law_.coefficients().normalStress.constant(); }
  double beta(double phi) const {
    const NessSunCoefficients& c = law_.coefficients();
    const double l2 = normalStressRatios(c.normalStress, c.phiC, phi).lambda2;
    return (1.0 - l2) / l2;
  }
  // ln(S/S(Ri)) at u = ln(r/Ri), S(Ri) = shareC_ Pi
  double lnS(double u, double tauI, double Pi) const {
    if (constantRatios()) return beta(0.0) * u;
    const double S0 = shareC_ * Pi;
    table_.build({tauI, Pi}, std::log(Ro_ / Ri_), [&](double v, double y) {
      return beta(gradientStressState(law_, tauI * std::exp(-2.0 * v), S0 * std::exp(y), phiDilute_).state.phi);
    });
    return table_.at(u);
  }
  StressedState state(double r, double tauI, double Pi) const {
    const double u = std::log(r / Ri_);
    return gradientStressState(law_, tauI * std::exp(-2.0 * u), shareC_ * Pi * std::exp(lnS(u, tauI, Pi)), phiDilute_);
  }
  // tau/P = mu(0) at the edge, where P = S/A_gg(phiC) = Pi exp(lnS): ln tau
  // - ln(mu0 P) falls with r (d ln S/d ln r = beta > -2)
  double bandEdge(double tauI, double Pi) const {
    const double mu0 = restStressRatio(law_);
    if (constantRatios())
      return std::min(Ro_, Ri_ * std::pow(tauI / (mu0 * Pi), 1.0 / (2.0 + beta(0.0))));
    auto g = [&](double u) { return std::log(tauI / (mu0 * Pi)) - 2.0 * u - lnS(u, tauI, Pi); };
    double lo = 0.0, hi = std::log(Ro_ / Ri_);
    if (g(hi) >= 0.0) return Ro_;
    if (g(lo) <= 0.0) return Ri_;
    for (int it = 0; it < 100 && hi - lo > 1e-15; ++it) {
      const double m = 0.5 * (lo + hi);
      (g(m) > 0.0 ? lo : hi) = m;
    }
    return Ri_ * std::exp(0.5 * (lo + hi));
  }
  double meanPhi(double tauI, double Pi) const {
    const double edge = std::max(Ri_, bandEdge(tauI, Pi));
    auto f = [&](double r) { return r * state(r, tauI, Pi).state.phi; };
    const double sum = integrate(f, Ri_, edge, 32) + integrate(f, edge, Ro_, 16);
    return 2.0 * sum / (Ro_ * Ro_ - Ri_ * Ri_);
  }
  double innerPressure(double tauI) const {
    return solveIncreasing([&](double Pi) { return meanPhi(tauI, Pi); }, phiMean_, tauI, tauI,
                           "TaylorCouetteMigrationProfile: the mean phi");
  }
  double omegaFrom(double r, double tauI, double Pi) const {
    const double edge = bandEdge(tauI, Pi);
    if (r >= edge) return 0.0;
    auto f = [&](double rr) { return state(rr, tauI, Pi).state.gHat / (law_.timeScale() * rr); };
    return integrate(f, r, edge, 32);
  }
  double omegaInner(double tauI) const { return omegaFrom(Ri_, tauI, innerPressure(tauI)); }

  const NessSunLaw& law_;
  double phiMean_, Ri_, Ro_, phiDilute_, shareC_;
  double tauI_ = 0.0, Pi_ = 0.0;
  mutable LogStressTable table_;
};

/// Steady shear-induced migration in the pipe of PipeProfile (radius R,
/// driven by the kinematic pressure gradient G), by the suspension balance
/// model. Flow along z, gradient r, vorticity theta: with S = -Sigma_rr =
/// A_gg P (A_gg = 3 lambda2/(1 + lambda2 + lambda3)) and Sigma_thetatheta =
/// (lambda3/lambda2) Sigma_rr, the radial balance d Sigma_rr/dr + (Sigma_rr -
/// Sigma_thetatheta)/r = 0 gives d ln S/d ln r = -(lambda2 - lambda3)/lambda2:
/// S falls outwards as r^-(lambda2 - lambda3)/lambda2 where the ratios are
/// constant (integrated by RK4 with the local state where they vary). The
/// momentum balance gives tau = rho G r/2. At each r of the sheared zone the
/// state is gradientStressState(tau, S); it ends inwards at the plug edge
/// r_p, where tau = mu(0) P0 and phi -> phiC (P0 = S/A_gg(phiC) there).
/// The plug is at rest, and a material at rest has no shear to orient its
/// particle stress: it is isotropic there, P = S(r_p) (Sigma_rr continuous
/// across the edge, P jumping by A_gg(phiC)), uniform to the axis, phi from
/// P_QS(phi) = P. (The alternative, the creep shear's frame continued into
/// the plug, makes S ~ r^-(lambda2 - lambda3)/lambda2 grow without bound at
/// the axis; with P_QS ~ (phi - phiC)^(2/3) the plug's phi is phiC + O(1e-10)
/// either way, so phi, U and the flow rate do not depend on the choice; P in
/// the plug does.) P0 follows from the mean phi: over the cross-section's
/// area (a periodic pipe: what it holds) or weighted by the flow
/// (Mean::Delivered: what a pump delivers, the mix's phi).
class PipeMigrationProfile {
 public:
  enum class Mean { Area, Delivered };

  PipeMigrationProfile(const NessSunLaw& law, double phiMean, double G, double R, Mean mean = Mean::Area,
                       double phiDilute = kDefaultPhiDilute)
      : law_(law), G_(G), R_(R), phiDilute_(phiDilute), shareC_(gradientShare(law, law.coefficients().phiC)) {
    if (!(phiMean > 0.0 && phiMean < 1.0)) throw std::invalid_argument("PipeMigrationProfile: phi in (0, 1)");
    if (!(G > 0.0 && R > 0.0)) throw std::invalid_argument("PipeMigrationProfile: G and R must be > 0");
    auto f = [&](double P0) { return mean == Mean::Area ? areaMean(P0) : deliveredMean(P0); };
    P0_ = solveIncreasing(f, phiMean, 1e-3 * law.stressScale(), 1e-3 * law.stressScale(),
                          "PipeMigrationProfile: the mean phi");
  }

  /// P at the plug edge (sheared side) [Pa]: P0 = S(r_p)/A_gg(phiC)
  double edgePressure() const { return P0_; }
  double plugRadius() const { return plugRadius(P0_); }  ///< r_p [m]
  double wallShearStress() const { return 0.5 * law_.material().rho * G_ * R_; }  ///< [Pa]
  double pressureGradient() const { return law_.material().rho * G_; }  ///< -dp/dx [Pa/m]
  double solidFraction(double r) const { return state(std::fabs(r), P0_).state.phi; }
  double pressure(double r) const { return state(std::fabs(r), P0_).P; }  ///< P(r) [Pa]
  double shearRateAt(double r) const { return state(std::fabs(r), P0_).state.gHat / law_.timeScale(); }
  /// U at r in [0, R] (no slip at the wall)
  double velocity(double r) const {
    return integrate([this](double s) { return shearRateAt(s); }, std::max(std::fabs(r), plugRadius()), R_);
  }
  /// Q = pi int_rp^R r^2 gammaDot dr [m^3/s]
  double flowRate() const { return flowRate(P0_); }
  /// the area mean of phi and the delivered (flow-weighted) one
  double areaMeanSolidFraction() const { return areaMean(P0_); }
  double deliveredSolidFraction() const { return deliveredMean(P0_); }

 private:
  static constexpr int kPanels = 64;

  double tau(double r) const { return 0.5 * law_.material().rho * G_ * r; }
  double plugRadius(double P0) const {
    return std::min(R_, 2.0 * restStressRatio(law_) * P0 / (law_.material().rho * G_));
  }
  double gamma(double phi) const {  // (lambda2 - lambda3)/lambda2
    const NessSunCoefficients& c = law_.coefficients();
    const RatiosAt a = normalStressRatios(c.normalStress, c.phiC, phi);
    return (a.lambda2 - a.lambda3) / a.lambda2;
  }
  // ln(S(r)/S(r_p)) in the sheared zone, u = ln(r/r_p)
  double lnS(double u, double P0) const {
    if (law_.coefficients().normalStress.constant()) return -gamma(0.0) * u;
    const double rp = plugRadius(P0), Sp = shareC_ * P0;
    table_.build({P0}, std::log(R_ / rp), [&](double v, double y) {
      return -gamma(gradientStressState(law_, tau(rp * std::exp(v)), Sp * std::exp(y), phiDilute_).state.phi);
    });
    return table_.at(u);
  }
  StressedState state(double r, double P0) const {
    const double rp = plugRadius(P0), Sp = shareC_ * P0;
    if (r < rp) {  // at rest, isotropic: P = S(r_p)
      StressedState s;
      s.P = Sp;
      s.state = migrationState(law_, tau(r), Sp, phiDilute_);
      return s;
    }
    return gradientStressState(law_, tau(r), Sp * std::exp(lnS(std::log(r / rp), P0)), phiDilute_);
  }
  double flowRate(double P0) const {
    const double rp = plugRadius(P0);
    return M_PI * integrate([&](double r) { return r * r * state(r, P0).state.gHat; }, rp, R_, kPanels) /
           law_.timeScale();
  }
  // (2/R^2) int_0^R phi r dr
  double areaMean(double P0) const {
    const double rp = plugRadius(P0);
    const double plug = rp > 0.0 ? integrate([&](double r) { return r * state(r, P0).state.phi; }, 0.0, rp, 4) : 0.0;
    return 2.0 * (plug + integrate([&](double r) { return r * state(r, P0).state.phi; }, rp, R_, kPanels)) /
           (R_ * R_);
  }
  // int u phi r dr / int u r dr (integrateByParts; int_0^R u r dr = Q/(2 pi))
  double deliveredMean(double P0) const {
    const double rp = plugRadius(P0);
    if (!(rp < R_)) return areaMean(P0);  // no flow: what the pipe holds (the limit)
    auto phiR = [&](double r) { return r * state(r, P0).state.phi; };
    const double plug = rp > 0.0 ? integrate(phiR, 0.0, rp, 4) : 0.0;
    const double sum = integrateByParts([&](double r) { return state(r, P0).state.gHat; }, phiR, rp, R_, plug, kPanels);
    return sum / law_.timeScale() / (flowRate(P0) / (2.0 * M_PI));
  }

  const NessSunLaw& law_;
  double G_, R_, phiDilute_, shareC_;
  double P0_ = 0.0;
  mutable LogStressTable table_;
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
