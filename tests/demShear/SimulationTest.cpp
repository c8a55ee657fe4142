// Whole runs: affine streaming, restarts and thread-count invariance.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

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
  c.output = (std::filesystem::temp_directory_path() / out).string();
  return c;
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
  Simulation killed(b);
  killed.initialise();
  const long atCheckpoint = long(std::llround(b.checkpointStrain / (b.gammaDotHat * killed.timeStep())));
  killed.run(false, atCheckpoint);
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
  EXPECT_TRUE(std::filesystem::exists(b.output + "/summary.json"));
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
  Simulation s(b);
  try {
    s.restart(path);
    FAIL() << "an old checkpoint was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("another version"), std::string::npos) << what;
    EXPECT_NE(what.find("format 3"), std::string::npos) << what;
  }
}

TEST(Simulation, RestartFromAnotherConfigurationIsRefused) {
  RunConfig b = small("demShearRestartC");
  Simulation killed(b);
  killed.initialise();
  killed.run(false, 1 + long(std::llround(b.checkpointStrain / (b.gammaDotHat * killed.timeStep()))));
  RunConfig other = b;
  other.phi = 0.5;
  Simulation s(other);
  EXPECT_THROW(s.restart(b.output + "/checkpoint.bin"), ConfigError);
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

