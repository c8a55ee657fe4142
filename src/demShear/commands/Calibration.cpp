#include "commands/Calibration.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>
#include <sstream>
#include <utility>
#include <vector>

#include "calibration/Fit.hpp"
#include "calibration/RatioFit.hpp"
#include "calibration/RheometerData.hpp"
#include "io/CoefficientsFile.hpp"
#include "io/Config.hpp"
#include "io/Files.hpp"

namespace demShear {

void DataSource::add(CLI::App* app, const char* tableHelp) {
  CLI::Option* t = app->add_option("--table", table, tableHelp)->check(CLI::ExistingFile);
  CLI::Option* d = app->add_option("--data", data,
                                   "dimensional flow curves instead (a rheometer's): CSV columns " + rheometerColumns() +
                                       "; the material as '# d 1e-4' lines or the flags below")
                       ->check(CLI::ExistingFile);
  t->excludes(d);
  app->add_option("--d", material.d, "--data: particle diameter [m]")->check(CLI::PositiveNumber);
  app->add_option("--rho", material.rho, "--data: particle and fluid density [kg/m3]")->check(CLI::PositiveNumber);
  app->add_option("--kn", material.kn, "--data: contact stiffness [N/m] (only the soft and quasistatic regimes feel it)")
      ->check(CLI::PositiveNumber);
  app->add_option("--eta-fluid", material.etaF, "--data: fluid viscosity [Pa s]")->check(CLI::PositiveNumber);
}

std::vector<FlowPoint> DataSource::read(bool onePerPoint, std::string& describe) const {
  if (table.empty() && data.empty()) throw ConfigError("give the data: --table (a demShear flow curve) or --data (dimensional)");
  if (!table.empty()) {
    describe = table;
    return readFlowCurve(table, onePerPoint);
  }
  suspension::SuspensionMaterial m;
  std::vector<FlowPoint> rows = readRheometerData(data, material, m);
  std::ostringstream s;
  s << data << " (d " << m.d << " m, rho " << m.rho << " kg/m3, kn " << m.kn << " N/m, etaFluid " << m.etaF
    << " Pa s: the case's NessSunCoeffs must give the same d, rho, kn and nuFluid " << m.etaF / m.rho << " m2/s)";
  describe = s.str();
  return rows;
}

CLI::App* FitCommand::add(CLI::App& app) {
  CLI::App* fit = app.add_subcommand("fit", "least-squares fit of chosen law coefficients to a flow-curve table");
  source.add(fit, "flowcurve.csv of demShear sweep");
  fit->add_option("--fit", fitList,
                  "comma-separated coefficients of the law to vary, e.g. alphaHardC,alphaHardF,phiC; without it the "
                  "law is held (--start's) and only the normal stress ratios are fitted");
  fit->add_option("--start", startFile, "coefficient file with the starting and held values (default: Table I)");
  fit->add_option("--output", outFile, "OpenFOAM coefficient file to write (and FILE.json); default nessSunCoeffs");
  fit->add_flag("--split", splitResiduals, "fit the contact and fluid parts of sigma separately (and P), not total sigma");
  ratiosOption = fit->add_option("--ratios", ratios,
                                 "the normal stress ratios lambda2, lambda3 of the migration: linear (a line in phi on "
                                 "each side of phiC), constant, or held (the start's); not given: linear where the "
                                 "table constrains it, else held")
                     ->check(CLI::IsMember({"linear", "constant", "held"}))
                     ->capture_default_str();
  ratioStMax = kRatioStMax;
  fit->add_option("--ratio-st-max", ratioStMax, "largest Stokes number of the points the ratios are fitted to")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  return fit;
}

RatioFitResult FitCommand::fitRatios(const std::vector<FlowPoint>& data,
                                     const suspension::NessSunCoefficients& c) const {
  RatioForm form = RatioForm::Held;
  parseRatioForm(ratios, form);
  bool hasColumns = false;
  for (const FlowPoint& p : data) hasColumns = hasColumns || std::isfinite(p.lambda2);
  if (!hasColumns && form != RatioForm::Held) {
    const std::string& table = source.table.empty() ? source.data : source.table;
    if (ratiosOption->count() > 0)
      throw ConfigError(table + " has no lambda2, lambda3 values (a table of a demShear before the normal stress "
                        "ratios, or dry runs only): --ratios " + ratios + " needs them; --ratios held keeps the "
                        "start's");
    std::printf("demShear fit: %s has no lambda2, lambda3 columns: the normal stress ratios are held\n",
                table.c_str());
    form = RatioForm::Held;
  }
  RatioFitResult f;
  try {
    f = fitNormalStressRatios(data, c.normalStress, c.phiC, form, ratioStMax);
  } catch (const std::runtime_error& e) {
    // --ratios not given: fitted where the table constrains them, else held
    if (ratiosOption->count() > 0) throw;
    std::printf("demShear fit: %s: the ratios are held\n", e.what());
    form = RatioForm::Held;
    f = fitNormalStressRatios(data, c.normalStress, c.phiC, form, ratioStMax);
  }
  const suspension::NormalStressRatios& q = f.ratios;
  std::printf("demShear fit: normal stress ratios (%s, %zu points with St <= %g): rms lambda2 %.4f, lambda3 %.4f\n",
              name(form), f.used.size(), ratioStMax, f.rms2, f.rms3);
  auto show = [&](const char* key, double v) {
    auto it = f.errors.find(key);
    if (it != f.errors.end()) std::printf("  %-18s %12.6g +- %.3g\n", key, v, it->second);
    else std::printf("  %-18s %12.6g (held)\n", key, v);
  };
  suspension::NessSunCoefficients t = c;
  t.normalStress = q;
  for (const suspension::CoefficientSpec& k : suspension::nessSunSchema())
    if (k.part == suspension::CoefficientPart::NormalStress) {
      const bool range = std::string(k.key) == "lambdaPhiMin" || std::string(k.key) == "lambdaPhiMax";
      if (range && !f.errors.empty() && k.get(t) != k.defaultValue())
        std::printf("  %-18s %12.6g (the %s phi of those points)\n", k.key, k.get(t),
                    std::string(k.key) == "lambdaPhiMin" ? "lowest" : "highest");
      else
        show(k.key, k.get(t));
    }
  const std::string rel = suspension::coefficientRelations(t);
  if (!rel.empty()) throw ConfigError("demShear fit: the fitted ratios: " + rel);
  return f;
}

FitResult FitCommand::fitTheLaw(const std::vector<FlowPoint>& data, const suspension::NessSunCoefficients& start,
                                const std::vector<std::string>& names) const {
  if (names.empty()) {
    std::printf("demShear fit: no --fit: the law's coefficients are held (%s)\n",
                startFile.empty() ? "Table I" : startFile.c_str());
    FitResult held;
    held.coeffs = start;
    held.converged = true;
    return held;
  }
  const FitResult r = fitLaw(data, start, names, 200, splitResiduals ? Residuals::Split : Residuals::Total);
  std::printf("demShear fit: %zu points, %zu coefficients, %d iterations, %s, rms log residual %.4f\n",
              data.size(), names.size(), r.iterations, r.converged ? "converged" : "NOT converged", r.rms);
  for (std::size_t k = 0; k < names.size(); ++k)
    std::printf("  %-12s %12.6g +- %.3g\n", names[k].c_str(), r.values[k], r.errors[k]);
  std::printf("  %-8s %-10s %-10s %12s %12s\n", "phi", "gammaHat", "etaHat", "ln(s/sDEM)", "ln(P/PDEM)");
  for (std::size_t k = 0; k < data.size(); ++k)
    std::printf("  %-8.4g %-10.3g %-10.3g %12.4f %12.4f\n", data[k].phi, data[k].gammaDotHat,
                data[k].etaHat, r.residualSigma[k], r.residualP[k]);
  return r;
}

int FitCommand::execute() const {
  std::string described;
  const std::vector<FlowPoint> data = source.read(true, described);
  std::vector<std::string> names;
  std::stringstream ss(fitList);
  for (std::string n; std::getline(ss, n, ',');)
    if (!n.empty()) names.push_back(n);
  if (names.empty() && ratios == name(RatioForm::Held))
    throw ConfigError("nothing to fit: give --fit (the law's coefficients) or --ratios linear or constant");
  suspension::NessSunCoefficients start = coefficientsOrTableI(startFile);
  for (const auto& n : names) coefficientRef(start, n);  // unknown names stop here
  const FitResult r = fitTheLaw(data, start, names);
  const RatioFitResult ratioFit = fitRatios(data, r.coeffs);

  suspension::NessSunCoefficients out = r.coeffs;
  out.normalStress = ratioFit.ratios;
  std::map<std::string, double> fitted = ratioFit.errors;
  for (std::size_t k = 0; k < names.size(); ++k) fitted[names[k]] = r.errors[k];
  std::map<std::string, std::string> notes;
  const suspension::NormalStressRatios none;
  if (out.normalStress.lambdaPhiMin != none.lambdaPhiMin && !ratioFit.errors.empty())
    notes["lambdaPhiMin"] = "the lowest phi of the ratios' points (held below it)";
  if (out.normalStress.lambdaPhiMax != none.lambdaPhiMax && !ratioFit.errors.empty())
    notes["lambdaPhiMax"] = "the highest phi of the ratios' points (held above it)";
  writeCoefficients(outFile, out, fitted, "fitted by demShear fit to " + described, notes);
  std::printf("%s\n%s.json\n", outFile.c_str(), outFile.c_str());
  return r.converged ? 0 : 1;
}

CLI::App* VerifyCommand::add(CLI::App& app) {
  CLI::App* verify = app.add_subcommand("verify", "compare a coefficient file with a flow-curve table; exit 1 above tolerance");
  verify->add_option("--coeffs", coeffFile, "coefficient file (demShear fit output); without it, Table I")
      ->check(CLI::ExistingFile);
  source.add(verify, "flowcurve.csv");
  verify->add_option("--tolerance", tolerance,
                     "largest allowed |model/DEM - 1| of sigma and P, and of the ratios lambda2, lambda3")
      ->capture_default_str();
  ratioStMax = kRatioStMax;
  verify->add_option("--ratio-st-max", ratioStMax, "largest Stokes number of the points whose ratios are checked")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  verify->add_option("--csv", csv, std::string("also write the comparison, a row per point: ") + kVerifyColumns);
  return verify;
}

int VerifyCommand::execute() const {
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
    throw ConfigError("--tolerance must be a finite number >= 0, got " + std::to_string(tolerance));
  std::string described;
  const std::vector<FlowPoint> data = source.read(false, described);
  std::vector<std::string> defaulted;
  const suspension::NessSunCoefficients c = coefficientsOrTableI(coeffFile, &defaulted);
  if (coeffFile.empty()) std::printf("demShear verify: Table I's coefficients (no --coeffs)\n");
  if (!defaulted.empty()) {
    std::string keys;
    for (const std::string& k : defaulted) keys += (keys.empty() ? "" : ", ") + k;
    std::printf("demShear verify: %s does not set %s: Table I's value%s\n", coeffFile.c_str(), keys.c_str(),
                defaulted.size() > 1 ? "s are used" : " is used");
  }
  double worst = 0.0;
  std::map<std::string, double> byRegime;
  std::ostringstream rows;
  rows.precision(10);
  rows << kVerifyColumns << "\n";
  std::printf("  %-8s %-10s %-10s %-13s %10s %10s\n", "phi", "gammaHat", "etaHat", "regime", "sigma err", "P err");
  for (const FlowPoint& p : data) {
    const auto s = suspension::evaluateNessSun(c, p.phi, p.gammaDotHat, p.etaHat);
    const double es = s.sigmaHat / p.sigma - 1.0, ep = s.PHat / p.P - 1.0;
    rows << p.phi << "," << p.gammaDotHat << "," << p.etaHat << "," << suspension::name(s.regime) << ","
         << s.sigmaHat << "," << s.PHat << "," << es << "," << ep << "\n";
    const double e = std::isnan(ep) ? std::fabs(es) : std::max(std::fabs(es), std::fabs(ep));  // no P: sigma
    worst = std::max(worst, e);
    double& r = byRegime[suspension::name(s.regime)];
    r = std::max(r, e);
    std::printf("  %-8.4g %-10.3g %-10.3g %-13s %+10.3f %+10.3f%s\n", p.phi, p.gammaDotHat, p.etaHat,
                suspension::name(s.regime), es, ep, e > tolerance ? "  <- above tolerance" : "");
  }
  for (const auto& [reg, e] : byRegime) std::printf("  regime %-13s largest error %.3f\n", reg.c_str(), e);
  if (!csv.empty()) writeAtomically(csv, [&](std::ostream& o) { o << rows.str(); });
  worst = std::max(worst, verifyRatios(data, c));
  std::printf("demShear verify: largest error %.3f, tolerance %.3f: %s\n", worst, tolerance,
              worst <= tolerance ? "PASS" : "FAIL");
  return worst <= tolerance ? 0 : 1;
}

double VerifyCommand::verifyRatios(const std::vector<FlowPoint>& data, const suspension::NessSunCoefficients& c) const {
  const std::vector<std::size_t> used = rateIndependentPoints(data, ratioStMax);
  if (used.empty()) {
    std::printf("demShear verify: no point with lambda2, lambda3 and St <= %g: the normal stress ratios are not "
                "checked\n", ratioStMax);
    return 0.0;
  }
  double worst = 0.0;
  std::printf("  %-8s %-10s %-10s %10s %10s %10s %10s\n", "phi", "gammaHat", "etaHat", "lambda2", "err", "lambda3",
              "err");
  for (std::size_t k : used) {
    const FlowPoint& p = data[k];
    const suspension::RatiosAt a = suspension::normalStressRatios(c.normalStress, c.phiC, p.phi);
    const double e2 = a.lambda2 / p.lambda2 - 1.0, e3 = a.lambda3 / p.lambda3 - 1.0;
    const double e = std::max(std::fabs(e2), std::fabs(e3));
    worst = std::max(worst, e);
    std::printf("  %-8.4g %-10.3g %-10.3g %10.4f %+10.3f %10.4f %+10.3f%s\n", p.phi, p.gammaDotHat, p.etaHat,
                p.lambda2, e2, p.lambda3, e3, e > tolerance ? "  <- above tolerance" : "");
  }
  std::printf("  normal stress ratios (%zu points, St <= %g) largest error %.3f\n", used.size(), ratioStMax, worst);
  return worst;
}

CLI::App* CoeffsCommand::add(CLI::App& app) {
  CLI::App* c = app.add_subcommand("coeffs", "every coefficient of a coefficients file, with Table I's where it sets none");
  c->add_option("--coeffs", coeffFile, "coefficient file (demShear fit output); without it, Table I")
      ->check(CLI::ExistingFile);
  c->add_option("--get", keys, "comma-separated keys: print only their values, one per line");
  return c;
}

int CoeffsCommand::execute() const {
  std::vector<std::string> defaulted;
  const suspension::NessSunCoefficients c = coefficientsOrTableI(coeffFile, &defaulted);
  if (!keys.empty()) {
    std::stringstream ss(keys);
    for (std::string k; std::getline(ss, k, ',');) {
      if (k.empty()) continue;
      if (k == "stressRatioLaw") {
        std::printf("%s\n", suspension::name(c.stressRatio.law));
        continue;
      }
      suspension::NessSunCoefficients copy = c;  // coefficientRef names an unknown key
      std::printf("%.15g\n", coefficientRef(copy, k));
    }
    return 0;
  }
  const std::set<std::string> isDefault(defaulted.begin(), defaulted.end());
  for (const suspension::CoefficientSpec& k : suspension::nessSunSchema())
    std::printf("%-18s %-16.15g %s\n", k.key, k.get(c),
                coeffFile.empty() || isDefault.count(k.key) ? "(Table I)" : coeffFile.c_str());
  std::printf("%-18s %-16s\n", "stressRatioLaw", suspension::name(c.stressRatio.law));
  return 0;
}

CLI::App* CurveCommand::add(CLI::App& app) {
  CLI::App* curve = app.add_subcommand("curve", "the law's flow curves at the table's (phi, etaHat), as CSV blocks for plotting");
  curve->add_option("--coeffs", coeffFile, "coefficient file; without it, Table I")->check(CLI::ExistingFile);
  curve->add_option("--table", table, "flowcurve.csv: which phi, etaHat and rate range")->required()->check(CLI::ExistingFile);
  return curve;
}

int CurveCommand::execute() const {
  const std::vector<FlowPoint> data = readFlowCurve(table);
  const suspension::NessSunCoefficients c = coefficientsOrTableI(coeffFile);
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
  // phiC at that rate (Fig. 7 and eta_s against phi); "# ratios", the
  // normal stress ratios lambda2, lambda3 over phi 0.40-0.70. Every row
  // with a phi has the ratios at that phi.
  std::printf("phi,gammaDotHat,sigmaXYHat,PHat,etaHat,St,etaS,fluidShare,mu,K,absPhiMinusPhiC,lambda2,lambda3\n");
  auto ratios = [&](double phi) { return suspension::normalStressRatios(c.normalStress, c.phiC, phi); };
  auto row = [&](double phi, double g, double eta) {
    const auto s = suspension::evaluateNessSun(c, phi, g, eta);
    const suspension::RatiosAt r = ratios(phi);
    std::printf("%g,%.6g,%.6g,%.6g,%g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", phi, g, s.sigmaHat, s.PHat, eta,
                s.St, eta > 0 ? s.sigmaHat / (eta * g) : 0.0, s.fluidFraction(), s.mu, s.K,
                std::fabs(phi - c.phiC), r.lambda2, r.lambda3);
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
    std::printf(",,,,,,,,%.6g,%.6g,,,\n", suspension::stressRatio(c.stressRatio, K).mu, K);
  }
  for (const auto& [g, eta] : rates) {  // across phiC at each rate
    std::printf("\n# phi gammaDotHat=%g etaHat=%g\n", g, eta);
    for (int k = 0; k <= 120; ++k) {
      const double phi = c.phiC - 0.15 + 0.25 * k / 120.0;
      if (std::fabs(phi - c.phiC) > 1e-4) row(phi, g, eta);
    }
  }
  std::printf("\n# ratios\n");
  for (int k = 0; k <= 120; ++k) {
    const double phi = 0.40 + 0.30 * k / 120.0;
    const suspension::RatiosAt r = ratios(phi);
    std::printf("%g,,,,,,,,,,%.6g,%.6g,%.6g\n", phi, std::fabs(phi - c.phiC), r.lambda2, r.lambda3);
  }
  return 0;
}

}  // namespace demShear
