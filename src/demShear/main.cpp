// demShear: lubrication-contact DEM of a dense suspension in simple shear
// (Ness & Sun, Sections II and IV).
//
//   demShear run [--config FILE] [--phi X] [--gamma-dot-hat X] [--eta-hat X]
//                [--particles N] [--strain X] [--seed N] [--threads N]
//                [--friction X] [--no-lubrication] [--output DIR] [--restart FILE]
//   demShear bench [--steps N] [--particles N]
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "Simulation.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace demShear;

namespace {

double benchmark(RunConfig c, long steps, int threads) {
  c.threads = threads;
  c.checkpointStrain = 0.0;
  Simulation sim(c);
  sim.initialise();
  for (int k = 0; k < 200; ++k) sim.step();  // leave the initial transient of the list
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) sim.step();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return double(steps) * double(sim.particles().size()) / s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "demShear: lubrication-contact DEM of dense non-Brownian suspensions in simple shear\n"
      "(Ness & Sun). Reduced units: small-particle diameter d, density rho and contact\n"
      "stiffness kn are 1."};
  app.require_subcommand(1);

  RunConfig cfg;
  std::string configFile, restartFile;
  bool noLub = false, quiet = false;

  CLI::App* run = app.add_subcommand("run", "run one state point, write DIR/summary.json and time series");
  run->add_option("--config", configFile, "TOML settings ([system] [flow] [contact] [lubrication] [run]); flags override it");
  CLI::Option* oPhi = run->add_option("--phi", cfg.phi, "solid volume fraction (default 0.56)");
  CLI::Option* oG = run->add_option("--gamma-dot-hat", cfg.gammaDotHat, "shear rate gammaDot sqrt(rho d^3/kn) (default 1e-3)");
  CLI::Option* oE = run->add_option("--eta-hat", cfg.etaHat, "fluid viscosity etaF/sqrt(kn rho d) (default 2.15e-3)");
  CLI::Option* oN = run->add_option("--particles", cfg.particles, "number of spheres (default 2000)");
  CLI::Option* oS = run->add_option("--strain", cfg.strain, "total strain (default 5)");
  CLI::Option* oSeed = run->add_option("--seed", cfg.seed, "seed of the initial state (default 1)");
  CLI::Option* oT = run->add_option("--threads", cfg.threads, "OpenMP threads, 0 = all (default 0)");
  CLI::Option* oF = run->add_option("--friction", cfg.friction, "Coulomb friction mu_p (default 1)");
  CLI::Option* oTr = run->add_option("--transient-strain", cfg.transientStrain, "strain left out of the averages (default 1)");
  CLI::Option* oO = run->add_option("--output", cfg.output, "output folder (default demShear-run)");
  run->add_flag("--no-lubrication", noLub, "dry granular run (no lubrication forces)");
  run->add_option("--restart", restartFile, "continue from DIR/checkpoint.bin of an interrupted run");
  run->add_flag("--quiet", quiet, "no progress line");

  long benchSteps = 2000;
  std::int64_t benchN = 2000;
  CLI::App* bench = app.add_subcommand("bench", "particle-steps per second, N = 2000, phi = 0.56, gammaDotHat = 1e-3, etaHat = 2.15e-3");
  bench->add_option("--steps", benchSteps, "timed steps per case (default 2000)");
  bench->add_option("--particles", benchN, "particles (default 2000)");

  CLI11_PARSE(app, argc, argv);

  try {
    if (run->parsed()) {
      RunConfig file;
      if (!configFile.empty()) {
        file.readToml(configFile);
      }
      // flags override the file
      RunConfig merged = file;
      auto take = [&](CLI::Option* o, auto& dst, const auto& src, const char* key, const char* flag) {
        if (o->count()) {
          dst = src;
          merged.source[key] = flag;
        }
      };
      take(oPhi, merged.phi, cfg.phi, "phi", "--phi");
      take(oG, merged.gammaDotHat, cfg.gammaDotHat, "gammaDotHat", "--gamma-dot-hat");
      take(oE, merged.etaHat, cfg.etaHat, "etaHat", "--eta-hat");
      take(oN, merged.particles, cfg.particles, "particles", "--particles");
      take(oS, merged.strain, cfg.strain, "strain", "--strain");
      take(oSeed, merged.seed, cfg.seed, "seed", "--seed");
      take(oT, merged.threads, cfg.threads, "threads", "--threads");
      take(oF, merged.friction, cfg.friction, "friction", "--friction");
      take(oTr, merged.transientStrain, cfg.transientStrain, "transientStrain", "--transient-strain");
      take(oO, merged.output, cfg.output, "output", "--output");
      if (noLub) merged.lubrication = false;

      Simulation sim(merged);
      if (!restartFile.empty())
        sim.restart(restartFile);
      else
        sim.initialise();
      if (!quiet)
        std::fprintf(stderr, "demShear: %zu particles, box %.3g d, dt %.3g t0, %s\n",
                     sim.particles().size(), sim.box().L.x(), sim.timeStep(),
                     merged.lubrication ? "lubricated" : "dry");
      sim.run(!quiet);
      std::printf("%s/summary.json\n", merged.output.c_str());
      return 0;
    }
    if (bench->parsed()) {
      RunConfig c;
      c.particles = benchN;
      c.phi = 0.56;
      c.gammaDotHat = 1e-3;
      c.etaHat = 2.15e-3;
      c.friction = 1.0;
      int maxThreads = 1;
#ifdef _OPENMP
      maxThreads = omp_get_num_procs();
#endif
      const double lub1 = benchmark(c, benchSteps, 1);
      const double lub2 = maxThreads >= 2 ? benchmark(c, benchSteps, 2) : 0.0;
      RunConfig dry = c;
      dry.lubrication = false;
      const double dry1 = benchmark(dry, benchSteps, 1);
      std::printf("demShear bench: N = %lld, phi = 0.56, gammaDotHat = 1e-3, etaHat = 2.15e-3, mu_p = 1, %ld steps\n",
                  static_cast<long long>(benchN), benchSteps);
      std::printf("  lubricated, 1 thread : %.3e particle-steps/s\n", lub1);
      if (lub2 > 0)
        std::printf("  lubricated, 2 threads: %.3e particle-steps/s  (%.2fx one thread)\n", lub2, lub2 / lub1);
      std::printf("  dry,        1 thread : %.3e particle-steps/s  (%.2fx lubricated)\n", dry1, dry1 / lub1);
      return 0;
    }
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "demShear: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "demShear: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
