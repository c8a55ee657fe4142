// Velocity Verlet (kick-drift-kick) for translation and rotation, in the lab
// frame with Lees-Edwards boundaries: the shear is imposed by the moving
// images only (no thermostat, no SLLOD term), as with LAMMPS's fix deform
// remap v. Velocity-dependent forces see the half-step velocities.
//
// Time step: dt = safety * min( sqrt(m_eff/kn), m_eff/c_max ), with m_eff
// the reduced mass of two small spheres, sqrt(m_eff/kn) the contact time
// scale (a collision lasts pi of it) and m_eff/c_max the relaxation time of
// the stiffest lubrication damper, c_max = 3 pi etaF d_ij^2/(2 hInner d_ij).
// The default safety 0.1 resolves a collision with ~30 steps and keeps
// c_max dt/m_eff = 0.1, well inside the explicit limit of 2.
#pragma once

#include <algorithm>
#include <cmath>

#include "../state/Box.hpp"
#include "../state/Particles.hpp"
#include "ForceField.hpp"

namespace demShear {

inline double stableTimeStep(const Particles& p, const ForceField& ff, double safety) {
  double aMin = 1e300;
  for (double a : p.radius) aMin = std::min(aMin, a);
  const double d = 2.0 * aMin;
  const double m = M_PI * d * d * d / 6.0;
  const double mEff = 0.5 * m;
  double t = std::sqrt(mEff / ff.contact.kn);
  if (ff.withLubrication && ff.lubrication.etaF > 0.0) {
    const double dij = 0.5 * d;
    const double cMax = 1.5 * M_PI * ff.lubrication.etaF * dij * dij / (ff.lubrication.hInner * dij);
    t = std::min(t, mEff / cMax);
  }
  return safety * t;
}

struct Integrator {
  double dt = 1e-3;

  void kick(Particles& p, const ForceField& f) const {
    const double h = 0.5 * dt;
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static)
    for (long li = 0; li < long(n); ++li) {
      const std::size_t i = std::size_t(li);
      const double im = h / p.mass[i], iI = h / p.inertia[i];
      p.vx[i] += im * f.fx[i];
      p.vy[i] += im * f.fy[i];
      p.vz[i] += im * f.fz[i];
      p.wx[i] += iI * f.tx[i];
      p.wy[i] += iI * f.ty[i];
      p.wz[i] += iI * f.tz[i];
    }
  }

  void drift(Particles& p, LeesEdwardsBox& box) const {
    box.strain += box.gammaDot * dt;
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static)
    for (long li = 0; li < long(n); ++li) {
      const std::size_t i = std::size_t(li);
      Vec3 r(p.x[i] + dt * p.vx[i], p.y[i] + dt * p.vy[i], p.z[i] + dt * p.vz[i]);
      box.wrap(r, p.vx[i]);
      p.x[i] = r.x();
      p.y[i] = r.y();
      p.z[i] = r.z();
    }
  }
};

}  // namespace demShear
