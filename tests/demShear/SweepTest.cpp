// Sweeps: ensembles over seeds and resuming.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "Sweep.hpp"
#include "analysis/Fit.hpp"

using namespace demShear;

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
