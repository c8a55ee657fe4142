#include "Microstructure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "NessSunLaw.hpp"
#include "io/Files.hpp"
#include "physics/ForceField.hpp"  // radialName

namespace demShear {

namespace fs = std::filesystem;

namespace {

nlohmann::json readSummary(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the file");
  try {
    nlohmann::json j = nlohmann::json::parse(in);
    if (!j.contains("radial") || !j.contains("correlation"))
      throw std::runtime_error("no \"radial\" or \"correlation\" entry (a run of a demShear before Section IV's data)");
    return j;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not a demShear summary: " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

double num(const nlohmann::json& v) { return v.is_number() ? v.get<double>() : std::nan(""); }

}  // namespace

std::size_t microstructureTable(const std::vector<std::string>& runs, const std::string& csv) {
  std::vector<std::pair<std::string, nlohmann::json>> all;
  for (const std::string& r : runs) {
    if (fs::is_regular_file(r)) {
      all.emplace_back(r, readSummary(r));
    } else if (fs::exists(r + "/summary.json")) {
      all.emplace_back(r, readSummary(r + "/summary.json"));
    } else if (fs::is_directory(r + "/points")) {
      std::vector<std::string> points;
      for (const auto& e : fs::directory_iterator(r + "/points"))
        if (fs::exists(e.path() / "summary.json")) points.push_back(e.path().string());
      std::sort(points.begin(), points.end());
      if (points.empty()) throw std::runtime_error(r + "/points: no finished point (summary.json)");
      for (const auto& p : points) all.emplace_back(p, readSummary(p + "/summary.json"));
    } else {
      throw std::runtime_error(r + ": neither a run folder (summary.json) nor a sweep folder (points/)");
    }
  }
  const suspension::NessSunCoefficients tableI;
  const char* networks[] = {"contact", "lubrication"};
  // the printed table: per run, the pair-direction reading of both networks,
  // the lubrication's other two readings' axes, fabric and xi
  std::printf("%-6s %-8s %-8s %-8s %-12s | %-21s %-21s | %-13s %-13s %-13s | %-15s %-15s | %s\n", "phi", "gHat",
              "etaHat", "St", "law regime", "contact rel, axis", "lub rel, axis", "lub/contact", "lub byForce",
              "lub signedN", "A12 contact", "A12 lub", "xi (windows) / half box | rattlers: share, of |v|^2, xi without");
  auto pm = [](double v, double e, int prec) {
    char b[48];
    if (std::isfinite(e)) std::snprintf(b, sizeof b, "%.*f+-%.*f", prec, v, prec, e);
    else std::snprintf(b, sizeof b, "%.*f", prec, v);
    return std::string(b);
  };
  for (const auto& [name, j] : all) {
    const double phi = num(j["phi"]), g = num(j["gammaDotHat"]), eta = num(j["etaHat"]);
    const auto law = suspension::evaluateNessSun(tableI, phi, g, eta);
    const auto& rad = j["radial"];
    auto relAxis = [&](const char* net, const char* reading) {
      const auto& h = rad[net][reading];
      return pm(num(h["relative"]), num(h["relativeError"]), 2) + " " + pm(num(h["axisDeg"]), num(h["axisErrorDeg"]), 0);
    };
    const double ratio = num(rad["lubrication"]["byPair"]["mean"]) / num(rad["contact"]["byPair"]["mean"]);
    const auto& c = j["correlation"];
    std::printf("%-6.3g %-8.2g %-8.3g %-8.3g %-12s | %-21s %-21s | %-13.3g %-13s %-13s | %-15s %-15s | %s (%s) / %.2f | %.3f %.3f %s\n", phi,
                g, eta, num(j["St"]), suspension::name(law.regime), relAxis("contact", "byPair").c_str(),
                relAxis("lubrication", "byPair").c_str(), ratio,
                pm(num(rad["lubrication"]["byForce"]["axisDeg"]), num(rad["lubrication"]["byForce"]["axisErrorDeg"]), 0).c_str(),
                pm(num(rad["lubrication"]["signedNormal"]["axisDeg"]), num(rad["lubrication"]["signedNormal"]["axisErrorDeg"]), 0).c_str(),
                pm(num(j["fabricA12"]["contact"]["mean"]), num(j["fabricA12"]["contact"]["error"]), 3).c_str(),
                pm(num(j["fabricA12"]["lubrication"]["mean"]), num(j["fabricA12"]["lubrication"]["error"]), 3).c_str(),
                pm(num(c["xi"]), num(c["xiFitError"]), 2).c_str(),
                pm(num(c["xiOfWindows"]), num(c["xiOfWindowsError"]), 2).c_str(), num(c["halfBox"]),
                num(c.value("rattlerFraction", nlohmann::json())), num(c.value("rattlerShareOfVelocityVariance", nlohmann::json())),
                pm(num(c.value("xiWithoutRattlers", nlohmann::json())), num(c.value("xiWithoutRattlersFitError", nlohmann::json())), 2).c_str());
  }
  if (csv.empty()) return all.size();
  writeAtomically(csv, [&](std::ostream& o) {
    o.precision(8);
    o << "run,phi,gammaDotHat,etaHat,St,particles,seed,tangentialLubrication,lubricationTorque,lawRegime";
    const char* quantities[] = {"mean", "meanError", "relative", "relativeError", "axisDeg", "axisErrorDeg"};
    for (const char* net : networks)
      for (int d = 0; d < kRadialDefinitions; ++d)
        for (const char* q : quantities) o << "," << net << "_" << radialName(d) << "_" << q;
    for (const char* q : quantities) o << ",relativeVelocity_" << q;
    o << ",A12_contact,A12_contact_err,A12_lubrication,A12_lubrication_err,xi,xiFitError,xiOfWindows,"
         "xiOfWindowsError,windows,halfBox,rattlerFraction,rattlerShareOfVelocityVariance,xiWithoutRattlers,"
         "xiWithoutRattlersFitError\n";
    for (const auto& [name, j] : all) {
      const double phi = num(j["phi"]), g = num(j["gammaDotHat"]), eta = num(j["etaHat"]);
      const auto law = suspension::evaluateNessSun(tableI, phi, g, eta);
      o << name << "," << phi << "," << g << "," << eta << "," << num(j["St"]) << "," << num(j["particles"]) << ","
        << num(j["seed"]) << "," << j.value("tangentialLubrication", std::string("surface")) << ","
        << (j.value("lubricationTorque", true) ? "true" : "false") << "," << suspension::name(law.regime);
      for (const char* net : networks)
        for (int d = 0; d < kRadialDefinitions; ++d)
          for (const char* q : quantities) o << "," << num(j["radial"][net][radialName(d)][q]);
      for (const char* q : quantities) o << "," << num(j["radial"]["relativeVelocity"][q]);
      const auto& c = j["correlation"];
      o << "," << num(j["fabricA12"]["contact"]["mean"]) << "," << num(j["fabricA12"]["contact"]["error"]) << ","
        << num(j["fabricA12"]["lubrication"]["mean"]) << "," << num(j["fabricA12"]["lubrication"]["error"]) << ","
        << num(c["xi"]) << "," << num(c["xiFitError"]) << "," << num(c["xiOfWindows"]) << ","
        << num(c["xiOfWindowsError"]) << "," << num(c["windows"]) << "," << num(c["halfBox"]);
      for (const char* k : {"rattlerFraction", "rattlerShareOfVelocityVariance", "xiWithoutRattlers", "xiWithoutRattlersFitError"})
        o << "," << num(c.value(k, nlohmann::json()));  // NaN for runs before these entries
      o << "\n";
    }
  });
  return all.size();
}

}  // namespace demShear
