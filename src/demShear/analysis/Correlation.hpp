// Velocity correlation function, eq. 5 of Ness & Sun, and the exponential fit
// C(r) = k exp(-r/xi) that gives the correlation length xi (Fig. 6).
//
// The velocities are the particles' peculiar velocities (the affine
// streaming gammaDot (y - Ly/2) x removed; with it, C(r) would measure the
// imposed flow), time-averaged over a window in which the mean flow moves a
// particle by about 0.5 d on average, as in the paper.
#pragma once

#include <cmath>
#include <vector>

#include "../state/Box.hpp"
#include "../state/Particles.hpp"

namespace demShear {

struct Correlation {
  std::vector<double> r;  ///< bin centres [d]
  std::vector<double> c;  ///< sum v_i.v_j / number of pairs, per bin
  std::vector<long> n;    ///< pairs per bin
};

/// c(r) over all pairs up to half the smallest box edge, bins of width dr.
/// vbar holds 3 components per particle.
inline Correlation velocityCorrelation(const Particles& p, const LeesEdwardsBox& box,
                                       const std::vector<double>& vbar, double dr = 0.25) {
  const double rMax = 0.5 * box.L.minCoeff();
  const std::size_t nb = std::size_t(rMax / dr);
  Correlation out;
  out.r.resize(nb);
  out.c.assign(nb, 0.0);
  out.n.assign(nb, 0);
  for (std::size_t b = 0; b < nb; ++b) out.r[b] = (b + 0.5) * dr;
  const double off = box.offset();
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      Vec3 rij;
      double dvx;
      box.minimumImage(p.position(i), p.position(j), rij, dvx, off);
      const double d = rij.norm();
      const std::size_t b = std::size_t(d / dr);
      if (b >= nb) continue;
      out.c[b] += vbar[3 * i] * vbar[3 * j] + vbar[3 * i + 1] * vbar[3 * j + 1] +
                  vbar[3 * i + 2] * vbar[3 * j + 2];
      ++out.n[b];
    }
  }
  for (std::size_t b = 0; b < nb; ++b)
    if (out.n[b] > 0) out.c[b] /= double(out.n[b]);
  return out;
}

/// Least-squares fit of ln C = ln k - r/xi over the bins from rMin on, up to
/// the first bin where C is not positive (noise). Returns xi, or NaN when
/// fewer than 3 bins qualify or C does not decay.
inline double correlationLength(const std::vector<double>& r, const std::vector<double>& c,
                                double rMin = 1.0) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int m = 0;
  for (std::size_t b = 0; b < r.size(); ++b) {
    if (r[b] < rMin) continue;
    if (!(c[b] > 0.0)) break;
    const double y = std::log(c[b]);
    sx += r[b];
    sy += y;
    sxx += r[b] * r[b];
    sxy += r[b] * y;
    ++m;
  }
  if (m < 3) return std::nan("");
  const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
  return slope < 0.0 ? -1.0 / slope : std::nan("");
}

}  // namespace demShear
