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

}  // namespace suspension

#endif
