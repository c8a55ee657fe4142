// Velocity Verlet (kick-drift-kick) for translation and rotation, in the lab
// frame with Lees-Edwards boundaries: the shear is imposed by the moving
// images only (no thermostat, no SLLOD term), as with LAMMPS's fix deform
// remap v. Velocity-dependent forces see the half-step velocities. With the
// implicit normal lubrication (the default, see ForceField.hpp) each half
// kick is followed by the pairwise exact dampers over that half step:
// kick, damp, drift, forces, kick, damp.
//
// Time step: dt = safety * min(sqrt(m_eff/kn), t_lub), with m_eff the
// reduced mass of two small spheres and sqrt(m_eff/kn) the contact time
// scale (a collision lasts pi of it). t_lub is the relaxation time of the
// stiffest explicit lubrication damper:
//   explicit normal lubrication: m_eff/c_max, c_max = 3 pi etaF d_ij/(2 hInner);
//   implicit normal lubrication: m_t/c_t,max, the tangential resistance of
//     eq. 1b at hInner over the inertia m_t of the velocity it resists: the
//     surfaces' sliding velocity with the force's torque, moved by
//     translation and rotation of two solid spheres, m_t = (2/7) m_eff;
//     without the torque (or on the centres' velocity) the force moves the
//     centres only, m_t = m_eff; no limit without tangential lubrication.
// The default safety 0.1 resolves a collision with ~30 steps and keeps each
// explicit damper at c dt/m <= 0.1, well inside the explicit limit of 2.
// The strain of a step is bounded too, gammaDot dt <= kMaxStepStrain: the
// affine motion must not carry a pair through a contact in a few steps (at
// the paper's etaHat this binds from gammaDotHat ~ 0.2 on).
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

#include "../state/Box.hpp"
#include "../state/NeighbourList.hpp"
#include "../state/Particles.hpp"
#include "ForceField.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace demShear {

constexpr double kMaxStepStrain = 0.01;

inline double stableTimeStep(const Particles& p, const ForceField& ff, double safety) {
  double aMin = 1e300;
  for (double a : p.radius) aMin = std::min(aMin, a);
  const double d = 2.0 * aMin;
  const double m = M_PI * d * d * d / 6.0;
  const double mEff = 0.5 * m;
  double t = std::sqrt(mEff / ff.contact.kn);
  if (ff.withLubrication && ff.lubrication.etaF > 0.0) {
    const PairGeometry g = pairGeometry(Vec3(d, 0.0, 0.0), aMin, aMin);  // touching: h -> hInner d_ij
    if (ff.implicitNormalLubrication) {
      const double ct = tangentialLubricationCoefficient(ff.lubrication, g);
      const bool turns = ff.lubrication.torque && ff.lubrication.tangential == TangentialLubrication::Surface;
      if (ct > 0.0) t = std::min(t, (turns ? 2.0 / 7.0 : 1.0) * mEff / ct);
    } else {
      t = std::min(t, mEff / normalLubricationCoefficient(ff.lubrication, g));
    }
  }
  return safety * t;
}

struct Integrator {
  double dt = 1e-3;

  /// One full step; the pair sums (stress, fabric) of its forces, filled
  /// only when `withSums`. Assumes ff holds the forces of the current state.
  /// The same as kick, dampNormalLubrication, drift, (list build),
  /// compute, kick, dampNormalLubrication one after the other, in two
  /// parallel regions instead of seven (a fork and join here costs about two
  /// barriers, and every synchronisation waits for the slower core).
  PairSums step(Particles& p, LeesEdwardsBox& box, NeighbourList& list, ForceField& ff,
                bool withSums) const {
    if (kickDampDrift(p, box, ff, list)) list.build(p, box);
    const ForceField::OwnedBody kickOwned = [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) kickOne(p, ff, i);
    };
    // the sampled stress: the normal lubrication of the second half step
    return ff.computeKickDamp(p, box, list, dt, withSums, kickOwned);
  }

  // kick and drift: the unfused phases that step() does in two parallel
  // regions. The runs do not call them; they are step()'s reference
  // (ForceFieldThreadsTest runs them one after the other against step()).

  /// Half kick of every particle by the forces held in f
  void kick(Particles& p, const ForceField& f) const {
    forOwned(p, f, [&](std::size_t i) { kickOne(p, f, i); });
  }

  /// Move the particles by dt and add their peculiar displacements to the
  /// list's record (one pass over the particles, on the threads that own
  /// them); says whether the list must be rebuilt
  bool drift(Particles& p, LeesEdwardsBox& box, const ForceField& f, NeighbourList& list) const {
    box.strain += box.gammaDot * dt;
    const double off = box.offset();
    const bool track = list.tracks(p.size());
    double maxU2 = 0.0;
    forOwned(p, f, maxU2, [&](std::size_t i, double& localMax) {
      localMax = std::max(localMax, driftOne(p, box, list, i, off, track));
    });
    return list.needsRebuild(p.size(), maxU2, box);
  }

 private:
  /// kick, dampNormalLubrication and drift in one parallel region (the sweep
  /// ends with a barrier; without dampers a thread drifts the particles it
  /// has just kicked); says whether the list must be rebuilt
  bool kickDampDrift(Particles& p, LeesEdwardsBox& box, ForceField& ff, NeighbourList& list) const {
    box.strain += box.gammaDot * dt;
    const double off = box.offset();
    const bool track = list.tracks(p.size());
    const bool damp = ff.hasDampers();
    const std::size_t n = p.size();
    double maxU2 = 0.0;
#pragma omp parallel reduction(max : maxU2)
    {
      const auto [begin, end] = mine(ff, n);
      for (std::size_t i = begin; i < end; ++i) kickOne(p, ff, i);
      if (damp) {
#pragma omp barrier
        ff.sweepDampers(p, nullptr);
      }
      double m = 0.0;
      for (std::size_t i = begin; i < end; ++i) m = std::max(m, driftOne(p, box, list, i, off, track));
      maxU2 = std::max(maxU2, m);
    }
    return list.needsRebuild(n, maxU2, box);
  }

  /// Half kick of particle i by the forces held in f
  void kickOne(Particles& p, const ForceField& f, std::size_t i) const {
    const double h = 0.5 * dt;
    const double im = h * p.invMass[i], iI = h * p.invInertia[i];
    p.vx[i] += im * f.fx[i];
    p.vy[i] += im * f.fy[i];
    p.vz[i] += im * f.fz[i];
    p.wx[i] += iI * f.tx[i];
    p.wy[i] += iI * f.ty[i];
    p.wz[i] += iI * f.tz[i];
  }

  /// Move particle i by dt (box offset `off`), and record its peculiar
  /// displacement for the list when `track`: the squared length of its
  /// displacement since the build, else 0
  double driftOne(Particles& p, const LeesEdwardsBox& box, NeighbourList& list, std::size_t i,
                  double off, bool track) const {
    Vec3 r(p.x[i] + dt * p.vx[i], p.y[i] + dt * p.vy[i], p.z[i] + dt * p.vz[i]);
    box.wrap(r, p.vx[i], off);
    p.x[i] = r.x();
    p.y[i] = r.y();
    p.z[i] = r.z();
    return track ? list.addStep(p, box, i, dt) : 0.0;
  }

  /// The particles of the calling thread of a parallel region (ff.ownedParticles)
  static std::pair<std::size_t, std::size_t> mine(const ForceField& ff, std::size_t n) {
    int t = 0, threads = 1;
#ifdef _OPENMP
    t = omp_get_thread_num();
    threads = omp_get_num_threads();
#endif
    return ff.ownedParticles(t, threads, n);
  }

  /// body(i) for every particle, each on the thread that owns it in ff
  template <class Body>
  static void forOwned(const Particles& p, const ForceField& ff, Body body) {
    double unused = 0.0;
    forOwned(p, ff, unused, [&](std::size_t i, double&) { body(i); });
  }
  /// body(i, m) likewise, and `largest` becomes the largest m the threads left
  /// (each thread's m starts at 0)
  template <class Body>
  static void forOwned(const Particles& p, const ForceField& ff, double& largest, Body body) {
    const std::size_t n = p.size();
#pragma omp parallel reduction(max : largest)
    {
      const auto [begin, end] = mine(ff, n);
      double m = 0.0;
      for (std::size_t i = begin; i < end; ++i) body(i, m);
      largest = std::max(largest, m);
    }
  }
};

}  // namespace demShear
