// The pair-force loop: lubrication and contact over the neighbour list,
// forces and torques on every particle, and the pair sums the stress and
// fabric need. OpenMP over rows of the half list with per-thread force
// buffers reduced in thread order: no races, no atomics, and results that
// depend on the thread count only through the order of floating-point sums.
// A row is done in two passes: the pairs that may be in range (the list's
// margins, see NeighbourList) are tested and those in range collected
// without a branch on the outcome, then their forces computed with the
// pair's constants (d_ij, eq. 1a-1b factors, reduced mass) kept per list build.
//
// The normal lubrication force (eq. 1a) is either a force of this loop
// (explicit) or, by default, integrated implicitly by
// dampNormalLubrication() inside each half kick: its resistance
// c = 3 pi etaF d_ij^2/(2h) reaches 1/hInner times the Stokes drag, so an
// explicit damper needs c dt/m_eff < 2, a time step ten times below the
// contact time at the paper's etaHat. Implicitly, pair by pair, the relative
// normal velocity follows the exact solution of
//     dv_n/dt = a_n - (c/m_eff) v_n
// over the half step h, with a_n the relative normal acceleration by the
// explicit forces of that kick (an exponential integrator):
//     v_n -> v_n exp(-y) + a_n h phi1(y),  y = c h/m_eff, phi1 = (1 - e^-y)/y.
// Unlike a plain exponential decay after the kick (Shardlow's splitting of
// dissipative particle dynamics), this keeps the terminal velocity of a
// pushed pair, a_n m_eff/c, for any y: the squeeze-flow mobility, which is
// what carries the fluid stress, does not depend on dt. The pairs are done
// one after the other (Gauss-Seidel), each conserving momentum, so the
// scheme is unconditionally stable; the fluid stress of a half step is that
// of its impulses, F = J/h. The tangential lubrication (logarithmic in h,
// ~200 times weaker at hInner) stays explicit.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <functional>
#include <utility>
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

/// Three readings of the paper's "radial force distributions" (Fig. 4: "the
/// radial directions (in the xy-plane) and relative magnitudes" of the pair
/// forces), each binned over [0, pi):
///  - ByPair: the force's magnitude |F| by the direction of the pair, n;
///  - ByForce: the magnitude of the force's xy part by that part's own
///    direction (a tangential force counts along its own line, at right
///    angles to n);
///  - SignedNormal: F.n by the direction of n, positive where the pair is
///    pushed apart (compression), negative where it is pulled together
///    (the lubrication of separating pairs).
enum RadialDefinition { kByPair = 0, kByForce = 1, kSignedNormal = 2, kRadialDefinitions = 3 };
inline const char* radialName(int d) {
  static const char* names[kRadialDefinitions] = {"byPair", "byForce", "signedNormal"};
  return names[d];
}
using RadialBins = double[kRadialDefinitions][kAngleBins];

/// Add the force F on i of a pair with unit vector n to every reading
inline void addRadial(RadialBins& bins, const Vec3& n, const Vec3& F) noexcept {
  const int pair = angleBin(n.x(), n.y());
  bins[kByPair][pair] += F.norm();
  bins[kByForce][angleBin(F.x(), F.y())] += std::hypot(F.x(), F.y());
  bins[kSignedNormal][pair] += F.dot(n);
}

/// Pair sums of one force evaluation
struct PairSums {
  Mat3 contactVirial = Mat3::Zero();  ///< sum over pairs of r_ij F_ij^c
  Mat3 fluidVirial = Mat3::Zero();    ///< sum over pairs of r_ij F_ij^l
  Mat3 contactFabric = Mat3::Zero();  ///< sum of n n over pairs with h < 0
  Mat3 lubFabric = Mat3::Zero();      ///< sum of n n over pairs with 0 < h <= hOuter d_ij
  long contacts = 0;
  long lubricated = 0;
  /// Power the lubrication takes from the particles, -(F.(v_i - v_j) + T_i.w_i
  /// + T_j.w_j) summed over pairs (the implicit dampers' by the energy their
  /// impulses take over the half step), and the power the Coulomb cut takes
  /// from the tangential springs at sliding contacts: in steady shear they add
  /// up to the power the shear puts in, V gammaDot sigma_yx (the springs store
  /// nothing on average)
  double lubricationDissipation = 0.0;
  double frictionDissipation = 0.0;
  // Fig. 4: the pair forces of each network in the xy plane (RadialDefinition),
  // and the peculiar relative velocity of interacting pairs by its own direction
  RadialBins contactRadial = {};
  RadialBins lubRadial = {};
  double relVelByAngle[kAngleBins] = {};

  PairSums& operator+=(const PairSums& o) {
    for (int b = 0; b < kAngleBins; ++b) {
      for (int d = 0; d < kRadialDefinitions; ++d) {
        contactRadial[d][b] += o.contactRadial[d][b];
        lubRadial[d][b] += o.lubRadial[d][b];
      }
      relVelByAngle[b] += o.relVelByAngle[b];
    }
    contactVirial += o.contactVirial;
    fluidVirial += o.fluidVirial;
    contactFabric += o.contactFabric;
    lubFabric += o.lubFabric;
    contacts += o.contacts;
    lubricated += o.lubricated;
    lubricationDissipation += o.lubricationDissipation;
    frictionDissipation += o.frictionDissipation;
    return *this;
  }
};

class ForceField {
 public:
  LubricationParams lubrication;
  ContactParams contact;
  bool withLubrication = true;
  /// The normal lubrication force as an implicit pair damper (default) or
  /// an explicit force
  bool implicitNormalLubrication = true;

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

  /// body(begin, end) for a thread's own particles [begin, end) (see ownedParticles)
  using OwnedBody = std::function<void(std::size_t, std::size_t)>;
  /// compute(), then in the same parallel region `kick` on each thread for
  /// the particles it owns as soon as their forces are summed, then the
  /// damper sweep of dampNormalLubrication(p, sums, withSums): the half of
  /// a step after the drift with one fork and join instead of three. The
  /// returned sums hold those of the sweep.
  PairSums computeKickDamp(Particles& p, const LeesEdwardsBox& box, NeighbourList& list, double dt,
                           bool withSums, const OwnedBody& kick);

  /// The implicit normal lubrication over a half step h = dt/2 of the last
  /// compute(), right after a half kick by the forces held here, on the
  /// pairs that compute() found (their decay factors computed there, once for
  /// the two half steps that use them);
  /// adds the fluid virial and Fig. 4 force bins of these forces to `sums`
  /// when `withSums`. Does nothing for explicit or no lubrication.
  ///
  /// Order: the pairs are grouped by the z slab of their lower sphere, slabs
  /// at least one interaction range thick, their number a multiple of 4
  /// where the box is thick enough (so that two threads share each colour
  /// evenly), else 2, or a single slab in a thin box. A pair of slab s
  /// touches only slabs s and s+1 (periodically), so with an even number of
  /// slabs the slabs s = c mod 2 of one colour c share no particle and run
  /// concurrently, each thread the slabs of its own z range (two threads: in
  /// colour 0 each touches only its own half of the box, in colour 1 only the
  /// pairs across the two planes where the halves meet are shared; three
  /// colours of slabs grouped by one sphere shared twice as many); the
  /// colours run one after the other, and each slab takes its pairs in row
  /// order. Every particle sees the same sequence of updates for any thread
  /// count and the sums are added slab by slab: neither the velocities nor
  /// the sums depend on which thread took which slab.
  ///
  /// The runs do this sweep fused into Integrator::step (sweepDampers inside
  /// its parallel regions); this stand-alone phase is step()'s reference in
  /// ForceFieldThreadsTest.
  void dampNormalLubrication(Particles& p, PairSums& sums, bool withSums);

  /// Whether dampNormalLubrication has dampers to sweep
  bool hasDampers() const;
  /// The sweep of dampNormalLubrication inside a parallel region that is
  /// running: every thread of the region calls it (its worksharing loops and
  /// barriers bind to that region; outside any region it runs on the calling
  /// thread alone); adds to (*part)[slab] when part is not null (sampled
  /// compute() only). Ends with a barrier: the velocities are final for all
  /// threads when it returns.
  void sweepDampers(Particles& p, std::vector<PairSums>* part);

  /// The particles [begin, end) of thread t of `threads` (its rows in the
  /// last compute(), the particles whose forces it summed; an even split
  /// before the first compute or for another thread count). The integrator
  /// moves each particle on the thread that owns it, so that a particle's
  /// data stays in one core's cache from step to step.
  std::pair<std::size_t, std::size_t> ownedParticles(int t, int threads, std::size_t n) const {
    if (owned_.size() == std::size_t(threads) + 1 && owned_.back() == n)
      return {owned_[std::size_t(t)], owned_[std::size_t(t) + 1]};
    return {n * std::size_t(t) / std::size_t(threads), n * std::size_t(t + 1) / std::size_t(threads)};
  }

  /// The dampers as numbers, slab by slab in sweep order, for checkpoints
  /// (they carry over from the end of one step into the next)
  std::vector<double> packDampers() const;
  void unpackDampers(const std::vector<double>& packed);

 private:
  /// compute() with, when `kick` is not null, computeKickDamp's kick and
  /// sweep of `moved` (the same particles as p)
  PairSums dispatch(const Particles& p, const LeesEdwardsBox& box, NeighbourList& list, double dt,
                    bool withSums, Particles* moved, const OwnedBody* kick);
  template <bool Lub, bool Sums>
  PairSums computeImpl(const Particles& p, const LeesEdwardsBox& box, NeighbourList& list,
                       double dt, Particles* moved, const OwnedBody* kick);
  static constexpr std::size_t kBlock = 64;  ///< particles per written-to flag
  static constexpr std::size_t kPad = 8;     ///< a cache line after the flags
  std::vector<std::vector<double>> buffers_;  ///< per thread: 6 N forces, N/kBlock flags, kPad
  std::vector<std::size_t> owned_;            ///< rows of each thread in the last compute()

  /// What the force loop needs of a listed pair that depends only on its
  /// radii (the divisions of eqs. 1a-1b and of the reduced mass, once per
  /// list build instead of every step)
  struct PairConstants {
    double dij;               ///< d_i d_j/(d_i + d_j)
    LubricationFactors lub;   ///< eq. 1a and 1b factors
    double mEff, invMEff;     ///< reduced mass and its inverse
  };
  std::vector<PairConstants> pairConstants_;
  std::uint64_t constantsOf_ = 0;         ///< list generation they were made for
  LubricationParams constantsParams_{};   ///< and lubrication parameters
  void updatePairConstants(const Particles& p, const NeighbourList& list);

  /// A lubricated pair for the implicit normal damper: what both sweeps of a
  /// step read, kept small
  struct Damper {
    std::uint32_t i, j;
    double decayM;    ///< m_eff (exp(-y) - 1), y = c h/m_eff, c the resistance of eq. 1a
    double gainM;     ///< m_eff h (phi1(y) - exp(-y))
    double dvx;       ///< image velocity of j
    Vec3 n;           ///< unit vector j -> i
  };
  /// What the sampled sweep adds of a damper (the step's second sweep, on
  /// sampled steps only; never needed past the step, not checkpointed)
  struct DamperSample {
    double r;         ///< centre distance
    Vec3 tangential;  ///< tangential lubrication force on i
  };
  /// The dampers of one z slab found by one thread, on a cache line of its
  /// own; `samples` parallel to `dampers` on sampled steps, else empty
  struct alignas(64) DamperSlab {
    std::vector<Damper> dampers;
    std::vector<DamperSample> samples;
  };
  std::vector<std::vector<DamperSlab>> dampers_;  ///< [thread][slab], in row order
  int slabs_ = 1;                                 ///< z slabs of the damper sweep
  double halfStep_ = 0.0;                         ///< h of the dampers: dt/2 of the last compute()
};

}  // namespace demShear
