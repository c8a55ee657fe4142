// demShear: lubrication-contact DEM of a dense suspension in simple shear
// (Ness & Sun, Sections II and IV).
//
//   demShear run [--config FILE] [--phi X] [--gamma-dot-hat X] [--eta-hat X]
//                [--particles N] [--strain X] [--seed N] [--threads N]
//                [--friction X] [--no-lubrication] [--output DIR] [--restart FILE]
//   demShear bench [--steps N] [--particles N] [--repeats N]
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>
#include <utility>
#include <vector>

#include "Ranks.hpp"
#include "Simulation.hpp"
#include "Sweep.hpp"
#include "analysis/Fit.hpp"
#include "commands/Microstructure.hpp"
#include "io/CoefficientsFile.hpp"

#include <map>
#include <set>
#include <sstream>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace demShear;

namespace {

struct BenchResult {
  double particleSteps;  ///< particle-steps per second
  double dt;             ///< time step [t0]
  double strainPerHour;  ///< strain per hour of wall time
};

BenchResult benchmark(RunConfig c, long steps, int threads) {
  c.threads = threads;
  c.checkpointStrain = 0.0;
  Simulation sim(c);
  sim.initialise();
  for (int k = 0; k < 200; ++k) sim.step();  // leave the initial transient of the list
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) sim.step();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {double(steps) * double(sim.particles().size()) / s, sim.timeStep(),
          3600.0 * double(steps) * sim.timeStep() * c.gammaDotHat / s};
}

/// Two single-thread runs at once, one on each CPU: what the machine gives
/// two independent workers (faster, slower). A fixed split of the work
/// between two threads waits for the slower CPU: at most twice its speed.
std::pair<double, double> sideBySide(const RunConfig& c, long steps) {
  BenchResult a{0, 0, 0}, b{0, 0, 0};
  std::thread other([&] { b = benchmark(c, steps, 1); });
  a = benchmark(c, steps, 1);
  other.join();
  return {std::max(a.particleSteps, b.particleSteps), std::min(a.particleSteps, b.particleSteps)};
}

/// Synchronisations of an implicit lubricated step on 2 threads: two
/// parallel regions (a fork and a join each), the barrier before each damper
/// sweep, a barrier per colour of each sweep, the barrier before the force
/// reduction (Integrator::step)
constexpr int kSyncsPerStep = 11;

/// What the host gives any 2-thread code that synchronises as often as a
/// demShear step: a fixed amount of arithmetic (no memory traffic, nothing
/// shared) done on 1 thread, then split over 2 threads that meet at a barrier
/// after every `grain` seconds of one-thread work; the speed-up. A virtual
/// CPU that the host takes away for a while stalls the other at the next
/// barrier, which two independent runs side by side do not show.
double synchronisedScaling(double grain) {
  auto work = [](long n, double x) {
    for (long k = 0; k < n; ++k) x = x * 0.9999999 + 1e-7 * std::sqrt(x + double(k));
    return x;
  };
  using clock = std::chrono::steady_clock;
  // grain in units of work, from a short calibration
  long perGrain = 1000;
  for (;;) {
    const auto t0 = clock::now();
    volatile double sink = work(perGrain, 1.0);
    (void)sink;
    if (std::chrono::duration<double>(clock::now() - t0).count() > 2e-3) break;
    perGrain *= 2;
  }
  {
    const auto t0 = clock::now();
    volatile double sink = work(perGrain, 1.0);
    (void)sink;
    perGrain = std::max(2L, long(double(perGrain) * grain / std::chrono::duration<double>(clock::now() - t0).count()));
  }
  const long grains = std::max(10L, long(0.5 / grain));  // about half a second on one thread
  double sink = 0.0;
  auto t0 = clock::now();
  for (long g = 0; g < grains; ++g) sink += work(perGrain, 1.0 + double(g));
  const double one = std::chrono::duration<double>(clock::now() - t0).count();
  t0 = clock::now();
#pragma omp parallel num_threads(2) reduction(+ : sink)
  for (long g = 0; g < grains; ++g) {
    sink += work(perGrain / 2, 1.0 + double(g));
#pragma omp barrier
  }
  const double two = std::chrono::duration<double>(clock::now() - t0).count();
  volatile double keep = sink;  // the work is not optimised away
  (void)keep;
  return one / two;
}

/// The round trip of a cache line between two threads [s] (one writes a
/// flag, the other answers): what every datum written on one CPU and read on
/// the other costs, e.g. the particles near the planes where two threads'
/// halves of the box meet
double cacheLineRoundTrip() {
  struct alignas(64) Flag {
    std::atomic<long> v{0};
  };
  Flag flag;
  const long rounds = 100000;
  std::thread other([&] {
    for (long k = 0; k < rounds; ++k) {
      while (flag.v.load(std::memory_order_acquire) != 2 * k + 1) {
      }
      flag.v.store(2 * k + 2, std::memory_order_release);
    }
  });
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < rounds; ++k) {
    flag.v.store(2 * k + 1, std::memory_order_release);
    while (flag.v.load(std::memory_order_acquire) != 2 * k + 2) {
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  other.join();
  return s / double(rounds);
}

}  // namespace

int main(int argc, char** argv) {
  Ranks ranks(argc, argv);  // MPI only under mpirun (for sweep)
  CLI::App app{
      "demShear: lubrication-contact DEM of dense non-Brownian suspensions in simple shear\n"
      "(Ness & Sun). Reduced units: small-particle diameter d, density rho and contact\n"
      "stiffness kn are 1."};
  app.require_subcommand(1);

  std::string configFile, restartFile;
  bool noLub = false, quiet = false;

  CLI::App* run = app.add_subcommand("run", "run one state point, write DIR/summary.json and time series");
  run->add_option("--config", configFile, "TOML settings ([system] [flow] [contact] [lubrication] [model] [run]); flags override it");
  // one option per setting with a flag (io/Config.cpp's settings()), as
  // text: parsed, checked and recorded as the value's source after parsing
  const RunConfig defaults;
  std::map<std::string, std::string> flagText;
  std::vector<std::pair<CLI::Option*, const Setting*>> settingOptions;
  for (const Setting& k : settings()) {
    if (!k.flag) continue;
    const std::string dflt = k.value(defaults, 6);
    std::string help = std::string(k.help) + " (default " + (dflt.empty() ? "none" : dflt) + "; [" + k.table + "] " +
                       k.key + ")";
    if (std::string(k.name) == "preset")
      for (const Preset& m : presets()) help += std::string("; \"") + m.name + "\": " + m.description;
    CLI::Option* o = run->add_option(k.flag, flagText[k.name], help)
                         ->type_name(k.real ? "X" : k.integer ? "N" : k.boolean ? "true|false" : "TEXT");
    if (!k.choices.empty()) o->check(CLI::IsMember(k.choices));
    settingOptions.emplace_back(o, &k);
  }
  run->add_flag("--no-lubrication", noLub, "dry granular run (no lubrication forces)");
  run->add_option("--restart", restartFile, "continue from DIR/checkpoint.bin of an interrupted run");
  run->add_flag("--quiet", quiet, "no progress line");
  bool overwrite = false;
  run->add_flag("--overwrite", overwrite, "run into a folder that holds another run's results or checkpoint, replacing them");
  std::vector<std::int64_t> seedList;
  run->add_option("--seeds", seedList, "an ensemble: one run per seed (DIR/points/...), concurrently, and DIR/flowcurve.csv with the means and errors over the seeds")
      ->delimiter(',');

  long benchSteps = 2000;
  std::int64_t benchN = 2000;
  CLI::App* bench = app.add_subcommand("bench", "particle-steps per second, N = 2000, phi = 0.56, gammaDotHat = 1e-3, etaHat = 2.15e-3");
  bench->add_option("--steps", benchSteps, "timed steps per case (default 2000)");
  bench->add_option("--particles", benchN, "particles (default 2000)");
  int benchRepeats = 5;
  bench->add_option("--repeats", benchRepeats, "runs per case, the fastest reported (default 5)")
      ->check(CLI::PositiveNumber);

  std::string sweepFile;
  CLI::App* sweep = app.add_subcommand("sweep", "run a grid of state points from a TOML file, write OUTPUT/flowcurve.csv (resumable)");
  sweep->add_option("file", sweepFile, "sweep settings ([sweep] phi, gammaDotHat, etaHat, seeds, output, jobs + run tables)")
      ->required()->check(CLI::ExistingFile);

  std::string table, startFile, outFile = "nessSunCoeffs", fitList;
  CLI::App* fit = app.add_subcommand("fit", "least-squares fit of chosen law coefficients to a flow-curve table");
  fit->add_option("--table", table, "flowcurve.csv of demShear sweep")->required()->check(CLI::ExistingFile);
  fit->add_option("--fit", fitList, "comma-separated coefficients to vary, e.g. alphaHardC,alphaHardF,phiC")->required();
  fit->add_option("--start", startFile, "coefficient file with the starting and held values (default: Table I)");
  fit->add_option("--output", outFile, "OpenFOAM coefficient file to write (and FILE.json); default nessSunCoeffs");
  bool splitResiduals = false;
  fit->add_flag("--split", splitResiduals, "fit the contact and fluid parts of sigma separately (and P), not total sigma");

  std::string coeffFile;
  double tolerance = 0.25;
  CLI::App* verify = app.add_subcommand("verify", "compare a coefficient file with a flow-curve table; exit 1 above tolerance");
  verify->add_option("--coeffs", coeffFile, "coefficient file (demShear fit output)")->required()->check(CLI::ExistingFile);
  verify->add_option("--table", table, "flowcurve.csv")->required()->check(CLI::ExistingFile);
  verify->add_option("--tolerance", tolerance, "largest allowed |model/DEM - 1| of sigma and P (default 0.25)");

  CLI::App* curve = app.add_subcommand("curve", "the law's flow curves at the table's (phi, etaHat), as CSV blocks for plotting");
  curve->add_option("--coeffs", coeffFile, "coefficient file")->required()->check(CLI::ExistingFile);
  curve->add_option("--table", table, "flowcurve.csv: which phi, etaHat and rate range")->required()->check(CLI::ExistingFile);

  std::vector<std::string> microRuns;
  std::string microCsv;
  CLI::App* micro = app.add_subcommand(
      "microstructure", "Section IV's table from finished runs: second harmonics of Fig. 4's distributions, fabric, xi");
  micro->add_option("runs", microRuns, "run folders (summary.json) or sweep folders (points/*/summary.json)")
      ->required();
  micro->add_option("--output", microCsv, "CSV with one row per run (columns by name, for plots)");

  CLI11_PARSE(app, argc, argv);

  try {
    if (run->parsed()) {
      RunConfig file;
      if (!configFile.empty()) {
        file.readToml(configFile);
      }
      // flags override the file
      RunConfig merged = file;
      for (const auto& [o, k] : settingOptions)
        if (o->count()) {
          k->set(merged, flagText[k->name], k->flag);
          merged.source[k->name] = k->flag;
        }
      merged.applyPreset();
      if (noLub) merged.lubrication = false;

      if (!seedList.empty()) {
        if (!restartFile.empty()) throw ConfigError("--seeds and --restart do not go together (an ensemble resumes by itself)");
        for (std::size_t a = 0; a < seedList.size(); ++a)
          for (std::size_t b = a + 1; b < seedList.size(); ++b)
            if (seedList[a] == seedList[b])
              throw ConfigError("--seeds: " + std::to_string(seedList[a]) + " is listed twice");
        // an ensemble is a one-point sweep over the seeds
        SweepConfig sc;
        sc.base = merged;
        sc.phi = {merged.phi};
        sc.gammaDotHat = {merged.gammaDotHat};
        sc.etaHat = {merged.etaHat};
        sc.seeds = seedList;
        sc.output = merged.output;
        sc.base.validate();
        std::printf("%s\n", runSweep(sc, !quiet).c_str());
        return 0;
      }
      // another run's results are never replaced without being asked
      if (restartFile.empty() && !overwrite) {
        for (const char* f : {"/checkpoint.bin", "/summary.json"}) {
          const std::string path = merged.output + f;
          if (!std::filesystem::exists(path)) continue;
          throw ConfigError(std::string(f) == "/checkpoint.bin"
                                ? path + " holds an interrupted run: continue it with --restart " + path +
                                      ", or start again with --overwrite"
                                : path + " holds a finished run: choose another --output, or replace it with --overwrite");
        }
      }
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
    if (sweep->parsed()) {
      SweepConfig sc;
      sc.readToml(sweepFile);
      const std::string table = runSweep(sc, true);
      if (!table.empty()) std::printf("%s\n", table.c_str());
      return 0;
    }
    if (fit->parsed()) {
      const std::vector<FlowPoint> data = readFlowCurve(table);
      std::vector<std::string> names;
      std::stringstream ss(fitList);
      for (std::string n; std::getline(ss, n, ',');)
        if (!n.empty()) names.push_back(n);
      suspension::NessSunCoefficients start;
      if (!startFile.empty()) start = readCoefficients(startFile);
      for (const auto& n : names) coefficientRef(start, n);  // unknown names stop here
      const FitResult r = fitLaw(data, start, names, 200, splitResiduals ? Residuals::Split : Residuals::Total);
      std::printf("demShear fit: %zu points, %zu coefficients, %d iterations, %s, rms log residual %.4f\n",
                  data.size(), names.size(), r.iterations, r.converged ? "converged" : "NOT converged", r.rms);
      std::map<std::string, double> fitted;
      for (std::size_t k = 0; k < names.size(); ++k) {
        std::printf("  %-12s %12.6g +- %.3g\n", names[k].c_str(), r.values[k], r.errors[k]);
        fitted[names[k]] = r.errors[k];
      }
      std::printf("  %-8s %-10s %-10s %12s %12s\n", "phi", "gammaHat", "etaHat", "ln(s/sDEM)", "ln(P/PDEM)");
      for (std::size_t k = 0; k < data.size(); ++k)
        std::printf("  %-8.4g %-10.3g %-10.3g %12.4f %12.4f\n", data[k].phi, data[k].gammaDotHat,
                    data[k].etaHat, r.residualSigma[k], r.residualP[k]);
      writeCoefficients(outFile, r.coeffs, fitted, "fitted by demShear fit to " + table);
      std::printf("%s\n%s.json\n", outFile.c_str(), outFile.c_str());
      return r.converged ? 0 : 1;
    }
    if (verify->parsed()) {
      if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
        throw ConfigError("--tolerance must be a finite number >= 0, got " + std::to_string(tolerance));
      const std::vector<FlowPoint> data = readFlowCurve(table);
      if (data.empty()) throw ConfigError(table + ": no data rows: nothing to verify");
      const suspension::NessSunCoefficients c = readCoefficients(coeffFile);
      double worst = 0.0;
      std::map<std::string, double> byRegime;
      std::printf("  %-8s %-10s %-10s %-13s %10s %10s\n", "phi", "gammaHat", "etaHat", "regime", "sigma err", "P err");
      for (const FlowPoint& p : data) {
        const auto s = suspension::evaluateNessSun(c, p.phi, p.gammaDotHat, p.etaHat);
        const double es = s.sigmaHat / p.sigma - 1.0, ep = s.PHat / p.P - 1.0;
        const double e = std::max(std::fabs(es), std::fabs(ep));
        worst = std::max(worst, e);
        double& r = byRegime[suspension::name(s.regime)];
        r = std::max(r, e);
        std::printf("  %-8.4g %-10.3g %-10.3g %-13s %+10.3f %+10.3f%s\n", p.phi, p.gammaDotHat, p.etaHat,
                    suspension::name(s.regime), es, ep, e > tolerance ? "  <- above tolerance" : "");
      }
      for (const auto& [reg, e] : byRegime) std::printf("  regime %-13s largest error %.3f\n", reg.c_str(), e);
      std::printf("demShear verify: largest error %.3f, tolerance %.3f: %s\n", worst, tolerance,
                  worst <= tolerance ? "PASS" : "FAIL");
      return worst <= tolerance ? 0 : 1;
    }
    if (curve->parsed()) {
      const std::vector<FlowPoint> data = readFlowCurve(table);
      const suspension::NessSunCoefficients c = readCoefficients(coeffFile);
      std::map<std::pair<double, double>, std::pair<double, double>> range;  // (phi, eta) -> rates
      for (const FlowPoint& p : data) {
        auto it = range.find({p.phi, p.etaHat});
        if (it == range.end()) range[{p.phi, p.etaHat}] = {p.gammaDotHat, p.gammaDotHat};
        else it->second = {std::min(it->second.first, p.gammaDotHat), std::max(it->second.second, p.gammaDotHat)};
      }
      // Blocks separated by blank lines, each opened by a comment naming it
      // (plots find a block by its comment): "# flow phi=X etaHat=Y", one
      // per (phi, etaHat) of the table, the flow curve over its rates
      // (Figs. 2a, 2b, 3a); "# muK", mu(K) alone (Fig. 8); "# phi
      // gammaDotHat=X etaHat=Y", one per rate of the table, the law across
      // phiC at that rate (Fig. 7 and eta_s against phi)
      std::printf("phi,gammaDotHat,sigmaXYHat,PHat,etaHat,St,etaS,fluidShare,mu,K,absPhiMinusPhiC\n");
      auto row = [&](double phi, double g, double eta) {
        const auto s = suspension::evaluateNessSun(c, phi, g, eta);
        std::printf("%g,%.6g,%.6g,%.6g,%g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", phi, g, s.sigmaHat, s.PHat, eta,
                    s.St, eta > 0 ? s.sigmaHat / (eta * g) : 0.0, s.fluidFraction(), s.mu, s.K,
                    std::fabs(phi - c.phiC));
      };
      std::set<std::pair<double, double>> rates;  // (gammaDotHat, etaHat)
      for (const FlowPoint& p : data) rates.insert({p.gammaDotHat, p.etaHat});
      for (const auto& [key, r] : range) {
        const double lo = r.first / 3.0, hi = r.second * 3.0;
        std::printf("# flow phi=%g etaHat=%g\n", key.first, key.second);
        for (int k = 0; k <= 60; ++k) row(key.first, lo * std::pow(hi / lo, k / 60.0), key.second);
        std::printf("\n");
      }
      std::printf("# muK\n");
      for (int k = 0; k <= 60; ++k) {  // mu(K) alone: K from 1e-4 to 10
        const double K = 1e-4 * std::pow(1e5, k / 60.0);
        std::printf(",,,,,,,,%.6g,%.6g,\n", suspension::stressRatio(c.stressRatio, K).mu, K);
      }
      for (const auto& [g, eta] : rates) {  // across phiC at each rate
        std::printf("\n# phi gammaDotHat=%g etaHat=%g\n", g, eta);
        for (int k = 0; k <= 120; ++k) {
          const double phi = c.phiC - 0.15 + 0.25 * k / 120.0;
          if (std::fabs(phi - c.phiC) > 1e-4) row(phi, g, eta);
        }
      }
      return 0;
    }
    if (micro->parsed()) {
      microstructureTable(microRuns, microCsv);
      if (!microCsv.empty()) std::printf("%s\n", microCsv.c_str());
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
      // Each case is timed `repeats` times, the 1- and 2-thread runs in turn, and
      // the fastest run of each case is reported: on a shared machine other
      // work only ever slows a run down, so the fastest is the closest to
      // what the code costs.
      RunConfig expl = c;
      expl.normalLubrication = "explicit";
      RunConfig dry = c;
      dry.lubrication = false;
      BenchResult lub1{0, 0, 0}, lub2{0, 0, 0}, exp1{0, 0, 0}, dry1{0, 0, 0};
      auto keepFastest = [](BenchResult& best, const BenchResult& r) {
        if (r.particleSteps > best.particleSteps) best = r;
      };
      std::vector<double> ratios;
      std::vector<std::pair<double, double>> pairs;
      std::vector<double> synced, roundTrips;
      double grain = 0.0;  // one-thread work between synchronisations of a step [s]
      for (int r = 0; r < benchRepeats; ++r) {
        const BenchResult one = benchmark(c, benchSteps, 1);
        keepFastest(lub1, one);
        if (maxThreads >= 2) {
          const BenchResult two = benchmark(c, benchSteps, 2);
          keepFastest(lub2, two);
          ratios.push_back(two.particleSteps / one.particleSteps);
          pairs.push_back(sideBySide(c, benchSteps));
          grain = double(benchN) / one.particleSteps / kSyncsPerStep;
          synced.push_back(synchronisedScaling(grain));
          roundTrips.push_back(cacheLineRoundTrip());
        }
        keepFastest(exp1, benchmark(expl, benchSteps, 1));
        keepFastest(dry1, benchmark(dry, benchSteps, 1));
      }
      std::printf("demShear bench: N = %lld, phi = 0.56, gammaDotHat = 1e-3, etaHat = 2.15e-3, mu_p = 1, %ld steps,\n"
                  "  fastest of %d runs per case\n",
                  static_cast<long long>(benchN), benchSteps, benchRepeats);
      std::printf("  %-34s %10s %18s %14s\n", "case", "dt", "particle-steps/s", "strain/hour");
      auto line = [](const char* name, const BenchResult& r, const std::string& note) {
        std::printf("  %-34s %10.3e %18.3e %14.3g  %s\n", name, r.dt, r.particleSteps, r.strainPerHour,
                    note.c_str());
      };
      char buf[96];
      line("lubricated implicit, 1 thread", lub1, "");
      if (lub2.particleSteps > 0) {
        std::snprintf(buf, sizeof buf, "(%.2fx one thread)", lub2.particleSteps / lub1.particleSteps);
        line("lubricated implicit, 2 threads", lub2, buf);
      }
      if (!ratios.empty()) {
        std::printf("  2 threads / 1 thread, run by run:");
        for (double q : ratios) std::printf(" %.2fx", q);
        std::printf("\n");
        // the host's share: two independent 1-thread runs at once
        std::printf("  two 1-thread runs side by side (the two CPUs), run by run:");
        for (const auto& [fast, slow] : pairs) std::printf(" %.2fe6+%.2fe6", fast / 1e6, slow / 1e6);
        double bestSlow = 0.0;
        for (const auto& pr : pairs) bestSlow = std::max(bestSlow, pr.second);
        std::printf("\n  a fixed 2-thread split waits for the slower CPU: at most 2 x %.3e = %.2fx the fastest 1-thread run\n",
                    bestSlow, 2.0 * bestSlow / lub1.particleSteps);
        // the host's share when the threads synchronise as often as a step does
        std::printf("  arithmetic alone on 2 threads, a barrier every %.0f us of 1-thread work (%d a step), run by run:",
                    1e6 * grain, kSyncsPerStep);
        for (double q : synced) std::printf(" %.2fx", q);
        std::printf("\n  a cache line from one CPU to the other and back, run by run:");
        for (double q : roundTrips) std::printf(" %.0f ns", 1e9 * q);
        std::printf("\n");
      }
      std::snprintf(buf, sizeof buf, "(implicit: %.2fx the strain rate of work)", lub1.strainPerHour / exp1.strainPerHour);
      line("lubricated explicit, 1 thread", exp1, buf);
      line("dry, 1 thread", dry1, "");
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
