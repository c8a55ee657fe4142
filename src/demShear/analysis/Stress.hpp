// Bulk stress, eqs. 3a-3c, as full tensors, and the fabric tensor, eq. 4.
//
// Sign convention: the Cauchy stress, tension positive,
//     sigma = -(1/V) [ sum_pairs r_ij F_ij + sum_i m_i v'_i v'_i ],
// so that the pressure P = -tr(sigma)/3 is positive in compression and
// sigma_xy is positive for a positive shear rate (eqs. 3 in the paper give
// the magnitudes with the opposite overall sign). v'_i is the velocity with
// the affine streaming gammaDot (y - Ly/2) x removed.
#pragma once

#include <Eigen/Core>

#include "../physics/ForceField.hpp"
#include "../state/Box.hpp"
#include "../state/Particles.hpp"

namespace demShear {

struct StressSample {
  Mat3 contact = Mat3::Zero();
  Mat3 fluid = Mat3::Zero();
  Mat3 kinetic = Mat3::Zero();
  Mat3 total() const { return contact + fluid + kinetic; }
  static double pressure(const Mat3& s) { return -s.trace() / 3.0; }
};

inline Mat3 kineticStress(const Particles& p, const LeesEdwardsBox& box) {
  Mat3 k = Mat3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 v(p.vx[i] - box.streaming(p.y[i]), p.vy[i], p.vz[i]);
    k += p.mass[i] * v * v.transpose();
  }
  return -k / box.volume();
}

inline StressSample stressSample(const PairSums& s, const Particles& p, const LeesEdwardsBox& box) {
  StressSample out;
  out.contact = -s.contactVirial / box.volume();
  out.fluid = -s.fluidVirial / box.volume();
  out.kinetic = kineticStress(p, box);
  return out;
}

/// Fabric A = <n n> - I/3 over a set of pairs (eq. 4); zero for no pairs
inline Mat3 fabric(const Mat3& sumNN, long count) {
  if (count == 0) return Mat3::Zero();
  return sumNN / double(count) - Mat3::Identity() / 3.0;
}

}  // namespace demShear
