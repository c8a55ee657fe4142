// The pair-force loop: lubrication and contact over the neighbour list,
// forces and torques on every particle, and the pair sums the stress and
// fabric need. OpenMP over rows of the half list with per-thread force
// buffers reduced in thread order: no races, no atomics, and results that
// depend on the thread count only through the order of floating-point sums.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "../state/Box.hpp"
#include "../state/NeighbourList.hpp"
#include "../state/Particles.hpp"
#include "PairForces.hpp"

namespace demShear {

using Mat3 = Eigen::Matrix3d;

/// Angular bins of the xy-plane distributions (Fig. 4): the angle of the
/// pair direction n (or of the relative velocity) folded into [0, pi)
constexpr int kAngleBins = 36;

inline int angleBin(double x, double y) noexcept {
  double a = std::atan2(y, x);
  if (a < 0.0) a += M_PI;
  int b = int(a / M_PI * kAngleBins);
  return b >= kAngleBins ? kAngleBins - 1 : b;
}

/// Pair sums of one force evaluation
struct PairSums {
  Mat3 contactVirial = Mat3::Zero();  ///< sum over pairs of r_ij F_ij^c
  Mat3 fluidVirial = Mat3::Zero();    ///< sum over pairs of r_ij F_ij^l
  Mat3 contactFabric = Mat3::Zero();  ///< sum of n n over pairs with h < 0
  Mat3 lubFabric = Mat3::Zero();      ///< sum of n n over pairs with 0 < h <= hOuter d_ij
  long contacts = 0;
  long lubricated = 0;
  // Fig. 4: force magnitudes by direction of n in the xy plane, and the
  // peculiar relative velocity of interacting pairs by its own direction
  double contactByAngle[kAngleBins] = {};
  double lubByAngle[kAngleBins] = {};
  double relVelByAngle[kAngleBins] = {};

  PairSums& operator+=(const PairSums& o) {
    for (int b = 0; b < kAngleBins; ++b) {
      contactByAngle[b] += o.contactByAngle[b];
      lubByAngle[b] += o.lubByAngle[b];
      relVelByAngle[b] += o.relVelByAngle[b];
    }
    contactVirial += o.contactVirial;
    fluidVirial += o.fluidVirial;
    contactFabric += o.contactFabric;
    lubFabric += o.lubFabric;
    contacts += o.contacts;
    lubricated += o.lubricated;
    return *this;
  }
};

class ForceField {
 public:
  LubricationParams lubrication;
  ContactParams contact;
  bool withLubrication = true;

  std::vector<double> fx, fy, fz, tx, ty, tz;  ///< totals per particle

  /// Largest centre distance at which any pair interacts, for the list
  double range(double maxRadius) const {
    const double dmax = 2.0 * maxRadius;
    return 2.0 * maxRadius + gapFactor() * dmax / 2.0;
  }
  /// A pair interacts for h < gapFactor() d_ij
  double gapFactor() const { return withLubrication ? lubrication.hOuter : 0.0; }

  /// Evaluate all forces; advances the tangential springs by dt. The pair
  /// sums (virial, fabric) are accumulated only when `withSums` (on the
  /// steps that are sampled): they are zero otherwise.
  PairSums compute(const Particles& p, const LeesEdwardsBox& box, NeighbourList& list, double dt,
                   bool withSums = true);

 private:
  template <bool Lub, bool Sums>
  PairSums computeImpl(const Particles& p, const LeesEdwardsBox& box, NeighbourList& list,
                       double dt);
  std::vector<std::vector<double>> buffers_;  ///< per thread: 6 N
};

}  // namespace demShear
