// Sweeps: ensembles over seeds, resuming, and the table they write.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>

#include "calibration/Sweep.hpp"
#include "calibration/Fit.hpp"
#include "io/FlowCurveTable.hpp"

using namespace demShear;

namespace {

SweepConfig tinySweep(const std::string& name) {
  SweepConfig s;
  s.base.particles = 150;
  s.base.strain = 0.2;
  s.base.transientStrain = 0.05;
  s.base.checkpointStrain = 0.0;
  s.phi = {0.55};
  s.gammaDotHat = {4e-2};
  s.etaHat = {2.15e-3};
  s.seeds = {1};
  s.jobs = 1;
  s.output = (std::filesystem::temp_directory_path() / name).string();
  std::filesystem::remove_all(s.output);
  return s;
}

std::string onlyPoint(const SweepConfig& s) {
  return std::filesystem::directory_iterator(s.output + "/points")->path().string();
}

}  // namespace

// An ensemble over seeds (a one-point sweep): the table's mean is the mean
// of the runs' own summaries, and a second call skips the finished runs.
TEST(Sweep, EnsembleMeanIsTheMeanOfTheSeeds) {
  SweepConfig s = tinySweep("demShearEnsemble");
  s.seeds = {1, 2};
  s.jobs = 2;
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


// A resumed sweep reads its finished points and does not run them again:
// their files are left as they were
TEST(Sweep, ResumeLeavesFinishedPointsUntouched) {
  const SweepConfig s = tinySweep("demShearResume");
  runSweep(s, false);
  const std::string summary = onlyPoint(s) + "/summary.json";
  const auto written = std::filesystem::last_write_time(summary);
  std::ofstream(onlyPoint(s) + "/timeseries.csv", std::ios::app) << "# marker\n";
  runSweep(s, false);
  EXPECT_EQ(std::filesystem::last_write_time(summary), written);
  std::ifstream ts(onlyPoint(s) + "/timeseries.csv");
  std::string text((std::istreambuf_iterator<char>(ts)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("# marker"), std::string::npos) << "the finished point was run again";
}

// A finished point of other settings (here N) is never taken for this sweep's:
// the sweep stops and names what differs
TEST(Sweep, FinishedPointOfOtherSettingsIsRefusedNamingTheDifference) {
  SweepConfig s = tinySweep("demShearStale");
  runSweep(s, false);
  s.base.particles = 160;
  try {
    runSweep(s, false);
    FAIL() << "a point of N = 150 was reused for N = 160";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("was computed with other settings"), std::string::npos) << what;
    EXPECT_NE(what.find("particles: 150 there, 160 now"), std::string::npos) << what;
  }
}

// A summary that is not JSON (demShear writes them atomically: something
// else broke it) does not stop the sweep: the point runs again
TEST(Sweep, CorruptSummaryIsRunAgain) {
  const SweepConfig s = tinySweep("demShearCorrupt");
  runSweep(s, false);
  const std::string summary = onlyPoint(s) + "/summary.json";
  std::ofstream(summary) << "{ \"sigmaXYHat\": ";
  const std::string table = runSweep(s, false);
  std::ifstream in(summary);
  EXPECT_NO_THROW(nlohmann::json::parse(in));
  EXPECT_EQ(readFlowCurve(table).size(), 1u);
}

// The table's header is the schema's (io/FlowCurveTable.hpp), every row fills
// every column, and the columns named in the schema hold what their names
// say, read back here from the runs' summary.json by hand.
TEST(Sweep, TableColumnsAreTheSchemasAndHoldWhatTheySay) {
  SweepConfig s = tinySweep("demShearTable");
  s.phi = {0.5, 0.55};
  const std::string table = runSweep(s, false);
  std::ifstream in(table);
  std::string head, line;
  std::getline(in, head);
  EXPECT_EQ(head, flowCurve::header());
  std::map<double, std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) v.push_back(std::stod(f));
    ASSERT_EQ(v.size(), std::size_t(flowCurve::Count)) << line;
    rows[v[flowCurve::Phi]] = v;
  }
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& entry : std::filesystem::directory_iterator(s.output + "/points")) {
    std::ifstream js(entry.path() / "summary.json");
    nlohmann::json j;
    js >> j;
    const std::vector<double>& v = rows.at(j["phi"].get<double>());
    auto near = [](double a, double b) { return std::fabs(a - b) <= 1e-9 * std::fabs(b) + 1e-300; };
    EXPECT_TRUE(near(v[flowCurve::GammaDotHat], 4e-2));
    EXPECT_TRUE(near(v[flowCurve::St], 4e-2 / 2.15e-3));
    EXPECT_EQ(v[flowCurve::Seeds], 1.0);
    EXPECT_TRUE(near(v[flowCurve::SigmaXYContact], j["sigmaXYHat"]["contact"]["mean"].get<double>()));
    EXPECT_TRUE(near(v[flowCurve::PFluid], j["PHat"]["fluid"]["mean"].get<double>()));
    EXPECT_TRUE(near(v[flowCurve::Mu], v[flowCurve::SigmaXY] / v[flowCurve::P]));
    EXPECT_TRUE(near(v[flowCurve::CoordinationNumber], j["coordinationNumber"]["mean"].get<double>()));
    EXPECT_TRUE(near(v[flowCurve::FabricA12Lubrication], j["fabricA12"]["lubrication"]["mean"].get<double>()));
  }
}
