// The law's coefficients as a file an OpenFOAM case includes as is, inside
// its NessSunCoeffs:   NessSunCoeffs { d ...; rho ...; kn ...; nuFluid ...;
//                                      #include "nessSunCoeffs" }
// (keyword entries only, the keywords of the NessSun model), and the same
// numbers as JSON beside it.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "FoamText.hpp"
#include "NessSunCoefficientsIO.hpp"
#include "Files.hpp"

namespace demShear {

/// fitted: name -> uncertainty of the coefficients a fit varied
inline void writeCoefficients(const std::string& path, const suspension::NessSunCoefficients& c,
                              const std::map<std::string, double>& fitted, const std::string& origin) {
  nlohmann::json j;
  writeAtomically(path, [&](std::ostream& o) {
    o.precision(17);  // read back exactly (2/3 stays 2/3)
    o << "// Ness & Sun law coefficients, " << origin << "\n"
      << "// Include inside NessSunCoeffs (constant/transportProperties):  #include \"" << path << "\"\n"
      << "// 'fitted' entries were varied by the fit (+- one standard error); the others were held.\n\n";
    auto line = [&](const std::string& key, double v) {
      o << key << std::string(key.size() < 12 ? 12 - key.size() : 1, ' ') << v << ";";
      auto it = fitted.find(key);
      if (it != fitted.end()) o << "  // fitted, +- " << it->second;
      else o << "  // held";
      o << "\n";
      j[key] = {{"value", v}, {"fitted", it != fitted.end()}};
      if (it != fitted.end()) j[key]["error"] = it->second;
    };
    for (const auto& k : suspension::nessSunScalarKeys()) line(k.first, c.*(k.second));
    for (const auto& k : suspension::stressRatioKeys()) line(k.first, c.stressRatio.*(k.second));
    o << "stressRatioLaw " << suspension::name(c.stressRatio.law) << ";\n";
  });
  j["stressRatioLaw"] = suspension::name(c.stressRatio.law);
  j["origin"] = origin;
  writeAtomically(path + ".json", [&](std::ostream& o) { o << j.dump(2) << "\n"; });
}

inline suspension::NessSunCoefficients readCoefficients(const std::string& path) {
  return suspension::coefficientsFromEntries(suspension::foamEntries(suspension::readText(path)));
}

}  // namespace demShear
