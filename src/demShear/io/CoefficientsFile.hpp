// The law's coefficients as a file an OpenFOAM case includes as is, inside
// its NessSunCoeffs:   NessSunCoeffs { d ...; rho ...; kn ...; nuFluid ...;
//                                      #include "nessSunCoeffs" }
// (keyword entries only, the keywords of the NessSun model), and the same
// numbers as JSON beside it.
#pragma once

#include <cctype>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "coefficientFiles/FoamText.hpp"
#include "coefficientFiles/NessSunCoefficientsIO.hpp"
#include "NessSunSchema.hpp"
#include "Files.hpp"

namespace demShear {

/// fitted: name -> uncertainty of the coefficients a fit varied; notes:
/// name -> the comment of a coefficient that is neither fitted nor held
inline void writeCoefficients(const std::string& path, const suspension::NessSunCoefficients& c,
                              const std::map<std::string, double>& fitted, const std::string& origin,
                              const std::map<std::string, std::string>& notes = {}) {
  nlohmann::json j;
  writeAtomically(path, [&](std::ostream& o) {
    o.precision(17);  // read back exactly (2/3 stays 2/3)
    o << "// Ness & Sun law coefficients, " << origin << "\n"
      << "// Include inside NessSunCoeffs (constant/transportProperties):  #include \"" << path << "\"\n"
      << "// 'fitted' entries were varied by the fit (+- one standard error); the others were held.\n\n";
    auto line = [&](const std::string& key, double v) {
      o << key << std::string(key.size() < 12 ? 12 - key.size() : 1, ' ') << v << ";";
      auto it = fitted.find(key);
      const auto note = notes.find(key);
      if (it != fitted.end()) o << "  // fitted, +- " << it->second;
      else if (note != notes.end()) o << "  // " << note->second;
      else o << "  // held";
      o << "\n";
      j[key] = {{"value", v}, {"fitted", it != fitted.end()}};
      if (it != fitted.end()) j[key]["error"] = it->second;
    };
    for (const suspension::CoefficientSpec& k : suspension::nessSunSchema()) line(k.key, k.get(c));
    o << "stressRatioLaw " << suspension::name(c.stressRatio.law) << ";\n";
  });
  j["stressRatioLaw"] = suspension::name(c.stressRatio.law);
  j["origin"] = origin;
  writeAtomically(path + ".json", [&](std::ostream& o) { o << j.dump(2) << "\n"; });
}

/// Read a coefficient file: "key value;" entries (// and /* */ comments),
/// the keys of the schema and stressRatioLaw, each at most once; a key not
/// given keeps its default (Table I), and `defaulted` (if given) receives
/// those keys. Refused, with file:line: key and what is allowed: a file that
/// sets nothing (empty, or comments only: it would stand for Table I), an
/// unknown key (a misspelling would silently keep the default), a value that
/// is not one number (a missing ';' joins two entries), a value out of its
/// range, NaN, a key given twice.
inline suspension::NessSunCoefficients readCoefficients(const std::string& path,
                                                        std::vector<std::string>* defaulted = nullptr) {
  const std::string text = suspension::readText(path);
  // tokens with their lines; ';' is a token of its own
  struct Token {
    std::string text;
    int line;
  };
  std::vector<Token> tokens;
  int line = 1;
  std::string cur;
  int curLine = 1;
  auto flush = [&] {
    if (!cur.empty()) tokens.push_back({cur, curLine});
    cur.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      flush();
      while (i < text.size() && text[i] != '\n') ++i;
      ++line;
      continue;
    }
    if (ch == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      flush();
      for (i += 2; i + 1 < text.size() && !(text[i] == '*' && text[i + 1] == '/'); ++i)
        if (text[i] == '\n') ++line;
      ++i;
      continue;
    }
    if (ch == '\n') {
      flush();
      ++line;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(ch))) {
      flush();
      continue;
    }
    if (ch == ';') {
      flush();
      tokens.push_back({";", line});
      continue;
    }
    if (cur.empty()) curLine = line;
    cur += ch;
  }
  flush();

  auto fail = [&](int at, const std::string& what) {
    throw std::runtime_error(path + ":" + std::to_string(at) + ": " + what);
  };
  suspension::NessSunCoefficients c;
  std::map<std::string, int> seen;
  for (std::size_t k = 0; k < tokens.size();) {
    const Token& key = tokens[k];
    if (key.text == ";") fail(key.line, "a ';' without an entry");
    std::vector<Token> value;
    std::size_t j = k + 1;
    for (; j < tokens.size() && tokens[j].text != ";"; ++j) value.push_back(tokens[j]);
    if (j == tokens.size()) fail(key.line, key.text + ": no ';' after the entry");
    k = j + 1;
    if (seen.count(key.text))
      fail(key.line, key.text + ": given twice (first at line " + std::to_string(seen[key.text]) + ")");
    seen[key.text] = key.line;
    if (value.size() != 1)
      fail(key.line, key.text + ": expected one value and ';', got " + std::to_string(value.size()) +
                         " values (a missing ';' joins two entries)");
    const std::string& v = value[0].text;
    if (key.text == "stressRatioLaw") {
      if (!suspension::parseStressRatioLaw(v, c.stressRatio.law))
        fail(key.line, "stressRatioLaw must be NessSun or Trulsson, got " + v);
      continue;
    }
    const suspension::CoefficientSpec* spec = suspension::coefficientSpec(key.text);
    if (!spec) fail(key.line, key.text + ": unknown key (allowed: " + suspension::coefficientKeys() + ", stressRatioLaw)");
    double x;
    if (!suspension::parseNumber(v, x)) fail(key.line, key.text + " must be a number, got " + v);
    if (!spec->allows(x)) fail(key.line, key.text + " = " + v + " is out of range: allowed " + key.text + " in " + spec->range());
    spec->ref(c) = x;
  }
  if (seen.empty())
    fail(1, "sets no coefficient (the file is empty or holds comments only); a coefficients file, as "
            "demShear fit writes it, has \"key value;\" entries of " + suspension::coefficientKeys() +
            ", stressRatioLaw");
  if (defaulted) {
    defaulted->clear();
    for (const suspension::CoefficientSpec& k : suspension::nessSunSchema())
      if (!seen.count(k.key)) defaulted->push_back(k.key);
  }
  const std::string rel = suspension::coefficientRelations(c);
  if (!rel.empty()) fail(seen.count("muT2") ? seen["muT2"] : 1, rel);
  return c;
}

/// A file's coefficients, or Table I's where no file is given (path empty)
inline suspension::NessSunCoefficients coefficientsOrTableI(const std::string& path,
                                                            std::vector<std::string>* defaulted = nullptr) {
  return path.empty() ? suspension::NessSunCoefficients{} : readCoefficients(path, defaulted);
}

}  // namespace demShear
