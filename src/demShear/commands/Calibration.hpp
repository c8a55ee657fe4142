// demShear's calibration subcommands, on a flow-curve table (io/FlowCurveTable.hpp):
// `fit` (least-squares fit of chosen law coefficients and of the normal
// stress ratios, written as an OpenFOAM coefficient file), `verify` (a
// coefficient file against the table, sigma, P and the ratios, exit 1 above
// tolerance) and `curve` (the law's curves at the
// table's state points, for plots).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "calibration/RatioFit.hpp"
#include "calibration/RheometerData.hpp"

namespace demShear {

/// The data of fit and verify: a DEM flow-curve table (--table) or
/// dimensional rheometer data with its material (--data, RheometerData.hpp)
struct DataSource {
  std::string table, data;
  DataMaterial material;
  void add(CLI::App* app, const char* tableHelp);
  /// the rows, and for --data the material they were made dimensionless with
  std::vector<FlowPoint> read(bool onePerPoint, std::string& describe) const;
};

struct FitCommand {
  DataSource source;
  std::string startFile, outFile = "nessSunCoeffs", fitList;
  bool splitResiduals = false;
  std::string ratios = "linear";  ///< RatioForm of the normal stress ratios
  double ratioStMax;
  CLI::Option* ratiosOption = nullptr;  ///< given on the command line?

  CLI::App* add(CLI::App& app);
  int execute() const;
  /// the law's coefficients fitted (--fit) or held (none named), printed
  FitResult fitTheLaw(const std::vector<FlowPoint>& data, const suspension::NessSunCoefficients& start,
                      const std::vector<std::string>& names) const;
  /// the ratios fitted (or held) as --ratios says, printed
  RatioFitResult fitRatios(const std::vector<FlowPoint>& data, const suspension::NessSunCoefficients& c) const;
};

/// The columns of verify --csv: the point, the law's regime and its
/// dimensionless sigma and P there, and model/data - 1 of each
inline constexpr const char* kVerifyColumns = "phi,gammaDotHat,etaHat,regime,sigmaHat_law,PHat_law,sigma_err,P_err";

struct VerifyCommand {
  DataSource source;
  std::string coeffFile, csv;
  double tolerance = 0.25;
  double ratioStMax;

  CLI::App* add(CLI::App& app);
  int execute() const;
  /// the ratios' table against the file's, printed; the largest relative error
  double verifyRatios(const std::vector<FlowPoint>& data, const suspension::NessSunCoefficients& c) const;
};

/// `coeffs`: what a coefficients file sets, every coefficient with its
/// value (the file's, or Table I's where it leaves one out) and where it
/// came from; --get KEY[,KEY...] prints only those values, one per line
/// (for scripts: the file read by the one strict reader)
struct CoeffsCommand {
  std::string coeffFile, keys;

  CLI::App* add(CLI::App& app);
  int execute() const;
};

struct CurveCommand {
  std::string coeffFile, table;

  CLI::App* add(CLI::App& app);
  int execute() const;
};

}  // namespace demShear
