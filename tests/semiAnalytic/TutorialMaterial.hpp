// The material of the tutorials' cases (tutorials/*/constant/transportProperties):
// hydrogel beads d = 100 um in water, density-matched, contact stiffness kn
// (1 N/m unless given), Table I's coefficients. The semi-analytic tests use
// it so that their numbers are the tutorials' own.
#ifndef SUSPENSION_TESTS_TUTORIAL_MATERIAL_HPP
#define SUSPENSION_TESTS_TUTORIAL_MATERIAL_HPP

#include "NessSunLaw.hpp"

namespace suspension {

inline NessSunLaw tutorialMaterial(double kn = 1.0) {
  SuspensionMaterial m;
  m.d = 1e-4;
  m.rho = 1000;
  m.kn = kn;
  m.etaF = 1e-3;
  return NessSunLaw(NessSunCoefficients(), m);
}

/// The same material with the normal stress ratios demShear fit gives on
/// the N 2000 regime map, Table I's phiC held (tutorials/demShear/README.md):
/// lambda2 1.05 + 2.34 (phi - phiC) below phiC, + 1.14 (phi - phiC) above;
/// lambda3 0.906 + 3.77 (phi - phiC), - 0.067 (phi - phiC); phi 0.47-0.65
inline NessSunLaw calibratedRatiosMaterial(double kn = 1.0) {
  const NessSunLaw base = tutorialMaterial(kn);
  NessSunCoefficients c = base.coefficients();
  c.normalStress.lambda2 = 1.05, c.normalStress.lambda3 = 0.906;
  c.normalStress.lambda2SlopeBelow = 2.34, c.normalStress.lambda3SlopeBelow = 3.77;
  c.normalStress.lambda2SlopeAbove = 1.14, c.normalStress.lambda3SlopeAbove = -0.067;
  c.normalStress.lambdaPhiMin = 0.47, c.normalStress.lambdaPhiMax = 0.65;
  return NessSunLaw(c, base.material());
}

}  // namespace suspension

#endif
