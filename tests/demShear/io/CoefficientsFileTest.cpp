// The coefficient file (OpenFOAM dictionary and JSON) that fit writes and
// verify, curve and fit --start read.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "NessSunSchema.hpp"
#include "io/CoefficientsFile.hpp"

using namespace demShear;

namespace {

std::string file(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::string& path) {
  try {
    readCoefficients(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// Every key of the schema, each at a value that is not its default (and
// inside its range), comes back exactly; so does the stress-ratio law
TEST(CoefficientsFile, EveryKeyRoundTripsAtANonDefaultValue) {
  suspension::NessSunCoefficients c;
  int k = 0;
  for (const suspension::CoefficientSpec& s : suspension::nessSunSchema()) {
    const double v = s.bounded() ? s.lo + (s.hi - s.lo) * (0.31 + 0.01 * k) : s.defaultValue() * 1.37 + 0.011 * (k + 1);
    ASSERT_NE(v, s.defaultValue()) << s.key;
    ASSERT_TRUE(s.allows(v)) << s.key;
    s.ref(c) = v;
    ++k;
  }
  c.stressRatio.muT2 = c.stressRatio.muT1 + 0.5;  // the law's own order
  c.stressRatio.law = suspension::StressRatioLaw::Trulsson;
  const std::string path = (std::filesystem::temp_directory_path() / "demShearCoeffs").string();
  writeCoefficients(path, c, {{"alphaQS", 0.01}}, "test");
  const suspension::NessSunCoefficients back = readCoefficients(path);
  for (const suspension::CoefficientSpec& s : suspension::nessSunSchema()) EXPECT_EQ(s.get(back), s.get(c)) << s.key;
  EXPECT_EQ(back.stressRatio.law, suspension::StressRatioLaw::Trulsson);
  EXPECT_TRUE(std::filesystem::exists(path + ".json"));
}

// What a hand-edited file can get wrong is refused with file:line: key and
// what is allowed, never read as something else
TEST(CoefficientsFile, BadEntriesAreRefusedWithLineKeyAndRange) {
  struct Case {
    const char* text;
    const char* expect;
  };
  const Case cases[] = {
      {"alphaQS 0.2;\nphiC 1.5;\n", ":2: phiC = 1.5 is out of range: allowed phiC in (0, 1)"},
      {"phiC nan;\n", ":1: phiC = nan is out of range"},
      {"alphaHardF -0.01;\n", ":1: alphaHardF = -0.01 is out of range: allowed alphaHardF in [0, inf)"},
      {"// a comment\nphiCC 0.6;\n", ":2: phiCC: unknown key (allowed: alphaHardC,"},
      {"phiC 0.6\nalphaQS 0.3;\n", ":1: phiC: expected one value and ';', got 3 values (a missing ';' joins two entries)"},
      {"phiC 0.6;\nphiC 0.59;\n", ":2: phiC: given twice (first at line 1)"},
      {"phiC 0.6;\nalphaQS 0.3\n", ":2: alphaQS: no ';' after the entry"},
      {"alphaQS 0.3x;\n", ":1: alphaQS must be a number, got 0.3x"},
      {"muT1 0.5;\nmuT2 0.4;\n", ":2: muT2 = 0.4 is below muT1 = 0.5"},
      {"stressRatioLaw muI;\n", ":1: stressRatioLaw must be NessSun or Trulsson, got muI"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const std::string path = file("demShearBadCoeffs" + std::to_string(k++), c.text);
    const std::string e = errorOf(path);
    EXPECT_NE(e.find(path + c.expect), std::string::npos) << "text: " << c.text << "\nerror: " << e;
  }
  // comments of both kinds and several entries on a line are fine
  const std::string ok = file("demShearGoodCoeffs", "/* Table I,\n but */ phiC 0.58; alphaQS 0.2; // done\n");
  EXPECT_EQ(errorOf(ok), "");
  EXPECT_EQ(readCoefficients(ok).phiC, 0.58);
}
