// The Ness & Sun coefficients from the flat "key value" entries of a
// dictionary (the tutorials' semi-analytic tool reads an expanded
// NessSunCoeffs), by the keys and ranges of NessSunSchema.hpp: the same names
// as the NessSunCoeffs keywords of the OpenFOAM model.
#ifndef SUSPENSION_RHEOLOGY_COEFFICIENT_FILES_NESS_SUN_COEFFICIENTS_IO_HPP
#define SUSPENSION_RHEOLOGY_COEFFICIENT_FILES_NESS_SUN_COEFFICIENTS_IO_HPP

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "NessSunLaw.hpp"
#include "NessSunSchema.hpp"

namespace suspension {

/// Coefficients from keyword/value strings of an expanded dictionary; keys
/// not given keep the defaults (Table I), keys that are not coefficients are
/// left alone (a dictionary also holds d, rho, kn, nuFluid and the
/// OpenFOAM-only keys). A value that is not a number or lies outside its
/// range (NessSunSchema.hpp) is refused, naming the key and the range.
inline NessSunCoefficients coefficientsFromEntries(const std::map<std::string, std::string>& e) {
  NessSunCoefficients c;
  for (const CoefficientSpec& k : nessSunSchema()) {
    auto it = e.find(k.key);
    if (it == e.end()) continue;
    double v;
    if (!parseNumber(it->second, v))
      throw std::runtime_error(std::string("coefficient ") + k.key + " is not a number: " + it->second);
    if (!k.allows(v))
      throw std::runtime_error(std::string("coefficient ") + k.key + " = " + it->second + " is out of range: allowed " +
                               k.key + " in " + k.range());
    k.ref(c) = v;
  }
  auto law = e.find("stressRatioLaw");
  if (law != e.end() && !parseStressRatioLaw(law->second, c.stressRatio.law))
    throw std::runtime_error("stressRatioLaw must be NessSun or Trulsson, got " + law->second);
  const std::string rel = coefficientRelations(c);
  if (!rel.empty()) throw std::runtime_error(rel);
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
