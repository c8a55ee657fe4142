// Keyword names of the Ness & Sun coefficients, shared by everything outside
// OpenFOAM that reads or writes them (the tutorials' semi-analytic tool,
// demShear fit and verify): the same names as the NessSunCoeffs keywords of
// the OpenFOAM model, so that a file written here is included as is.
#ifndef SUSPENSION_RHEOLOGY_NESS_SUN_COEFFICIENTS_IO_HPP
#define SUSPENSION_RHEOLOGY_NESS_SUN_COEFFICIENTS_IO_HPP

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "NessSunLaw.hpp"

namespace suspension {

/// (keyword, member) of every scalar coefficient of the law
inline std::vector<std::pair<const char*, double NessSunCoefficients::*>> nessSunScalarKeys() {
  return {{"alphaHardC", &NessSunCoefficients::alphaHardC},
          {"alphaQS", &NessSunCoefficients::alphaQS},
          {"alphaSoftC", &NessSunCoefficients::alphaSoftC},
          {"alphaHardF", &NessSunCoefficients::alphaHardF},
          {"alphaSoftF", &NessSunCoefficients::alphaSoftF},
          {"betaHardC", &NessSunCoefficients::betaHardC},
          {"betaQS", &NessSunCoefficients::betaQS},
          {"betaSoftC", &NessSunCoefficients::betaSoftC},
          {"betaHardF", &NessSunCoefficients::betaHardF},
          {"betaSoftF", &NessSunCoefficients::betaSoftF},
          {"phiC", &NessSunCoefficients::phiC}};
}

/// (keyword, member) of the stress-ratio coefficients
inline std::vector<std::pair<const char*, double StressRatioParams::*>> stressRatioKeys() {
  return {{"alphaK", &StressRatioParams::alphaK}, {"mu0", &StressRatioParams::mu0},
          {"mu1", &StressRatioParams::mu1},       {"mu2", &StressRatioParams::mu2},
          {"muT1", &StressRatioParams::muT1},     {"muT2", &StressRatioParams::muT2},
          {"KT0", &StressRatioParams::KT0}};
}

/// Coefficients from keyword/value strings; keys not given keep the
/// defaults (Table I), unknown keys are ignored (a dictionary also holds
/// d, rho, kn, nuFluid and the OpenFOAM-only keys).
inline NessSunCoefficients coefficientsFromEntries(const std::map<std::string, std::string>& e) {
  NessSunCoefficients c;
  auto num = [&](const std::string& key, double& out) {
    auto it = e.find(key);
    if (it == e.end()) return;
    try {
      out = std::stod(it->second);
    } catch (const std::exception&) {
      throw std::runtime_error("coefficient " + key + " is not a number: " + it->second);
    }
  };
  for (const auto& k : nessSunScalarKeys()) num(k.first, c.*(k.second));
  for (const auto& k : stressRatioKeys()) num(k.first, c.stressRatio.*(k.second));
  auto law = e.find("stressRatioLaw");
  if (law != e.end() && !parseStressRatioLaw(law->second, c.stressRatio.law))
    throw std::runtime_error("stressRatioLaw must be NessSun or Trulsson, got " + law->second);
  return c;
}

/// Material (SI) from the OpenFOAM keywords d, rho, kn and nuFluid
inline SuspensionMaterial materialFromEntries(const std::map<std::string, std::string>& e) {
  SuspensionMaterial m;
  auto need = [&](const char* key) {
    auto it = e.find(key);
    if (it == e.end()) throw std::runtime_error(std::string("missing coefficient ") + key);
    return std::stod(it->second);
  };
  m.d = need("d");
  m.rho = need("rho");
  m.kn = need("kn");
  m.etaF = m.rho * need("nuFluid");
  return m;
}

}  // namespace suspension

#endif
