// Velocity correlation function, eq. 5 of Ness & Sun, and the exponential fit
// C(r) = k exp(-r/xi) that gives the correlation length xi (Fig. 6).
//
// The velocities are the particles' peculiar velocities (the affine
// streaming gammaDot (y - Ly/2) x removed; with it, C(r) would measure the
// imposed flow), time-averaged over a window in which the mean flow moves a
// particle by about 0.5 d on average, as in the paper.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "../state/Box.hpp"
#include "../state/CellGrid.hpp"
#include "../state/Particles.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace demShear {

struct Correlation {
  std::vector<double> r;  ///< bin centres [d]
  std::vector<double> c;  ///< sum v_i.v_j / number of pairs, per bin
  std::vector<long> n;    ///< pairs per bin
};

/// Width of c(r)'s bins [d]: bin b spans [b, b + 1) kCorrelationBin
constexpr double kCorrelationBin = 0.25;

/// c(r) over the pairs closer than rMax = min(half the smallest box edge,
/// rCap), bins of width dr; vbar holds 3 components per particle; with
/// keep, only the pairs of two kept particles count. The cap
/// (10 d, several correlation lengths: the paper's xi stay below ~3 d) and
/// a cell search keep the cost linear in N for large systems. OpenMP over
/// particles, the bins summed in thread order.
inline Correlation velocityCorrelation(const Particles& p, const LeesEdwardsBox& box,
                                       const std::vector<double>& vbar, double dr = kCorrelationBin,
                                       double rCap = 10.0, const std::vector<char>* keep = nullptr) {
  const double rMax = std::min(0.5 * box.L.minCoeff(), rCap);
  const std::size_t nb = std::size_t(rMax / dr);
  Correlation out;
  out.r.resize(nb);
  out.c.assign(nb, 0.0);
  out.n.assign(nb, 0);
  for (std::size_t b = 0; b < nb; ++b) out.r[b] = (b + 0.5) * dr;
  const CellGrid grid(p, box, rMax);
  int nThreads = 1;
#ifdef _OPENMP
  nThreads = omp_get_max_threads();
#endif
  std::vector<std::vector<double>> cs(nThreads, std::vector<double>(nb, 0.0));
  std::vector<std::vector<long>> ns(nThreads, std::vector<long>(nb, 0));
#pragma omp parallel num_threads(nThreads)
  {
    int t = 0;
#ifdef _OPENMP
    t = omp_get_thread_num();
#endif
    std::vector<std::size_t> cells;
#pragma omp for schedule(static)
    for (long li = 0; li < long(p.size()); ++li) {
      const std::size_t i = std::size_t(li);
      if (keep && !(*keep)[i]) continue;
      grid.forEachLaterCandidate(p, box, i, cells, [&](std::size_t j, const Vec3& rij) {
        if (keep && !(*keep)[j]) return;
        const std::size_t b = std::size_t(rij.norm() / dr);
        if (b >= nb) return;
        cs[t][b] += vbar[3 * i] * vbar[3 * j] + vbar[3 * i + 1] * vbar[3 * j + 1] +
                    vbar[3 * i + 2] * vbar[3 * j + 2];
        ++ns[t][b];
      });
    }
  }
  for (int t = 0; t < nThreads; ++t)
    for (std::size_t b = 0; b < nb; ++b) {
      out.c[b] += cs[t][b];
      out.n[b] += ns[t][b];
    }
  for (std::size_t b = 0; b < nb; ++b)
    if (out.n[b] > 0) out.c[b] /= double(out.n[b]);
  return out;
}

/// Rattlers for eq. 5: particles with fewer contacts than this at the end of
/// a correlation window. Two is the fewest that can hold a frictional sphere
/// (one contact cannot balance a force); in a flowing suspension the count
/// changes all the time, so this is a snapshot, counted as in the paper's
/// discussion of networks, not a jamming analysis.
constexpr int kRattlerContacts = 2;

/// Contacts of each particle: the pairs that overlap, r < a_i + a_j
inline std::vector<int> contactCounts(const Particles& p, const LeesEdwardsBox& box) {
  double aMax = 0.0;
  for (double a : p.radius) aMax = std::max(aMax, a);
  std::vector<int> z(p.size(), 0);
  if (p.size() < 2) return z;
  const CellGrid grid(p, box, 2.0 * aMax);
  std::vector<std::size_t> cells;
  for (std::size_t i = 0; i < p.size(); ++i)
    grid.forEachLaterCandidate(p, box, i, cells, [&](std::size_t j, const Vec3& rij) {
      if (rij.norm() < p.radius[i] + p.radius[j]) {
        ++z[i];
        ++z[j];
      }
    });
  return z;
}

/// xi of C(r) = k exp(-r/xi) and its standard error from the fit's residuals
struct Decay {
  double xi = std::nan("");
  double error = std::nan("");  ///< NaN with 3 bins or an exact fit's zero residuals of fewer
};

/// Least-squares fit of ln C = ln k - r/xi over the bins from rMin on, up to
/// the first bin where C is not positive (noise). xi is NaN when fewer than 3
/// bins qualify or C does not decay; its error, sigma_slope/slope^2, needs 4.
inline Decay correlationFit(const std::vector<double>& r, const std::vector<double>& c, double rMin = 1.0) {
  std::vector<double> xs, ys;
  for (std::size_t b = 0; b < r.size(); ++b) {
    if (r[b] < rMin) continue;
    if (!(c[b] > 0.0)) break;
    xs.push_back(r[b]);
    ys.push_back(std::log(c[b]));
  }
  Decay d;
  const double m = double(xs.size());
  if (xs.size() < 3) return d;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    sx += xs[k];
    sy += ys[k];
    sxx += xs[k] * xs[k];
    sxy += xs[k] * ys[k];
  }
  const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
  if (!(slope < 0.0)) return d;
  d.xi = -1.0 / slope;
  if (xs.size() >= 4) {
    const double intercept = (sy - slope * sx) / m;
    double ssr = 0.0;
    for (std::size_t k = 0; k < xs.size(); ++k) ssr += std::pow(ys[k] - intercept - slope * xs[k], 2);
    const double sxxc = sxx - sx * sx / m;
    d.error = std::sqrt(ssr / (m - 2.0) / sxxc) / (slope * slope);
  }
  return d;
}

/// xi alone (correlationFit)
inline double correlationLength(const std::vector<double>& r, const std::vector<double>& c,
                                double rMin = 1.0) {
  return correlationFit(r, c, rMin).xi;
}

}  // namespace demShear
