// demShear: lubrication-contact DEM of a dense suspension in simple shear
// (Ness & Sun, Sections II and IV).
//
//   demShear run [--config FILE] [--phi X] [--gamma-dot-hat X] [--eta-hat X]
//                [--particles N] [--strain X] [--seed N] [--threads N]
//                [--friction X] [--no-lubrication] [--output DIR] [--restart FILE]
//   demShear bench [--steps N] [--particles N] [--repeats N]   (commands/Bench.cpp)
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <utility>
#include <vector>

#include "Ranks.hpp"
#include "Simulation.hpp"
#include "Sweep.hpp"
#include "analysis/Fit.hpp"
#include "commands/Bench.hpp"
#include "commands/Microstructure.hpp"
#include "io/CoefficientsFile.hpp"

#include <map>
#include <set>
#include <sstream>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace demShear;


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
        if (const std::int64_t* twice = repeatedValue(seedList))
          throw ConfigError("--seeds: " + std::to_string(*twice) + " is listed twice");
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
      return benchCommand(benchSteps, benchN, benchRepeats);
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
