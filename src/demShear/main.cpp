// demShear: lubrication-contact DEM of a dense suspension in simple shear
// (Ness & Sun, Sections II and IV). The subcommands live in commands/: run
// and sweep (Run.cpp), fit, verify and curve (Calibration.cpp), bench
// (Bench.cpp), microstructure (Microstructure.cpp); main wires them up.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "Ranks.hpp"
#include "commands/Bench.hpp"
#include "commands/Calibration.hpp"
#include "commands/Microstructure.hpp"
#include "commands/Run.hpp"

using namespace demShear;

int main(int argc, char** argv) {
  Ranks ranks(argc, argv);  // MPI only under mpirun (for sweep)
  CLI::App app{
      "demShear: lubrication-contact DEM of dense non-Brownian suspensions in simple shear\n"
      "(Ness & Sun). Reduced units: small-particle diameter d, density rho and contact\n"
      "stiffness kn are 1."};
  app.require_subcommand(1);

  RunCommand runCmd;
  CLI::App* run = runCmd.add(app);

  long benchSteps = 2000;
  std::int64_t benchN = 2000;
  int benchRepeats = 5;
  CLI::App* bench = app.add_subcommand(
      "bench", "particle-steps per second at demShear run's default state point (phi, rates, friction), N particles");
  bench->add_option("--steps", benchSteps, "timed steps per case")->capture_default_str();
  bench->add_option("--particles", benchN, "particles")->capture_default_str();
  bench->add_option("--repeats", benchRepeats, "runs per case, the fastest reported")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();

  SweepCommand sweepCmd;
  CLI::App* sweep = sweepCmd.add(app);
  FitCommand fitCmd;
  CLI::App* fit = fitCmd.add(app);
  VerifyCommand verifyCmd;
  CLI::App* verify = verifyCmd.add(app);
  CurveCommand curveCmd;
  CLI::App* curve = curveCmd.add(app);
  CoeffsCommand coeffsCmd;
  CLI::App* coeffs = coeffsCmd.add(app);

  std::vector<std::string> microRuns;
  std::string microCsv;
  CLI::App* micro = app.add_subcommand(
      "microstructure", "Section IV's table from finished runs: second harmonics of Fig. 4's distributions, fabric, xi");
  micro->add_option("runs", microRuns, "run folders (summary.json) or sweep folders (points/*/summary.json)")
      ->required();
  micro->add_option("--output", microCsv, "CSV with one row per run (columns by name, for plots)");

  CLI11_PARSE(app, argc, argv);

  try {
    if (run->parsed()) return runCmd.execute();
    if (sweep->parsed()) return sweepCmd.execute();
    if (fit->parsed()) return fitCmd.execute();
    if (verify->parsed()) return verifyCmd.execute();
    if (curve->parsed()) return curveCmd.execute();
    if (coeffs->parsed()) return coeffsCmd.execute();
    if (micro->parsed()) {
      microstructureTable(microRuns, microCsv);
      if (!microCsv.empty()) std::printf("%s\n", microCsv.c_str());
      return 0;
    }
    if (bench->parsed()) return benchCommand(benchSteps, benchN, benchRepeats);
  } catch (const std::exception& e) {  // ConfigError included
    std::fprintf(stderr, "demShear: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
