// A run's results: timeseries.csv, summary.json, correlation.csv,
// radial.csv and the snapshots (Simulation's output; the checkpoint is in
// io/Checkpoint.cpp). Every file is written whole or not at all
// (writeAtomically).
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "Simulation.hpp"
#include "analysis/BlockAverage.hpp"
#include "analysis/Correlation.hpp"
#include "analysis/Microstructure.hpp"
#include "io/Files.hpp"

namespace demShear {

namespace fs = std::filesystem;

namespace {

// Shear components of a stress: with non-central forces (the contact
// spring, the tangential lubrication) the pair virial is not symmetric
// sample by sample, and without the lubrication torque not even on
// average. -(1/V) sum r_x F_y is the stress on planes normal to x (what
// LAMMPS's pxy reports), -(1/V) sum r_y F_x the one on planes normal to y
// (a rheometer's wall, and the one that does the work of the shear);
// sigmaXYHat is their mean, the symmetric part.
double rxFy(const Mat3& m) { return m(0, 1); }
double ryFx(const Mat3& m) { return m(1, 0); }
double sym(const Mat3& m) { return 0.5 * (m(0, 1) + m(1, 0)); }

/// a number, or null where it was not measured (NaN, infinite)
nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }
nlohmann::json me(const MeanError& m) { return nlohmann::json{{"mean", m.mean}, {"error", num(m.error)}}; }

/// The block average of f over the steady samples
template <class F>
MeanError series(const SteadySamples& steady, F f) {
  std::vector<double> v;
  for (const Sample* s : steady) v.push_back(f(*s));
  return blockAverage(v);
}

/// A component of the stress by contribution, and (totalMean) its mean total
template <class C>
nlohmann::json byPart(const SteadySamples& steady, C component, double* totalMean = nullptr) {
  const MeanError t = series(steady, [&](const Sample& s) { return component(s.stress.total()); });
  if (totalMean) *totalMean = t.mean;
  return nlohmann::json{{"total", me(t)},
                        {"contact", me(series(steady, [&](const Sample& s) { return component(s.stress.contact); }))},
                        {"fluid", me(series(steady, [&](const Sample& s) { return component(s.stress.fluid); }))},
                        {"kinetic", me(series(steady, [&](const Sample& s) { return component(s.stress.kinetic); }))}};
}

/// Section IV: the second harmonic of an angular distribution
template <class Bins>
nlohmann::json harmonicJson(const SteadySamples& steady, Bins bins) {
  std::vector<Fourier2> f;
  for (const Sample* s : steady) f.push_back(secondHarmonic(bins(*s), kAngleBins));
  const Harmonic h = harmonicOf(f);
  return nlohmann::json{{"mean", num(h.mean.mean)},       {"meanError", num(h.mean.error)},
                        {"amplitude", num(h.amplitude)},  {"amplitudeError", num(h.amplitudeError)},
                        {"relative", num(h.relative)},    {"relativeError", num(h.relativeError)},
                        {"axisDeg", num(h.axisDeg)},      {"axisErrorDeg", num(h.axisErrorDeg)}};
}

}  // namespace

void Simulation::writeSnapshot(const std::string& path) const {
  // extended XYZ: OVITO and ParaView read it
  writeAtomically(path, [&](std::ostream& o) {
    o << p_.size() << "\n";
    o.precision(10);
    o << "Lattice=\"" << box_.L.x() << " 0 0 0 " << box_.L.y() << " 0 0 0 " << box_.L.z()
      << "\" Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1 Time=" << step_ * integ_.dt
      << " strain=" << box_.strain << " offset=" << box_.offset() << "\n";
    for (std::size_t i = 0; i < p_.size(); ++i)
      o << (p_.radius[i] > 0.5 + 1e-9 ? "L " : "S ") << p_.x[i] << " " << p_.y[i] << " " << p_.z[i]
        << " " << p_.vx[i] << " " << p_.vy[i] << " " << p_.vz[i] << " " << p_.radius[i] << "\n";
  });
}

void Simulation::writeResults() const {
  fs::create_directories(cfg_.output);
  writeTimeseries();
  // steady state: samples past the transient
  SteadySamples steady;
  for (const Sample& s : samples_)
    if (s.strain >= cfg_.transientStrain) steady.push_back(&s);
  nlohmann::json j = runDescription();
  j["steadySamples"] = steady.size();
  addStressSummary(j, steady);
  addCorrelationSummary(j);
  addRadialSummary(j, steady);
  writeAtomically(cfg_.output + "/summary.json", [&](std::ostream& o) { o << j.dump(2) << "\n"; });
  writeRadialCsv(steady);
  writeSnapshot(cfg_.output + "/final.xyz");
}

double Simulation::powerIn(const Sample& s) const { return cfg_.gammaDotHat * ryFx(s.stress.total()); }

void Simulation::writeTimeseries() const {
  writeAtomically(cfg_.output + "/timeseries.csv", [&](std::ostream& o) {
    o.precision(10);
    o << "strain,sigmaXY,sigmaXY_contact,sigmaXY_fluid,sigmaXY_kinetic,P,P_contact,P_fluid,"
         "P_kinetic,N1,N2,A12_contact,A12_lubrication,contacts,lubricated,sigmaXY_rxFy,sigmaXY_ryFx,"
         "spinZ,powerIn,dissipation_lubrication,dissipation_friction\n";
    for (const Sample& s : samples_) {
      const Mat3 t = s.stress.total();
      o << s.strain << "," << sym(t) << "," << sym(s.stress.contact) << "," << sym(s.stress.fluid)
        << "," << sym(s.stress.kinetic) << "," << StressSample::pressure(t) << ","
        << StressSample::pressure(s.stress.contact) << "," << StressSample::pressure(s.stress.fluid)
        << "," << StressSample::pressure(s.stress.kinetic) << "," << t(0, 0) - t(1, 1) << ","
        << t(1, 1) - t(2, 2) << "," << s.fabricContact(0, 1) << "," << s.fabricLub(0, 1) << ","
        << s.contacts << "," << s.lubricated << "," << rxFy(t) << "," << ryFx(t) << "," << s.spinZ << ","
        << powerIn(s) << "," << s.dissipationLubrication << "," << s.dissipationFriction << "\n";
    }
  });
}

nlohmann::json Simulation::runDescription() const {
  const double g = cfg_.gammaDotHat, eta = cfg_.etaHat;
  nlohmann::json j;
  j["phi"] = cfg_.phi;
  j["particles"] = cfg_.particles;
  j["gammaDotHat"] = g;
  j["etaHat"] = eta;
  j["St"] = eta > 0 ? nlohmann::json(g / eta) : nlohmann::json();
  j["friction"] = cfg_.friction;
  j["seed"] = cfg_.seed;
  j["lubrication"] = ff_.withLubrication;
  j["tangentialLubrication"] = cfg_.tangentialLubrication;
  j["lubricationTorque"] = cfg_.lubricationTorque;
  j["preset"] = cfg_.preset;
  j["settings"] = cfg_.resultsFingerprint();  // what a sweep compares before it reuses this point
  j["lengthUnit"] = "small-particle diameter d";
  j["strain"] = box_.strain;
  j["timeStep"] = integ_.dt;
  j["steps"] = step_;
  j["neighbourListBuilds"] = list_.builds;
  return j;
}

void Simulation::addStressSummary(nlohmann::json& j, const SteadySamples& steady) const {
  const double g = cfg_.gammaDotHat, eta = cfg_.etaHat;
  auto mean = [&steady](auto f) { return series(steady, f); };
  double sT = 0.0;
  const nlohmann::json sigmaSym = byPart(steady, sym, &sT);
  const double sF = sigmaSym["fluid"]["mean"].get<double>();
  const MeanError pT = mean([](const Sample& s) { return StressSample::pressure(s.stress.total()); });
  const MeanError pC = mean([](const Sample& s) { return StressSample::pressure(s.stress.contact); });
  const MeanError pF = mean([](const Sample& s) { return StressSample::pressure(s.stress.fluid); });
  const MeanError pK = mean([](const Sample& s) { return StressSample::pressure(s.stress.kinetic); });
  const MeanError aC = mean([](const Sample& s) { return s.fabricContact(0, 1); });
  const MeanError aL = mean([](const Sample& s) { return s.fabricLub(0, 1); });
  const double n = double(p_.size());
  const MeanError z = mean([n](const Sample& s) { return 2.0 * double(s.contacts) / n; });
  const MeanError spin = mean([g](const Sample& s) { return s.spinZ / (-0.5 * g); });
  const MeanError in = mean([this](const Sample& s) { return powerIn(s); });
  const MeanError dl = mean([](const Sample& s) { return s.dissipationLubrication; });
  const MeanError df = mean([](const Sample& s) { return s.dissipationFriction; });
  // (dissipated - put in)/put in, its error from the series of the difference
  const MeanError gap = mean([this](const Sample& s) {
    return s.dissipationLubrication + s.dissipationFriction - powerIn(s);
  });

  j["sigmaXYHat"] = sigmaSym;
  j["sigmaXYHat_rxFy"] = byPart(steady, rxFy);
  j["sigmaXYHat_ryFx"] = byPart(steady, ryFx);
  j["sigmaXYHat_antisymmetric"] =
      me(mean([](const Sample& s) { return 0.5 * (rxFy(s.stress.total()) - ryFx(s.stress.total())); }));
  j["PHat"] = {{"total", me(pT)}, {"contact", me(pC)}, {"fluid", me(pF)}, {"kinetic", me(pK)}};
  // Normal stresses. sigma is the particles' stress (tension positive; x the
  // flow, y the gradient, z the vorticity direction), and it is the whole
  // stress of this DEM: the fluid acts only through the pair lubrication,
  // which is in it, so it is the particle stress Sigma_p of the suspension
  // balance model. N1 = sigma_xx - sigma_yy, N2 = sigma_yy - sigma_zz, by
  // part; lambda2 = sigma_yy/sigma_xx and lambda3 = sigma_zz/sigma_xx (Sigma_p
  // = -(3P/(1 + lambda2 + lambda3)) diag(1, lambda2, lambda3) in that frame),
  // of the total and of each part (analysis/Stress.hpp normalStressRatio).
  j["N1Hat"] = byPart(steady, [](const Mat3& m) { return m(0, 0) - m(1, 1); });
  j["N2Hat"] = byPart(steady, [](const Mat3& m) { return m(1, 1) - m(2, 2); });
  auto ratios = [&](auto part) {
    std::vector<Mat3> m;
    for (const Sample* s : steady) m.push_back(part(*s));
    auto ratio = [&](int k) {
      const MeanError r = normalStressRatio(m, k);
      return nlohmann::json{{"mean", num(r.mean)}, {"error", num(r.error)}};
    };
    return nlohmann::json{{"lambda2", ratio(1)}, {"lambda3", ratio(2)}};
  };
  j["anisotropy"] = {{"total", ratios([](const Sample& s) { return s.stress.total(); })},
                     {"contact", ratios([](const Sample& s) -> const Mat3& { return s.stress.contact; })},
                     {"fluid", ratios([](const Sample& s) -> const Mat3& { return s.stress.fluid; })},
                     {"kinetic", ratios([](const Sample& s) -> const Mat3& { return s.stress.kinetic; })}};
  j["etaS"] = eta > 0 ? nlohmann::json(sT / (eta * g)) : nlohmann::json();
  j["fluidShareOfSigma"] = sF / sT;
  j["mu"] = sT / pT.mean;
  j["IV"] = eta * g / pT.mean;
  j["II"] = g / std::sqrt(pT.mean);
  j["coordinationNumber"] = me(z);
  j["spinOverFlowRotation"] = me(spin);
  j["dissipation"] = {{"powerIn", me(in)},
                      {"lubrication", me(dl)},
                      {"friction", me(df)},
                      {"imbalance", {{"mean", gap.mean / in.mean}, {"error", num(gap.error / std::fabs(in.mean))}}}};
  j["fabricA12"] = {{"contact", me(aC)}, {"lubrication", me(aL)}};
}

void Simulation::addCorrelationSummary(nlohmann::json& j) const {
  // eq. 5 averaged over the windows, xi fitted to it (with the fit's error),
  // and the windows' own xi (mean and its standard error)
  j["correlationLength"] = nullptr;
  const std::size_t windows = windowXi_.size();
  if (windows == 0) return;
  std::vector<double> r(corrSum_.size());
  for (std::size_t b = 0; b < r.size(); ++b) r[b] = (double(b) + 0.5) * kCorrelationBin;  // velocityCorrelation's bin centres
  auto overWindows = [windows](std::vector<double> sum) {
    for (double& x : sum) x /= double(windows);
    return sum;
  };
  const std::vector<double> c = overWindows(corrSum_);
  const Decay fit = correlationFit(r, c);
  const Decay fitFree = correlationFit(r, overWindows(corrSumNoRattlers_));
  if (std::isfinite(fit.xi)) j["correlationLength"] = fit.xi;
  std::vector<double> xs;
  for (double x : windowXi_)
    if (std::isfinite(x)) xs.push_back(x);
  double m = 0.0, var = 0.0;
  for (double x : xs) m += x;
  m = xs.empty() ? std::nan("") : m / double(xs.size());
  for (double x : xs) var += (x - m) * (x - m);
  j["correlation"] = {{"xi", num(fit.xi)},
                      {"xiFitError", num(fit.error)},
                      {"windows", windows},
                      {"windowStrain", box_.gammaDot * double(window_) * integ_.dt},
                      {"xiOfWindows", num(m)},
                      {"xiOfWindowsError", xs.size() > 1 ? num(std::sqrt(var / double(xs.size() - 1) / double(xs.size())))
                                                         : nlohmann::json()},
                      {"windowsWithoutDecay", windows - xs.size()},
                      {"rattlerContacts", kRattlerContacts},
                      {"rattlerFraction", rattlerSums_[0] / double(windows)},
                      {"rattlerShareOfVelocityVariance", rattlerSums_[1] / double(windows)},
                      {"xiWithoutRattlers", num(fitFree.xi)},
                      {"xiWithoutRattlersFitError", num(fitFree.error)},
                      {"halfBox", 0.5 * box_.L.minCoeff()}};
  writeAtomically(cfg_.output + "/correlation.csv", [&](std::ostream& o) {
    o << "r,C,pairs\n";
    for (std::size_t b = 0; b < r.size(); ++b) o << r[b] << "," << c[b] << "," << corrPairs_[b] << "\n";
  });
}

void Simulation::addRadialSummary(nlohmann::json& j, const SteadySamples& steady) const {
  nlohmann::json radial;
  for (int d = 0; d < kRadialDefinitions; ++d) {
    radial["contact"][radialName(d)] = harmonicJson(steady, [d](const Sample& s) { return s.contactRadial[d]; });
    radial["lubrication"][radialName(d)] = harmonicJson(steady, [d](const Sample& s) { return s.lubRadial[d]; });
  }
  radial["relativeVelocity"] = harmonicJson(steady, [](const Sample& s) { return s.relVelByAngle; });
  j["radial"] = radial;
}

void Simulation::writeRadialCsv(const SteadySamples& steady) const {
  // Fig. 4: steady-state distributions by direction, each scaled by its
  // largest magnitude (the signed ones keep their sign)
  RadialBins cb = {}, lb = {};
  double vb[kAngleBins] = {};
  for (const Sample* s : steady)
    for (int b = 0; b < kAngleBins; ++b) {
      for (int d = 0; d < kRadialDefinitions; ++d) {
        cb[d][b] += s->contactRadial[d][b];
        lb[d][b] += s->lubRadial[d][b];
      }
      vb[b] += s->relVelByAngle[b];
    }
  auto maxOf = [](const double* a) {
    double m = 0.0;
    for (int b = 0; b < kAngleBins; ++b) m = std::max(m, std::fabs(a[b]));
    return m > 0.0 ? m : 1.0;
  };
  double cMax[kRadialDefinitions], lMax[kRadialDefinitions];
  for (int d = 0; d < kRadialDefinitions; ++d) {
    cMax[d] = maxOf(cb[d]);
    lMax[d] = maxOf(lb[d]);
  }
  const double vMax = maxOf(vb);
  writeAtomically(cfg_.output + "/radial.csv", [&](std::ostream& o) {
    o << "angle_deg,contact_force,lubrication_force,relative_velocity";
    for (int d = 1; d < kRadialDefinitions; ++d) o << ",contact_" << radialName(d) << ",lubrication_" << radialName(d);
    o << "\n";
    for (int b = 0; b < kAngleBins; ++b) {
      o << (b + 0.5) * 180.0 / kAngleBins << "," << cb[kByPair][b] / cMax[kByPair] << ","
        << lb[kByPair][b] / lMax[kByPair] << "," << vb[b] / vMax;
      for (int d = 1; d < kRadialDefinitions; ++d) o << "," << cb[d][b] / cMax[d] << "," << lb[d][b] / lMax[d];
      o << "\n";
    }
  });
}

}  // namespace demShear
