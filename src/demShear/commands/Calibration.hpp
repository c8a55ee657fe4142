// demShear's calibration subcommands, on a flow-curve table (io/FlowCurveTable.hpp):
// `fit` (least-squares fit of chosen law coefficients, written as an
// OpenFOAM coefficient file), `verify` (a coefficient file against the
// table, exit 1 above tolerance) and `curve` (the law's curves at the
// table's state points, for plots).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace demShear {

struct FitCommand {
  std::string table, startFile, outFile = "nessSunCoeffs", fitList;
  bool splitResiduals = false;

  CLI::App* add(CLI::App& app);
  int execute() const;
};

struct VerifyCommand {
  std::string coeffFile, table;
  double tolerance = 0.25;

  CLI::App* add(CLI::App& app);
  int execute() const;
};

struct CurveCommand {
  std::string coeffFile, table;

  CLI::App* add(CLI::App& app);
  int execute() const;
};

}  // namespace demShear
