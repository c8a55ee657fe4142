// Steady-state mean and standard error of a correlated time series by block
// averaging: the samples are cut into B consecutive blocks (default 10) and
// the standard error is the standard deviation of the block means over
// sqrt(B). With fewer samples than blocks the error is reported as NaN.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

namespace demShear {

struct MeanError {
  double mean = 0.0;
  double error = std::numeric_limits<double>::quiet_NaN();
};

inline MeanError blockAverage(const std::vector<double>& x, std::size_t blocks = 10) {
  MeanError r;
  if (x.empty()) {
    r.mean = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  double s = 0.0;
  for (double v : x) s += v;
  r.mean = s / double(x.size());
  if (x.size() < blocks || blocks < 2) return r;
  const std::size_t per = x.size() / blocks;
  std::vector<double> means(blocks, 0.0);
  for (std::size_t b = 0; b < blocks; ++b) {
    for (std::size_t k = 0; k < per; ++k) means[b] += x[b * per + k];
    means[b] /= double(per);
  }
  double m = 0.0;
  for (double v : means) m += v;
  m /= double(blocks);
  double var = 0.0;
  for (double v : means) var += (v - m) * (v - m);
  var /= double(blocks - 1);
  r.error = std::sqrt(var / double(blocks));
  return r;
}

}  // namespace demShear
