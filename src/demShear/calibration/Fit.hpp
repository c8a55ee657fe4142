// Least-squares fit of the Ness & Sun law to a flow-curve table, and the
// point-by-point verification of a coefficient set against one.
//
// Residuals are in log space, r = ln(model) - ln(DEM), for the shear stress
// and the pressure of every state point (both constrain the law: P the
// branches of eqs. 6-8, sigma/P the stress ratio of eq. 9). With
// Residuals::Split the shear stress enters as its contact and fluid parts
// (the law's: mu times the contact and fluid contributions to P), so that
// the fit must also put the stress where the DEM has it. The chosen
// subset of coefficients is found by Levenberg-Marquardt with a
// finite-difference Jacobian (Eigen for the linear algebra); the others stay
// at their given values. Prefactors (alpha*, mu*) are fitted as logarithms,
// so they stay positive, as the OpenFOAM model requires. Uncertainties: the square roots of the diagonal of
// s^2 (J^T J)^-1 with s^2 = RSS/(m - p).
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "NessSunLaw.hpp"

namespace demShear {

/// One row of a flow-curve table (dimensionless, demShear's units)
struct FlowPoint {
  double phi, gammaDotHat, etaHat;
  double sigma, sigmaErr, P, PErr;  ///< P NaN: not measured (rheometer data)
  double fluidShare;  ///< sigma_fluid/sigma of the DEM
  double sigmaContact = 0.0, sigmaFluid = 0.0;  ///< the DEM's parts of sigma
  /// the normal stress ratios and their errors (NaN: the table has no
  /// lambda columns, as tables written before demShear measured them)
  double lambda2 = NAN, lambda2Err = NAN, lambda3 = NAN, lambda3Err = NAN;

  double St() const { return etaHat > 0.0 ? gammaDotHat / etaHat : INFINITY; }
};

/// What the residuals compare: the total shear stress and pressure, or the
/// contact and fluid parts of the shear stress separately (and the pressure)
enum class Residuals { Total, Split };

/// onePerPoint: refuse a state point given twice (a fit would count it as
/// new data); tables joined from several readings (curve's ranges) may
std::vector<FlowPoint> readFlowCurve(const std::string& csvPath, bool onePerPoint = false);

/// Names of the coefficients a fit may vary
const std::vector<std::string>& fittableCoefficients();
double& coefficientRef(suspension::NessSunCoefficients& c, const std::string& name);

struct FitResult {
  suspension::NessSunCoefficients coeffs;
  std::vector<std::string> names;
  std::vector<double> values, errors;
  std::vector<double> residualSigma, residualP;  ///< per point, log space
  double rms = 0.0;
  int iterations = 0;
  bool converged = false;
};

/// Refuse a fit the data cannot constrain (J the Jacobian of the residuals
/// by the fitted variables): a coefficient the data do not depend on, or a
/// pair the data move together (correlation within 1e-4 of 1); the message
/// names them and the data that would
void refuseDegenerate(const Eigen::MatrixXd& J, const std::vector<std::string>& names);

FitResult fitLaw(const std::vector<FlowPoint>& data, const suspension::NessSunCoefficients& start,
                 const std::vector<std::string>& names, int maxIterations = 200,
                 Residuals kind = Residuals::Total);

}  // namespace demShear
