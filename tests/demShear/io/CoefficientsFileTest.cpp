// The coefficient file (OpenFOAM dictionary and JSON) that fit writes.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/CoefficientsFile.hpp"

using namespace demShear;

TEST(CoefficientsFile, RoundTrips) {
  suspension::NessSunCoefficients c;
  c.alphaQS = 0.123456789012345;
  c.stressRatio.law = suspension::StressRatioLaw::Trulsson;
  const std::string path = (std::filesystem::temp_directory_path() / "demShearCoeffs").string();
  writeCoefficients(path, c, {{"alphaQS", 0.01}}, "test");
  const suspension::NessSunCoefficients back = readCoefficients(path);
  EXPECT_EQ(back.alphaQS, c.alphaQS);
  EXPECT_EQ(back.betaQS, 2.0 / 3.0);  // written with 17 digits
  EXPECT_EQ(back.stressRatio.law, suspension::StressRatioLaw::Trulsson);
  EXPECT_TRUE(std::filesystem::exists(path + ".json"));
}
