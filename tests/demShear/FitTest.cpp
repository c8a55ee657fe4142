// The fit recovers known coefficients from data generated with them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "analysis/Fit.hpp"
#include "Sweep.hpp"
#include "io/CoefficientsFile.hpp"

#include <nlohmann/json.hpp>

using namespace demShear;

namespace {
std::vector<FlowPoint> synthetic(const suspension::NessSunCoefficients& truth) {
  std::vector<FlowPoint> d;
  for (double phi : {0.48, 0.52, 0.56, 0.60, 0.63})
    for (double g : {1e-5, 1e-4, 1e-3, 1e-2})
      for (double eta : {1e-3, 1e-2}) {
        const auto s = suspension::evaluateNessSun(truth, phi, g, eta);
        d.push_back({phi, g, eta, s.sigmaHat, 0.0, s.PHat, 0.0, s.fluidFraction(),
                     s.mu * s.contributions.contact(), s.mu * s.contributions.fluid()});
      }
  return d;
}
}  // namespace

TEST(Fit, RecoversKnownCoefficientsFromExactData) {
  suspension::NessSunCoefficients truth;
  truth.alphaHardC = 0.03;
  truth.alphaHardF = 0.015;
  truth.alphaQS = 0.3;
  truth.phiC = 0.58;
  const auto data = synthetic(truth);
  suspension::NessSunCoefficients start;  // Table I, phiC 0.585
  const FitResult r = fitLaw(data, start, {"alphaHardC", "alphaHardF", "alphaQS", "phiC"});
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.coeffs.alphaHardC / 0.03, 1.0, 1e-5);
  EXPECT_NEAR(r.coeffs.alphaHardF / 0.015, 1.0, 1e-5);
  EXPECT_NEAR(r.coeffs.alphaQS / 0.3, 1.0, 1e-5);
  EXPECT_NEAR(r.coeffs.phiC, 0.58, 1e-6);
  EXPECT_LT(r.rms, 1e-6);
  // held coefficients stay where they were
  EXPECT_EQ(r.coeffs.alphaSoftC, start.alphaSoftC);
}

TEST(Fit, SplitResidualsRecoverTheFluidAndContactPrefactors) {
  suspension::NessSunCoefficients truth;
  truth.alphaHardF = 0.035;
  truth.alphaSoftF = 0.4;
  truth.alphaHardC = 0.015;
  const auto data = synthetic(truth);
  const FitResult r = fitLaw(data, suspension::NessSunCoefficients{},
                             {"alphaHardC", "alphaHardF", "alphaSoftF"}, 200, Residuals::Split);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.coeffs.alphaHardF / 0.035, 1.0, 1e-5);
  EXPECT_NEAR(r.coeffs.alphaSoftF / 0.4, 1.0, 1e-5);
  EXPECT_NEAR(r.coeffs.alphaHardC / 0.015, 1.0, 1e-5);
}

TEST(Fit, CoefficientFileRoundTrips) {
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

TEST(Fit, UnknownCoefficientIsNamed) {
  suspension::NessSunCoefficients c;
  EXPECT_THROW(coefficientRef(c, "alphaHard"), std::runtime_error);
}

// An ensemble over seeds (a one-point sweep): the table's mean is the mean
// of the runs' own summaries, and a second call skips the finished runs.
TEST(Sweep, EnsembleMeanIsTheMeanOfTheSeeds) {
  SweepConfig s;
  s.base.particles = 150;
  s.base.strain = 0.2;
  s.base.transientStrain = 0.05;
  s.base.checkpointStrain = 0.0;
  s.phi = {0.55};
  s.gammaDotHat = {4e-2};
  s.etaHat = {2.15e-3};
  s.seeds = {1, 2};
  s.jobs = 2;
  s.output = (std::filesystem::temp_directory_path() / "demShearEnsemble").string();
  std::filesystem::remove_all(s.output);
  const std::string table = runSweep(s, false);
  const std::vector<FlowPoint> rows = readFlowCurve(table);
  ASSERT_EQ(rows.size(), 1u);
  double sum = 0.0;
  for (const auto& entry : std::filesystem::directory_iterator(s.output + "/points")) {
    std::ifstream in(entry.path() / "summary.json");
    nlohmann::json j;
    in >> j;
    sum += j["sigmaXYHat"]["total"]["mean"].get<double>();
  }
  EXPECT_NEAR(rows[0].sigma, sum / 2.0, 1e-9 * std::fabs(sum));  // the table has 10 digits
  runSweep(s, false);  // resumes: nothing left to run, same table
  EXPECT_EQ(readFlowCurve(table)[0].sigma, rows[0].sigma);
}
