// Dimensional flow curves, as a rheometer measures them, for demShear fit
// and verify (--data): a CSV with named columns
//   phi, gammaDot [1/s], sigma [Pa]          required
//   P [Pa], sigma_err [Pa], P_err [Pa]       optional (P: a particle pressure
//                                            or normal stress measurement)
//   N1, N2 [Pa]                              optional, with P: the normal
//                                            stress differences (tension
//                                            positive), which give the
//                                            ratios lambda2, lambda3 (fit --ratios)
// and the material d [m], rho [kg/m3], kn [N/m], etaFluid [Pa s], as lines
// "# d 1e-4" at the top of the file or as flags (both: they must agree).
// The rows become demShear's dimensionless state points (NessSunLaw.hpp's
// scalings): gammaDotHat = gammaDot sqrt(rho d^3/kn), etaHat = etaF/sqrt(kn
// rho d), sigmaHat = sigma d/kn, PHat = P d/kn; a point without P has P NaN
// and the fit uses its sigma alone. kn matters only where the particles'
// stiffness does (the quasistatic and soft regimes; for rigid particles
// any kn large enough that the data's gammaDotHat stay below 1e-3 gives the
// hard-particle law).
#pragma once

#include <string>
#include <vector>

#include "Fit.hpp"
#include "NessSunLaw.hpp"

namespace demShear {

/// The material as the data give it: set ones are > 0
struct DataMaterial {
  double d = 0.0, rho = 0.0, kn = 0.0, etaF = 0.0;
};

/// The columns with their units, and which are required (for help texts)
std::string rheometerColumns();

/// Read the file; `flags` (zeros: not given) fill or check its header.
/// Refused with file:line: a missing or unknown column (units are SI, in
/// the names above), a value that is not a finite number, phi outside (0,
/// 0.74), a rate, stress or pressure <= 0, a state point twice, an empty
/// table, a material value missing, <= 0 or given twice differently.
std::vector<FlowPoint> readRheometerData(const std::string& path, const DataMaterial& flags,
                                         suspension::SuspensionMaterial& material);

}  // namespace demShear
