#include "commands/Calibration.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "calibration/Fit.hpp"
#include "io/CoefficientsFile.hpp"
#include "io/Config.hpp"

namespace demShear {

CLI::App* FitCommand::add(CLI::App& app) {
  CLI::App* fit = app.add_subcommand("fit", "least-squares fit of chosen law coefficients to a flow-curve table");
  fit->add_option("--table", table, "flowcurve.csv of demShear sweep")->required()->check(CLI::ExistingFile);
  fit->add_option("--fit", fitList, "comma-separated coefficients to vary, e.g. alphaHardC,alphaHardF,phiC")->required();
  fit->add_option("--start", startFile, "coefficient file with the starting and held values (default: Table I)");
  fit->add_option("--output", outFile, "OpenFOAM coefficient file to write (and FILE.json); default nessSunCoeffs");
  fit->add_flag("--split", splitResiduals, "fit the contact and fluid parts of sigma separately (and P), not total sigma");
  return fit;
}

int FitCommand::execute() const {
  const std::vector<FlowPoint> data = readFlowCurve(table, true);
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

CLI::App* VerifyCommand::add(CLI::App& app) {
  CLI::App* verify = app.add_subcommand("verify", "compare a coefficient file with a flow-curve table; exit 1 above tolerance");
  verify->add_option("--coeffs", coeffFile, "coefficient file (demShear fit output); without it, Table I")
      ->check(CLI::ExistingFile);
  verify->add_option("--table", table, "flowcurve.csv")->required()->check(CLI::ExistingFile);
  verify->add_option("--tolerance", tolerance, "largest allowed |model/DEM - 1| of sigma and P (default 0.25)");
  return verify;
}

int VerifyCommand::execute() const {
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
    throw ConfigError("--tolerance must be a finite number >= 0, got " + std::to_string(tolerance));
  const std::vector<FlowPoint> data = readFlowCurve(table);
  std::vector<std::string> defaulted;
  const suspension::NessSunCoefficients c = coeffFile.empty() ? suspension::NessSunCoefficients{}
                                                              : readCoefficients(coeffFile, &defaulted);
  if (coeffFile.empty()) std::printf("demShear verify: Table I's coefficients (no --coeffs)\n");
  if (!defaulted.empty()) {
    std::string keys;
    for (const std::string& k : defaulted) keys += (keys.empty() ? "" : ", ") + k;
    std::printf("demShear verify: %s does not set %s: Table I's value%s\n", coeffFile.c_str(), keys.c_str(),
                defaulted.size() > 1 ? "s are used" : " is used");
  }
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

CLI::App* CurveCommand::add(CLI::App& app) {
  CLI::App* curve = app.add_subcommand("curve", "the law's flow curves at the table's (phi, etaHat), as CSV blocks for plotting");
  curve->add_option("--coeffs", coeffFile, "coefficient file; without it, Table I")->check(CLI::ExistingFile);
  curve->add_option("--table", table, "flowcurve.csv: which phi, etaHat and rate range")->required()->check(CLI::ExistingFile);
  return curve;
}

int CurveCommand::execute() const {
  const std::vector<FlowPoint> data = readFlowCurve(table);
  const suspension::NessSunCoefficients c =
      coeffFile.empty() ? suspension::NessSunCoefficients{} : readCoefficients(coeffFile);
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

}  // namespace demShear
