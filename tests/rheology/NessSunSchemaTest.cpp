// The coefficient schema against what the OpenFOAM model's header documents:
// every keyword of the schema is in NessSun.H's table with the schema's
// default, and the table lists no coefficient the schema lacks.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "NessSunSchema.hpp"

namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

double number(const std::string& t) {  // "2/3" too
  const auto slash = t.find('/');
  return slash == std::string::npos ? std::stod(t) : std::stod(t.substr(0, slash)) / std::stod(t.substr(slash + 1));
}

/// keyword -> documented default, from the \table of NessSun.H
std::map<std::string, std::string> documentedDefaults() {
  std::ifstream in(SVM_SOURCE_DIR "/src/suspensionViscosityModels/NessSun/NessSun.H");
  std::map<std::string, std::string> out;
  std::string line;
  bool inTable = false;
  while (std::getline(in, line)) {
    if (line.find("\\table") != std::string::npos) { inTable = true; continue; }
    if (line.find("\\endtable") != std::string::npos) break;
    if (!inTable) continue;
    std::vector<std::string> cols;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, '|');) cols.push_back(trim(c));
    if (cols.size() < 4 || cols[0] == "Property") continue;
    std::vector<std::string> keys, values;
    std::stringstream k(cols[0]), v(cols[3]);
    for (std::string t; std::getline(k, t, ',');) keys.push_back(trim(t));
    for (std::string t; v >> t;) values.push_back(t);
    for (std::size_t i = 0; i < keys.size(); ++i) out[keys[i]] = i < values.size() ? values[i] : "";
  }
  return out;
}

}  // namespace

TEST(NessSunSchema, HeaderTableAgreesWithTheSchema) {
  const auto doc = documentedDefaults();
  ASSERT_GT(doc.size(), 10u) << "no table read from NessSun.H";
  for (const suspension::CoefficientSpec& s : suspension::nessSunSchema()) {
    auto it = doc.find(s.key);
    ASSERT_NE(it, doc.end()) << s.key << " is not in NessSun.H's table";
    EXPECT_NEAR(number(it->second), s.defaultValue(), 1e-12) << s.key << ": NessSun.H says " << it->second;
  }
  // the table's other rows are the material and the model's own keywords
  for (const auto& [key, value] : doc) {
    const bool known = suspension::coefficientSpec(key) != nullptr ||
                       std::string("d rho kn nuFluid stressRatioLaw writeFields").find(key) != std::string::npos;
    EXPECT_TRUE(known) << key << " is in NessSun.H's table but not in the schema";
  }
}

TEST(NessSunSchema, RangesOfTheCoefficients) {
  const suspension::CoefficientSpec* phiC = suspension::coefficientSpec("phiC");
  ASSERT_NE(phiC, nullptr);
  EXPECT_FALSE(phiC->allows(0.0));
  EXPECT_FALSE(phiC->allows(1.0));
  EXPECT_TRUE(phiC->allows(0.585));
  EXPECT_FALSE(phiC->allows(std::nan("")));
  EXPECT_EQ(phiC->range(), "(0, 1)");
  EXPECT_EQ(suspension::coefficientSpec("alphaQS")->range(), "[0, inf)");
  EXPECT_TRUE(suspension::coefficientSpec("betaQS")->allows(-3.0));
  EXPECT_EQ(suspension::coefficientSpec("nonsense"), nullptr);
  suspension::NessSunCoefficients c;
  c.stressRatio.muT2 = 0.1;
  EXPECT_NE(suspension::coefficientRelations(c), "");
}
