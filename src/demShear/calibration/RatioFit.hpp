// The normal stress ratios lambda2(phi), lambda3(phi) of the migration
// (src/rheology/NormalStressRatios.hpp) fitted to a flow-curve table's
// lambda2, lambda3 columns, and compared with one.
//
// Only the rate-independent points enter (St <= stMax: the viscous and
// quasistatic regimes, where the DEM's ratios do not depend on the rate; in
// the inertial regime they fall, which the form does not follow). Each ratio
// is a weighted linear least-squares fit, weights 1/err^2 (the block errors;
// unweighted if a point has none), of
//   Linear:   lambda = a + sBelow min(x, 0) + sAbove max(x, 0),
//             x = min(max(phi, phiMin), phiMax) - phiC, phiMin and phiMax the
//             lowest and highest phi of the points used, phiC the law's (no
//             point above phiC: sAbove = 0, phiMax = 1);
//   Constant: lambda = a (the weighted mean).
// Errors: the square roots of the diagonal of (X^T W X)^-1 chi^2/(m - p),
// scaled by the scatter as the law's fit is.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "Fit.hpp"

namespace demShear {

enum class RatioForm { Linear, Constant, Held };

/// "linear", "constant", "held" (false: not one of them)
bool parseRatioForm(const std::string& text, RatioForm& form);
const char* name(RatioForm f);

/// The largest St of the points whose ratios are fitted and verified
constexpr double kRatioStMax = 1.0;

struct RatioFitResult {
  suspension::NormalStressRatios ratios;
  std::map<std::string, double> errors;  ///< the fitted keys' standard errors
  std::vector<std::size_t> used;         ///< indices of the points fitted
  std::vector<double> residual2, residual3;  ///< model - DEM at each used point
  double rms2 = 0.0, rms3 = 0.0;
};

/// The indices of the points with both ratios measured and St <= stMax
std::vector<std::size_t> rateIndependentPoints(const std::vector<FlowPoint>& data, double stMax);

/// Fit (Linear, Constant) or keep (Held) `start`'s ratios; phiC is the law's.
/// Refused with what would constrain it: too few points, or (Linear) fewer
/// than two distinct phi below phiC.
RatioFitResult fitNormalStressRatios(const std::vector<FlowPoint>& data, const suspension::NormalStressRatios& start,
                                     double phiC, RatioForm form, double stMax = kRatioStMax);

}  // namespace demShear
