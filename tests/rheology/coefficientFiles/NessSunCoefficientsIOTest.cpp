// The material from a coefficient dictionary's entries
// (src/rheology/coefficientFiles/NessSunCoefficientsIO.hpp): rho is taken as
// the OpenFOAM model takes it (NessSun::readDensity), from NessSunCoeffs or
// else from the enclosing dictionary (a VOF phase), both agreeing where both
// give it; checked against values written here.
#include <gtest/gtest.h>

#include <map>
#include <stdexcept>
#include <string>

#include "coefficientFiles/NessSunCoefficientsIO.hpp"

using namespace suspension;

namespace {
using Entries = std::map<std::string, std::string>;
const Entries withRho{{"d", "1e-4"}, {"rho", "1200"}, {"kn", "2"}, {"nuFluid", "1e-3"}};
const Entries withoutRho{{"d", "1e-4"}, {"kn", "2"}, {"nuFluid", "1e-3"}};
}  // namespace

TEST(MaterialFromEntries, DensityFromTheCoefficientsOrElseTheEnclosingDictionary) {
  EXPECT_EQ(materialFromEntries(withRho).rho, 1200.0);
  EXPECT_EQ(materialFromEntries(withoutRho, {{"rho", "1500"}}).rho, 1500.0);
  EXPECT_EQ(materialFromEntries(withRho, {{"rho", "1200"}}).rho, 1200.0);
  // etaF = rho nuFluid with the rho taken
  EXPECT_DOUBLE_EQ(materialFromEntries(withoutRho, {{"rho", "1500"}}).etaF, 1.5);
  EXPECT_THROW(materialFromEntries(withoutRho), std::runtime_error);
}

TEST(MaterialFromEntries, RefusesTwoDifferentDensities) {
  try {
    materialFromEntries(withRho, {{"rho", "1000"}}, "suspension");
    FAIL() << "two different rho accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("rho 1200 of NessSunCoeffs differs from rho 1000 of suspension"),
              std::string::npos)
        << e.what();
  }
}
