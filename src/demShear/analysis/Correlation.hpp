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

/// c(r) over the pairs closer than rMax = min(half the smallest box edge,
/// rCap), bins of width dr; vbar holds 3 components per particle. The cap
/// (10 d, several correlation lengths: the paper's xi stay below ~3 d) and
/// a cell search keep the cost linear in N for large systems. OpenMP over
/// particles, the bins summed in thread order.
inline Correlation velocityCorrelation(const Particles& p, const LeesEdwardsBox& box,
                                       const std::vector<double>& vbar, double dr = 0.25,
                                       double rCap = 10.0) {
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
      grid.forEachLaterCandidate(p, box, i, cells, [&](std::size_t j, const Vec3& rij) {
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
