// Pair forces of the lubrication-contact DEM (Ness & Sun, Section II).
// Pure functions of plain structs: no allocation, no I/O.
//
// Geometry: n points from j to i, r = |r_i - r_j|, gap h = r - a_i - a_j,
// d_ij = d_i d_j/(d_i + d_j) (for equal spheres the radius a).
//
// Relative velocity. The normal forces use (v_i - v_j).n. The contact spring
// uses the relative velocity of the two surfaces at the contact point,
//     v_s = (v_i - v_j) - (a_i w_i + a_j w_j) x n,
// projected on the tangent plane, and gives both spheres the torque
// -a n x F_t (Cundall & Strack; LAMMPS's granular styles).
//
// Eq. 1b names a force and a velocity, (v_i - v_j).(I - nn), and says nothing
// of a torque. Its readings (LubricationParams::tangential, ::torque):
//  - "surface" (default): eq. 1b on v_s, the sliding of one surface over the
//    other, which is what a sheared film resists; two spheres rolling on each
//    other feel no force, and a rigid rotation Omega of the pair only
//    h Omega x n (h the gap).
//  - "centres": eq. 1b read literally, on the centres' relative velocity
//    (v_i - v_j).(I - nn). Not frame-invariant: a pair rotating rigidly at
//    Omega feels c_t r Omega x n, and spheres rolling on each other are
//    braked as if they slid.
//  - "none": no tangential lubrication (the paper's own control, Section V:
//    the viscous divergence exponent drops from -2 to about -1).
//  With `torque` the tangential lubrication force acts at the contact point
//  and gives both spheres -a n x F_t (angular momentum conserved up to the
//  couple h n x F_t of the gap); without it the force moves the centres only
//  and the fluid takes up the couple r x F_t: the particle stress is then not
//  symmetric, and sigma_xy = -(1/V) sum r_x F_y differs on average from
//  sigma_yx = -(1/V) sum r_y F_x, the stress on a plane normal to y (the one
//  that does the work of the shear, analysis/Stress.hpp).
//
// Eq. 1b has ln(d_i/(2h)); with d_i it would differ for the two spheres of an
// unequal pair and break Newton's third law. We use ln(d_ij/h), which is the
// same for equal spheres (d_ij = d/2) and symmetric for unequal ones.
//
// Sign: eq. 1 gives the magnitude; the force on i opposes the relative
// motion, F_i = -c (v_i - v_j).n n for the normal part.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "../state/Box.hpp"
#include "../state/Particles.hpp"  // reducedDiameter

namespace demShear {

/// Which relative velocity eq. 1b resists (see the header comment)
enum class TangentialLubrication { Surface, Centres, None };

struct LubricationParams {
  double etaF = 2.15e-3;  ///< fluid viscosity etaHat [kn^(1/2) rho^(1/2) d^(1/2)]
  double hInner = 0.001;  ///< inner cut-off, in units of d_ij [-]
  double hOuter = 0.05;   ///< outer cut-off, in units of d_ij [-]
  TangentialLubrication tangential = TangentialLubrication::Surface;
  bool torque = true;     ///< the tangential force's torque -a n x F_t on both spheres
};

struct ContactParams {
  double kn = 1.0;              ///< normal stiffness [kn]
  double kt = 2.0 / 7.0;        ///< tangential stiffness [kn] (2/7 kn, the usual DEM choice)
  double friction = 1.0;        ///< Coulomb coefficient mu_p [-]
};

struct PairGeometry {
  Vec3 n;         ///< unit vector from j to i
  double r;       ///< centre distance [d]
  double ai, aj;  ///< radii [d]
  double h;       ///< surface gap r - ai - aj [d] (negative: overlap)
  double dij;     ///< d_i d_j/(d_i + d_j) [d]
};

/// The geometry of a pair whose d_ij is known (the force loop keeps it per pair)
inline PairGeometry pairGeometry(const Vec3& rij, double ai, double aj, double dij) noexcept {
  PairGeometry g;
  g.r = rij.norm();
  g.n = rij * (1.0 / g.r);
  g.ai = ai;
  g.aj = aj;
  g.h = g.r - ai - aj;
  g.dij = dij;
  return g;
}

inline PairGeometry pairGeometry(const Vec3& rij, double ai, double aj) noexcept {
  return pairGeometry(rij, ai, aj, reducedDiameter(ai, aj));
}

/// Relative surface velocity at the contact point, tangential part
inline Vec3 tangentialSurfaceVelocity(const PairGeometry& g, const Vec3& dv, const Vec3& wi,
                                      const Vec3& wj) noexcept {
  const Vec3 vs = dv - (g.ai * wi + g.aj * wj).cross(g.n);
  return vs - vs.dot(g.n) * g.n;
}

/// The tangential velocity eq. 1b resists: the surfaces' sliding velocity
/// vs (tangentialSurfaceVelocity), the centres' (v_i - v_j).(I - nn), or none
inline Vec3 lubricatedTangentialVelocity(TangentialLubrication t, const PairGeometry& g, const Vec3& dv,
                                         const Vec3& vs) noexcept {
  switch (t) {
    case TangentialLubrication::Centres: return dv - dv.dot(g.n) * g.n;
    case TangentialLubrication::None: return Vec3::Zero();
    default: return vs;
  }
}

struct PairForce {
  Vec3 normal = Vec3::Zero();      ///< normal force on i
  Vec3 tangential = Vec3::Zero();  ///< tangential force on i (acts at the contact point)
  bool torque = true;              ///< whether the tangential force turns the spheres
  double slipped = 0.0;            ///< energy the Coulomb cut took from the spring this step
  Vec3 force() const noexcept { return normal + tangential; }
  /// torque on i and on j alike: -a n x F_t (zero without `torque`)
  Vec3 torqueI(const PairGeometry& g) const noexcept {
    return torque ? Vec3(-g.ai * g.n.cross(tangential)) : Vec3::Zero();
  }
  Vec3 torqueJ(const PairGeometry& g) const noexcept {
    return torque ? Vec3(-g.aj * g.n.cross(tangential)) : Vec3::Zero();
  }
};

/// Does the lubrication force act at this gap? (h < hOuter d_ij; below the
/// inner cut-off, including overlaps, it acts as if h = hInner d_ij)
inline bool lubricationActs(const LubricationParams& p, const PairGeometry& g) noexcept {
  return g.h < p.hOuter * g.dij;
}

/// The factors of eqs. 1a and 1b fixed by the two radii. With the gap held
/// at the inner cut-off below it, hc = max(h, hInner d_ij), the resistances
/// are c_n = normal/hc and c_t = tangential ln(d_ij/hc).
struct LubricationFactors {
  double normal;      ///< 3 pi etaF d_ij^2/2
  double tangential;  ///< (4/5) pi etaF d_ij (1 + d_ij/(d_i + d_j) + ((d_i - d_j)/(d_i + d_j))^2)
};

inline LubricationFactors lubricationFactors(const LubricationParams& p, double ai, double aj,
                                             double dij) noexcept {
  const double di = 2.0 * ai, dj = 2.0 * aj, is = 1.0 / (di + dj);
  const double q = (di - dj) * is;
  const double tangential = p.tangential == TangentialLubrication::None
                                ? 0.0
                                : 0.8 * M_PI * p.etaF * dij * (1.0 + dij * is + q * q);
  return {1.5 * M_PI * p.etaF * dij * dij, tangential};
}

/// The gap the lubrication forces see: h, held at hInner d_ij below it (overlaps included)
inline double lubricationGap(const LubricationParams& p, double h, double dij) noexcept {
  return std::max(h, p.hInner * dij);
}

/// Resistance of the normal lubrication force, eq. 1a: F_n = -c (dv.n) n
inline double normalLubricationCoefficient(const LubricationParams& p, const PairGeometry& g) noexcept {
  return lubricationFactors(p, g.ai, g.aj, g.dij).normal / lubricationGap(p, g.h, g.dij);
}

/// Resistance of the tangential lubrication force, eq. 1b: F_t = -c_t v_t
/// (zero for TangentialLubrication::None)
inline double tangentialLubricationCoefficient(const LubricationParams& p, const PairGeometry& g) noexcept {
  return lubricationFactors(p, g.ai, g.aj, g.dij).tangential * std::log(g.dij / lubricationGap(p, g.h, g.dij));
}

/// Normal and tangential lubrication, eqs. 1a and 1b; dv = v_i - v_j, vs the
/// surfaces' tangential sliding velocity (tangentialSurfaceVelocity)
inline PairForce lubrication(const LubricationParams& p, const PairGeometry& g, const Vec3& dv,
                             const Vec3& vs) noexcept {
  PairForce f;
  f.normal = -normalLubricationCoefficient(p, g) * dv.dot(g.n) * g.n;
  f.tangential = -tangentialLubricationCoefficient(p, g) * lubricatedTangentialVelocity(p.tangential, g, dv, vs);
  f.torque = p.torque;
  return f;
}

/// Linear-spring contact with Coulomb friction, eqs. 2a and 2b, for h < 0.
/// `history` is the tangential spring displacement u_t of this pair: rotated
/// into the current tangent plane (magnitude kept), advanced by vt dt, and
/// cut back to the Coulomb limit when the contact slides.
inline PairForce contact(const ContactParams& p, const PairGeometry& g, const Vec3& vt, double dt,
                         Vec3& history) noexcept {
  PairForce f;
  const double overlap = -g.h;
  f.normal = p.kn * overlap * g.n;
  // rotate the stored displacement into the tangent plane, keeping its length
  const double len2 = history.squaredNorm();
  if (len2 > 0.0) {
    const Vec3 u = history - history.dot(g.n) * g.n;
    const double ul2 = u.squaredNorm();
    history = ul2 > 0.0 ? Vec3(u * std::sqrt(len2 / ul2)) : Vec3::Zero();
  }
  history += vt * dt;
  Vec3 ft = -p.kt * history;
  const double fmax = p.friction * p.kn * overlap;  // |normal force|
  const double ft2 = ft.squaredNorm();
  if (ft2 > fmax * fmax) {  // sliding: cut back to the Coulomb limit
    ft *= fmax / std::sqrt(ft2);
    history = -ft / p.kt;
    f.slipped = 0.5 * (ft2 - fmax * fmax) / p.kt;  // spring energy kt u^2/2 lost
  }
  f.tangential = ft;
  return f;
}

}  // namespace demShear
