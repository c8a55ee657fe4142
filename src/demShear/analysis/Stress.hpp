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
#include <cmath>
#include <vector>

#include "BlockAverage.hpp"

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

/// The normal stress ratio sigma_kk/sigma_xx of a run (the suspension
/// balance model's lambda2, k = y, and lambda3, k = z; sigma tension
/// positive, so both are positive for a compressive particle stress): the
/// ratio of the steady means, its error the block error of the linearised
/// ratio, sigma_kk - r sigma_xx, over |mean sigma_xx| (which keeps the two
/// series' correlation: a constant ratio has no error however the stresses
/// fluctuate)
inline MeanError normalStressRatio(const std::vector<Mat3>& steady, int k) {
  std::vector<double> xx, kk;
  for (const Mat3& m : steady) xx.push_back(m(0, 0)), kk.push_back(m(k, k));
  const double xxMean = blockAverage(xx).mean, r = blockAverage(kk).mean / xxMean;
  std::vector<double> lin;
  for (std::size_t i = 0; i < xx.size(); ++i) lin.push_back(kk[i] - r * xx[i]);
  return {r, blockAverage(lin).error / std::fabs(xxMean)};
}

}  // namespace demShear
