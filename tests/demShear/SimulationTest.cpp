// Whole runs: affine streaming, restarts and thread-count invariance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "Simulation.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace demShear;

namespace {

RunConfig small(const std::string& out) {
  RunConfig c;
  c.particles = 300;
  c.phi = 0.55;
  c.gammaDotHat = 0.02;
  c.etaHat = 2.15e-3;
  c.strain = 0.1;
  c.transientStrain = 0.0;
  c.sampleStrain = 0.01;
  c.checkpointStrain = 0.05;
  // short velocity-correlation windows (strain 0.027 each, three in the run),
  // so that the checkpoint at strain 0.05 comes after the first has been
  // summed and a restart must carry those sums (with the default windows,
  // longer than the run's strain, dropping them from the checkpoint passed)
  c.correlationDisplacement = 0.05;
  c.output = (std::filesystem::temp_directory_path() / out).string();
  return c;
}

/// A run of c killed, as kill -9 would, `extraSteps` steps after the step
/// that reaches `strain` (its checkpoints stay in c.output); that step count
long killedAt(const RunConfig& c, double strain, long extraSteps = 0) {
  Simulation killed(c);
  killed.initialise();
  const long at = long(std::llround(strain / (c.gammaDotHat * killed.timeStep()))) + extraSteps;
  killed.run(false, at);
  return at;
}

/// The message of the ConfigError a restart of c from `checkpoint` throws,
/// or "" when it is accepted
std::string restartRefusal(const RunConfig& c, const std::string& checkpoint) {
  Simulation s(c);
  try {
    s.restart(checkpoint);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Simulation, DiluteNonInteractingSystemStreamsAffinely) {
  RunConfig c = small("demShearDilute");
  c.phi = 0.01;
  c.particles = 40;
  Simulation sim(c);
  sim.initialise();
  // far apart: no forces, so every peculiar velocity stays zero while the
  // particles cross the sheared boundaries (strain 2)
  const long steps = std::lround(2.0 / (c.gammaDotHat * sim.timeStep()));
  for (long k = 0; k < steps; ++k) sim.step();
  const Particles& p = sim.particles();
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    worst = std::max(worst, std::fabs(p.vx[i] - sim.box().streaming(p.y[i])));
    worst = std::max(worst, std::fabs(p.vy[i]) + std::fabs(p.vz[i]));
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(sim.box().strain, double(steps) * sim.timeStep() * c.gammaDotHat, 1e-12);
}

TEST(Simulation, RestartEqualsTheUninterruptedRun) {
  const RunConfig a = small("demShearRestartA");
  Simulation full(a);
  full.initialise();
  full.run(false);

  // the same settings, killed right after the first checkpoint ...
  const RunConfig b = small("demShearRestartB");
  const long atCheckpoint = killedAt(b, b.checkpointStrain);
  ASSERT_TRUE(std::filesystem::exists(b.output + "/checkpoint.bin"));
  // ... and continued
  Simulation resumed(b);
  resumed.restart(b.output + "/checkpoint.bin");
  EXPECT_EQ(resumed.steps(), atCheckpoint);
  resumed.run(false);

  ASSERT_EQ(full.samples().size(), resumed.samples().size());
  for (std::size_t k = 0; k < full.samples().size(); ++k) {
    EXPECT_EQ(full.samples()[k].stress.total(), resumed.samples()[k].stress.total()) << k;
  }
  EXPECT_EQ(full.particles().x, resumed.particles().x);
  EXPECT_EQ(full.particles().vx, resumed.particles().vx);
  EXPECT_FALSE(std::filesystem::exists(b.output + "/checkpoint.bin"));  // finished: removed
  // the whole summary is the same, its bookkeeping (list builds) included;
  // only the output folder differs
  auto summary = [](const std::string& dir) {
    std::ifstream in(dir + "/summary.json");
    return nlohmann::json::parse(in);
  };
  EXPECT_EQ(summary(a.output), summary(b.output));
}

// A checkpoint at or past the run's strain is refused (continued, it would
// report the checkpoint's strain and skip the correlation)
TEST(Simulation, RestartPastTheRunsStrainIsRefused) {
  RunConfig b = small("demShearRestartPast");
  b.strain = 0.2;
  b.checkpointStrain = 0.15;
  killedAt(b, 0.16);
  RunConfig shorter = b;
  shorter.strain = 0.12;
  const std::string e = restartRefusal(shorter, b.output + "/checkpoint.bin");
  EXPECT_NE(e.find("give a larger --strain"), std::string::npos) << "a checkpoint at strain 0.15 continued to 0.12: " << e;
}

TEST(Simulation, RestartFromAnotherCheckpointFormatNamesBothFormats) {
  RunConfig b = small("demShearRestartF");
  std::filesystem::create_directories(b.output);
  const std::string path = b.output + "/old.bin";
  {
    std::ofstream o(path, std::ios::binary);
    const std::string magic = "demShear-checkpoint-3";
    const std::uint64_t n = magic.size();
    o.write(reinterpret_cast<const char*>(&n), sizeof n);
    o.write(magic.data(), std::streamsize(n));
  }
  const std::string what = restartRefusal(b, path);
  EXPECT_NE(what.find("another version"), std::string::npos) << "an old checkpoint: " << what;
  EXPECT_NE(what.find("format 3"), std::string::npos) << what;
}

TEST(Simulation, RestartFromAnotherConfigurationIsRefused) {
  RunConfig b = small("demShearRestartC");
  killedAt(b, b.checkpointStrain, 1);
  RunConfig other = b;
  other.phi = 0.5;
  // refused for its settings (a missing file throws a ConfigError too)
  const std::string what = restartRefusal(other, b.output + "/checkpoint.bin");
  EXPECT_NE(what.find("was written by a run with other settings"), std::string::npos)
      << "a checkpoint of phi 0.55 for phi 0.5: " << what;
  EXPECT_NE(what.find("phi=0.55"), std::string::npos) << what;
}

#ifdef _OPENMP
// Per-thread buffers reduced in thread order: the thread count changes only
// the order of floating-point sums. Over a short run the states agree to
// near round-off (a dense suspension is chaotic: longer runs drift apart).
TEST(Simulation, ThreadCountChangesOnlyRoundOff) {
  auto runWith = [](int threads) {
    RunConfig c = small("demShearThreads");
    c.threads = threads;
    c.checkpointStrain = 0.0;
    Simulation s(c);
    s.initialise();
    for (int k = 0; k < 100; ++k) s.step();
    return s.particles();
  };
  const Particles one = runWith(1), two = runWith(2);
  double worst = 0.0;
  for (std::size_t i = 0; i < one.size(); ++i) {
    worst = std::max(worst, std::fabs(one.x[i] - two.x[i]));
    worst = std::max(worst, std::fabs(one.vx[i] - two.vx[i]));
  }
  EXPECT_LT(worst, 1e-12);
  omp_set_num_threads(omp_get_num_procs());
}
#endif


// ------------------------------------------------ stress and dissipation
namespace {

struct Reading {
  const char* tangential;
  bool torque;
};
constexpr Reading kReadings[] = {{"surface", true}, {"centres", false}, {"surface", false}, {"none", true}};

/// summary.json of a short viscous run (phi 0.5, St 0.47) of one reading
nlohmann::json viscousRun(const Reading& r, const std::string& name) {
  RunConfig c;
  c.particles = 300;
  c.phi = 0.5;
  c.gammaDotHat = 1e-3;
  c.etaHat = 2.15e-3;
  c.strain = 1.6;
  c.transientStrain = 0.4;
  c.checkpointStrain = 0.0;
  c.threads = 1;
  c.tangentialLubrication = r.tangential;
  c.lubricationTorque = r.torque;
  c.output = (std::filesystem::temp_directory_path() / name).string();
  Simulation s(c);
  s.initialise();
  s.run(false);
  std::ifstream in(c.output + "/summary.json");
  return nlohmann::json::parse(in);
}

}  // namespace

// In steady shear the power the shear puts in, V gammaDot sigma_yx with
// sigma_yx = -(1/V) sum r_y F_x (and the kinetic part), is what the
// lubrication dampers and the sliding contacts take out: the springs store
// nothing on average. A stress of the wrong component (r_x F_y, which
// differs by 40% on the centres' reading), sign or factor breaks it.
// Measured imbalances at this time step: +1-3% (O(dt): 0.2-0.9% at dt/4).
TEST(Simulation, EveryReadingDissipatesWhatTheShearPutsIn) {
  for (const Reading& r : kReadings) {
    SCOPED_TRACE(std::string(r.tangential) + (r.torque ? " + torque" : ", no torque"));
    const nlohmann::json j = viscousRun(r, "demShearDissipation");
    const auto& d = j["dissipation"];
    const double in = d["powerIn"]["mean"], lub = d["lubrication"]["mean"], fr = d["friction"]["mean"];
    const double imbalance = d["imbalance"]["mean"], error = d["imbalance"]["error"];
    EXPECT_GT(in, 0.0);
    EXPECT_GT(lub, 0.0);
    EXPECT_GE(fr, 0.0);
    EXPECT_NEAR((lub + fr - in) / in, imbalance, 1e-12);
    EXPECT_LT(std::fabs(imbalance), 0.06 + 3.0 * error) << "error " << error;
    // the input is the r_y F_x component's
    EXPECT_NEAR(in, 1e-3 * j["sigmaXYHat_ryFx"]["total"]["mean"].get<double>(), 1e-12 * in);
  }
}

// sigmaXYHat is the symmetric part of the two components; with the
// tangential lubrication's torque the antisymmetric part averages to zero
// (the spins are steady: no mean torque, and the gap's couple h n x F_t is
// small), without it the fluid takes up the couple r x F_t and, on the
// centres' velocity, the two components differ by far more than their errors.
TEST(Simulation, ShearStressIsTheSymmetricPartAndAntisymmetricOnlyWithoutTorque) {
  for (const Reading& r : {kReadings[0], kReadings[1]}) {
    SCOPED_TRACE(std::string(r.tangential) + (r.torque ? " + torque" : ", no torque"));
    const nlohmann::json j = viscousRun(r, "demShearAntisymmetric");
    const double xy = j["sigmaXYHat_rxFy"]["total"]["mean"], yx = j["sigmaXYHat_ryFx"]["total"]["mean"];
    const double sym = j["sigmaXYHat"]["total"]["mean"];
    const double anti = j["sigmaXYHat_antisymmetric"]["mean"], error = j["sigmaXYHat_antisymmetric"]["error"];
    EXPECT_NEAR(sym, 0.5 * (xy + yx), 1e-12 * std::fabs(sym));
    EXPECT_NEAR(anti, 0.5 * (xy - yx), 1e-12 * std::fabs(sym));
    if (r.torque) {
      EXPECT_LT(std::fabs(anti), 3.0 * error + 0.01 * sym) << "error " << error;
    } else {
      EXPECT_GT(std::fabs(anti), 10.0 * error);
      EXPECT_GT(std::fabs(anti), 0.1 * sym);
    }
  }
}

// The normal lubrication's pressure vanishes on average whatever carries the
// tangential force: r.F_n = -c(r) r dr/dt is the time derivative of a bounded
// function of r. Its samples scatter widely (approaching pairs push,
// separating ones pull), so the test is against the block error.
TEST(Simulation, FluidPressureAveragesToZero) {
  for (const Reading& r : {kReadings[0], kReadings[3]}) {
    SCOPED_TRACE(std::string(r.tangential) + (r.torque ? " + torque" : ", no torque"));
    const nlohmann::json j = viscousRun(r, "demShearFluidPressure");
    const double pf = j["PHat"]["fluid"]["mean"], error = j["PHat"]["fluid"]["error"];
    const double p = j["PHat"]["total"]["mean"];
    EXPECT_LT(std::fabs(pf), 3.0 * error) << "P fluid " << pf << " +- " << error << " of P " << p;
    EXPECT_LT(error, 0.5 * p);
  }
}

// The time step bounds the strain of a step (a fast shear must not carry a
// pair through a contact in a few steps): at gammaDotHat 0.5 a step is
// strain 0.01, at 1e-3 the contact time sets it as before
TEST(Simulation, TimeStepBoundsTheStrainOfAStep) {
  RunConfig c = small("demShearStepStrain");
  c.gammaDotHat = 0.5;
  Simulation fast(c);
  fast.initialise();
  EXPECT_NEAR(fast.timeStep() * c.gammaDotHat, 0.01, 1e-15);
  c.gammaDotHat = 1e-3;
  Simulation slow(c);
  slow.initialise();
  EXPECT_NEAR(slow.timeStep(), 0.1 * std::sqrt(M_PI / 12.0), 1e-12);  // 0.1 sqrt(m_eff/kn)
}

// A checkpoint whose bytes changed after demShear wrote it (16 flipped in
// the middle: positions and velocities) is refused, not continued
TEST(Simulation, DamagedCheckpointIsRefused) {
  const RunConfig b = small("demShearDamaged");
  killedAt(b, b.checkpointStrain);
  const std::string path = b.output + "/checkpoint.bin";
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(0, std::ios::end);
    const auto size = f.tellg();
    f.seekp(size / 2);
    for (int k = 0; k < 16; ++k) f.put(char(0x5a));
  }
  const std::string e = restartRefusal(b, path);
  EXPECT_NE(e.find("the checksum does not match"), std::string::npos) << "a damaged checkpoint: " << e;
}

// The suspension balance model's ratios in summary.json against the time
// series: with P = -tr(sigma)/3, N1 = sigma_xx - sigma_yy, N2 = sigma_yy -
// sigma_zz (timeseries.csv), sigma_xx = -P + (2 N1 + N2)/3, sigma_yy = -P +
// (N2 - N1)/3, sigma_zz = -P - (N1 + 2 N2)/3; lambda2 and lambda3 are the
// ratios of the steady means of sigma_yy and sigma_zz to sigma_xx's. In a
// dense shear all three are compressive and the gradient direction carries
// the most (lambda2 > lambda3 > 0, as every measurement of the suspension
// balance model's ratios has it).
TEST(Simulation, NormalStressRatiosAreTheSteadyMeansOfTheTimeSeries) {
  const nlohmann::json j = viscousRun(kReadings[0], "demShearNormalStresses");
  std::ifstream ts(std::filesystem::temp_directory_path() / "demShearNormalStresses" / "timeseries.csv");
  std::string line;
  std::getline(ts, line);
  std::vector<std::string> names;
  for (std::size_t a = 0, b; a <= line.size(); a = b + 1) {
    b = line.find(',', a);
    if (b == std::string::npos) b = line.size();
    names.push_back(line.substr(a, b - a));
  }
  auto col = [&](const std::string& n) { return std::size_t(std::find(names.begin(), names.end(), n) - names.begin()); };
  const std::size_t iStrain = col("strain"), iP = col("P"), iN1 = col("N1"), iN2 = col("N2");
  ASSERT_LT(iN2, names.size());
  double xx = 0, yy = 0, zz = 0, n1 = 0;
  int n = 0;
  while (std::getline(ts, line)) {
    std::vector<double> v;
    std::stringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) v.push_back(std::stod(cell));
    if (v[iStrain] < 0.4) continue;  // the run's transient strain
    const double P = v[iP], N1 = v[iN1], N2 = v[iN2];
    xx += -P + (2 * N1 + N2) / 3;
    yy += -P + (N2 - N1) / 3;
    zz += -P - (N1 + 2 * N2) / 3;
    n1 += N1;
    ++n;
  }
  ASSERT_GT(n, 10);
  const auto& a = j["anisotropy"]["total"];
  // the time series carries 10 digits
  EXPECT_NEAR(a["lambda2"]["mean"].get<double>(), yy / xx, 1e-8);
  EXPECT_NEAR(a["lambda3"]["mean"].get<double>(), zz / xx, 1e-8);
  EXPECT_NEAR(j["N1Hat"]["total"]["mean"].get<double>(), n1 / n, 1e-8 * std::fabs(xx / n));
  EXPECT_LT(xx, 0.0);
  const double l2 = a["lambda2"]["mean"], l3 = a["lambda3"]["mean"];
  const double e2 = a["lambda2"]["error"], e3 = a["lambda3"]["error"];
  EXPECT_GT(e2, 0.0);
  EXPECT_LT(e2, 0.2);
  EXPECT_GT(l3, 0.0);
  EXPECT_GT(l2, l3 - 2 * std::hypot(e2, e3)) << "lambda2 " << l2 << " +- " << e2 << ", lambda3 " << l3 << " +- " << e3;
  // the parts add up to the whole
  const auto& N2 = j["N2Hat"];
  EXPECT_NEAR(N2["total"]["mean"].get<double>(),
              N2["contact"]["mean"].get<double>() + N2["fluid"]["mean"].get<double>() + N2["kinetic"]["mean"].get<double>(),
              1e-10 * std::fabs(xx / n));
}
