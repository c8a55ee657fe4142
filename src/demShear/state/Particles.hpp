// Particle state, structure of arrays. Reduced units throughout demShear:
// the small-particle diameter d, the density rho and the contact stiffness
// kn are 1, so the time unit is t0 = sqrt(rho d^3/kn), the stress unit kn/d,
// gammaDot is gammaDotHat and the fluid viscosity is etaHat.
#pragma once

#include <cstddef>
#include <array>
#include <vector>

#include "Box.hpp"

namespace demShear {

/// d_ij = d_i d_j/(d_i + d_j) from the radii: the length of eqs. 1a-1b and of
/// the lubrication range (the list's pair ranges and the force loop's)
inline double reducedDiameter(double ai, double aj) noexcept {
  return (2.0 * ai) * (2.0 * aj) / (2.0 * ai + 2.0 * aj);
}

struct Particles {
  std::vector<double> x, y, z;     ///< positions [d]
  std::vector<double> vx, vy, vz;  ///< lab-frame velocities [d/t0]
  std::vector<double> wx, wy, wz;  ///< angular velocities [1/t0]
  std::vector<double> radius;      ///< [d]
  std::vector<double> mass;        ///< rho pi d_i^3/6 [rho d^3]
  std::vector<double> inertia;     ///< m_i d_i^2/10 [rho d^5]
  std::vector<double> invMass, invInertia;  ///< 1/mass, 1/inertia (the integrator multiplies)

  std::size_t size() const noexcept { return x.size(); }

  /// The arrays that hold the state (what a checkpoint keeps): positions,
  /// velocities, spins and radii; P is Particles or const Particles
  template <class P>
  static auto stateFieldsOf(P& p) {
    return std::array{&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz, &p.radius};
  }
  /// Those and the ones that follow from the radii (setRadius): every
  /// per-particle array
  template <class P>
  static auto fieldsOf(P& p) {
    const auto s = stateFieldsOf(p);
    return std::array{s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7], s[8], s[9],
                      &p.mass, &p.inertia, &p.invMass, &p.invInertia};
  }

  void resize(std::size_t n) {
    for (auto* v : fieldsOf(*this)) v->assign(n, 0.0);
  }

  Vec3 position(std::size_t i) const { return {x[i], y[i], z[i]}; }
  Vec3 velocity(std::size_t i) const { return {vx[i], vy[i], vz[i]}; }
  Vec3 spin(std::size_t i) const { return {wx[i], wy[i], wz[i]}; }

  /// Set radius with density 1: mass and moment of inertia of a solid sphere
  void setRadius(std::size_t i, double a) {
    radius[i] = a;
    const double d = 2.0 * a;
    mass[i] = M_PI * d * d * d / 6.0;
    inertia[i] = mass[i] * d * d / 10.0;
    invMass[i] = 1.0 / mass[i];
    invInertia[i] = 1.0 / inertia[i];
  }

  /// Reorder: particle k becomes the old particle order[k]
  void permute(const std::vector<std::size_t>& order) {
    for (auto* v : fieldsOf(*this)) {
      std::vector<double> old(*v);
      for (std::size_t k = 0; k < order.size(); ++k) (*v)[k] = old[order[k]];
    }
  }

  double solidVolume() const {
    double v = 0.0;
    for (double a : radius) v += 4.0 / 3.0 * M_PI * a * a * a;
    return v;
  }
};

}  // namespace demShear
