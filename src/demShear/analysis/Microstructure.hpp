// Section IV's microstructure from the sampled angular distributions (Fig. 4):
// the second harmonic a + b cos 2(theta - theta0) of a distribution binned over
// [0, pi), with errors from block averages of its Fourier coefficients.
//
// On equal bins the least-squares fit is the discrete Fourier projection:
// a = <w>, b cos 2 theta0 = 2 <w cos 2 theta>, b sin 2 theta0 = 2 <w sin 2 theta>
// (<.> the mean over the bins, theta the bin centres). In simple shear with
// x the flow and y the gradient direction, theta0 = 135 deg is the compressive
// axis and 45 deg the extensional one.
#pragma once

#include <cmath>
#include <vector>

#include "BlockAverage.hpp"

namespace demShear {

/// The harmonic's coefficients of one distribution: a, b cos 2 theta0, b sin 2 theta0
struct Fourier2 {
  double a = 0.0, c = 0.0, s = 0.0;
};

inline Fourier2 secondHarmonic(const double* w, int bins) {
  Fourier2 f;
  for (int k = 0; k < bins; ++k) {
    const double t = (k + 0.5) * M_PI / bins;
    f.a += w[k];
    f.c += w[k] * std::cos(2.0 * t);
    f.s += w[k] * std::sin(2.0 * t);
  }
  f.a /= bins;
  f.c *= 2.0 / bins;
  f.s *= 2.0 / bins;
  return f;
}

/// The harmonic of a steady series of distributions, with standard errors
/// propagated from the block errors of a, b cos 2 theta0 and b sin 2 theta0
struct Harmonic {
  MeanError mean;              ///< a
  double amplitude = 0.0;      ///< b >= 0
  double amplitudeError = NAN;
  double relative = 0.0;       ///< b/|a|
  double relativeError = NAN;
  double axisDeg = 0.0;        ///< theta0 in [0, 180)
  double axisErrorDeg = NAN;
};

inline Harmonic harmonicOf(const std::vector<Fourier2>& series) {
  std::vector<double> a, c, s;
  for (const Fourier2& f : series) {
    a.push_back(f.a);
    c.push_back(f.c);
    s.push_back(f.s);
  }
  const MeanError ma = blockAverage(a), mc = blockAverage(c), ms = blockAverage(s);
  Harmonic h;
  h.mean = ma;
  h.amplitude = std::hypot(mc.mean, ms.mean);
  double axis = 0.5 * std::atan2(ms.mean, mc.mean) * 180.0 / M_PI;
  if (axis < 0.0) axis += 180.0;
  h.axisDeg = axis;
  h.relative = h.amplitude / std::fabs(ma.mean);
  if (h.amplitude > 0.0) {
    const double b = h.amplitude;
    h.amplitudeError = std::hypot(mc.mean * mc.error, ms.mean * ms.error) / b;
    h.axisErrorDeg = 0.5 * std::hypot(ms.mean * mc.error, mc.mean * ms.error) / (b * b) * 180.0 / M_PI;
    h.relativeError = h.relative * std::hypot(h.amplitudeError / b, ma.error / ma.mean);
  }
  return h;
}

}  // namespace demShear
