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

/// Material (SI) from the OpenFOAM keywords d, rho, kn and nuFluid. rho, as
/// the OpenFOAM model takes it, from these entries or else from the
/// enclosing dictionary's (outer: a VOF phase's, or the file's top level,
/// named outerName in messages); where both give it they must agree.
inline SuspensionMaterial materialFromEntries(const std::map<std::string, std::string>& e,
                                              const std::map<std::string, std::string>& outer = {},
                                              const std::string& outerName = "the enclosing dictionary") {
  SuspensionMaterial m;
  auto need = [&](const char* key) {
    auto it = e.find(key);
    if (it == e.end()) throw std::runtime_error(std::string("missing coefficient ") + key);
    return std::stod(it->second);
  };
  m.d = need("d");
  const auto own = e.find("rho"), enclosing = outer.find("rho");
  if (enclosing == outer.end() || own == e.end()) {
    m.rho = enclosing == outer.end() ? need("rho") : std::stod(enclosing->second);
  } else {
    m.rho = std::stod(own->second);
    if (m.rho != std::stod(enclosing->second))
      throw std::runtime_error("rho " + own->second + " of NessSunCoeffs differs from rho " +
                               enclosing->second + " of " + outerName);
  }
  m.kn = need("kn");
  m.etaF = m.rho * need("nuFluid");
  return m;
}

}  // namespace suspension

#endif
