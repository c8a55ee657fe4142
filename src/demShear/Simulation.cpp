#include "Simulation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include "analysis/BlockAverage.hpp"
#include "analysis/Correlation.hpp"
#include "analysis/Microstructure.hpp"
#include "io/Files.hpp"
#include "state/Initialise.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace demShear {

namespace fs = std::filesystem;

namespace {

/// Refuse a run that cannot fit in memory before anything is allocated. Per
/// particle: its state (~20 doubles), its share of the neighbour list (~40
/// pairs of ~100 bytes with their constants, histories and dampers) and of
/// the samples' force buffers: about 6 kB, measured at 37.4 MB for N = 30000;
/// plus the cell grid, one entry of 16 bytes per cell of the box (its
/// volume N pi d^3/(6 phi) over cells of ~1.5 d).
void checkMemory(const RunConfig& c) {
  const double n = double(c.particles);
  const double meanVolume = M_PI / 6.0 * (1.0 + std::pow(c.sizeRatio, 3)) / 2.0;  // about, for equal volumes
  const double cells = n * meanVolume / c.phi / std::pow(1.5, 3);
  const double bytes = 6e3 * n + 16.0 * cells;
  const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGE_SIZE);
  const double machine = pages > 0 && pageSize > 0 ? double(pages) * double(pageSize) : 0.0;
  if (machine > 0.0 && bytes > 0.8 * machine) {
    char m[256];
    std::snprintf(m, sizeof m,
                  "%lld particles at phi %g need about %.3g GB (%.3g GB for the particles and lists, %.3g GB for "
                  "the cell grid of the box), more than this machine's %.3g GB",
                  static_cast<long long>(c.particles), c.phi, bytes / 1e9, 6e3 * n / 1e9, 16.0 * cells / 1e9,
                  machine / 1e9);
    throw ConfigError(m);
  }
}

}  // namespace

Simulation::Simulation(const RunConfig& c) : cfg_(c) {
  cfg_.applyPreset();
  cfg_.validate();
  checkMemory(cfg_);
#ifdef _OPENMP
  if (cfg_.threads > 0) omp_set_num_threads(int(cfg_.threads));
#endif
  ff_.withLubrication = cfg_.lubrication && cfg_.etaHat > 0.0;
  ff_.lubrication.etaF = cfg_.etaHat;
  ff_.lubrication.hInner = cfg_.hInner;
  ff_.lubrication.hOuter = cfg_.hOuter;
  ff_.implicitNormalLubrication = cfg_.normalLubrication == "implicit";
  ff_.lubrication.tangential = cfg_.tangentialLubrication == "centres" ? TangentialLubrication::Centres
                               : cfg_.tangentialLubrication == "none"  ? TangentialLubrication::None
                                                                       : TangentialLubrication::Surface;
  ff_.lubrication.torque = cfg_.lubricationTorque;
  ff_.contact.kn = 1.0;
  ff_.contact.kt = cfg_.ktOverKn;
  ff_.contact.friction = cfg_.friction;
  box_.gammaDot = cfg_.gammaDotHat;
}

void Simulation::initialise() {
  demShear::initialise(p_, box_, std::size_t(cfg_.particles), cfg_.phi, cfg_.sizeRatio,
                       std::uint64_t(cfg_.seed));
  // affine start: streaming velocity and the rotation of the mean flow
  for (std::size_t i = 0; i < p_.size(); ++i) {
    p_.vx[i] = box_.streaming(p_.y[i]);
    p_.wz[i] = -0.5 * box_.gammaDot;
  }
  // the contact and damper limits, and a small strain per step (Integrator.hpp)
  integ_.dt = std::min(stableTimeStep(p_, ff_, cfg_.dtSafety), kMaxStepStrain / box_.gammaDot);
  checkStepCount();
  configureList();
  const double minL = box_.L.minCoeff();
  if (minL < 2.0 * (list_.cutoff + list_.skin))
    throw ConfigError("the box (" + std::to_string(minL) + " d) is too small for " +
                      std::to_string(cfg_.particles) +
                      " particles: it must exceed twice the interaction range; use more particles");
  list_.build(p_, box_);
  lastSums_ = ff_.compute(p_, box_, list_, 0.0);  // dt = 0: springs start unstretched
  step_ = 0;
  samples_.clear();
  setIntervals();
}

void Simulation::checkStepCount() const {
  const double steps = cfg_.strain / (box_.gammaDot * integ_.dt);
  if (!(steps < 1e12))
    throw ConfigError("strain " + std::to_string(cfg_.strain) + " at gammaDotHat " + std::to_string(box_.gammaDot) +
                      " takes " + std::to_string(steps) + " steps of dt " + std::to_string(integ_.dt) +
                      ": more than 1e12, beyond any run (raise the rate or lower the strain)");
}

void Simulation::configureList() {
  // cells sized by the largest pair range (two large spheres) and the skin;
  // each pair listed within its own range and the skin
  list_.cutoff = ff_.range(0.5 * cfg_.sizeRatio);
  list_.gapFactor = ff_.gapFactor();
  list_.skin = 0.3;
}

void Simulation::setIntervals() {
  // strains to step counts
  const double perStep = box_.gammaDot * integ_.dt;
  auto every = [perStep](double strain) {
    return strain > 0 ? std::max(1L, long(std::llround(strain / perStep))) : 0L;
  };
  sampleEvery_ = every(cfg_.sampleStrain);
  checkpointEvery_ = every(cfg_.checkpointStrain);
  snapshotEvery_ = every(cfg_.snapshotStrain);
}

void Simulation::step() {
  // stress and fabric sums only on the steps that are sampled
  const bool sampled = (step_ + 1) % sampleEvery_ == 0;
  lastSums_ = integ_.step(p_, box_, list_, ff_, sampled);
  ++step_;
}

void Simulation::sample() {
  Sample s;
  s.strain = box_.strain;
  s.stress = stressSample(lastSums_, p_, box_);
  s.fabricContact = fabric(lastSums_.contactFabric, lastSums_.contacts);
  s.fabricLub = fabric(lastSums_.lubFabric, lastSums_.lubricated);
  s.contacts = lastSums_.contacts;
  s.lubricated = lastSums_.lubricated;
  double wz = 0.0;
  for (double w : p_.wz) wz += w;
  s.spinZ = wz / double(p_.size());
  s.dissipationLubrication = lastSums_.lubricationDissipation / box_.volume();
  s.dissipationFriction = lastSums_.frictionDissipation / box_.volume();
  for (int b = 0; b < kAngleBins; ++b) {
    for (int d = 0; d < kRadialDefinitions; ++d) {
      s.contactRadial[d][b] = lastSums_.contactRadial[d][b];
      s.lubRadial[d][b] = lastSums_.lubRadial[d][b];
    }
    s.relVelByAngle[b] = lastSums_.relVelByAngle[b];
  }
  samples_.push_back(s);
}

void Simulation::run(bool progress, long stopAtStep) {
  ensureWritableFolder(cfg_.output);  // before the first step, not at the first checkpoint
  const long total = long(std::ceil(cfg_.strain / (box_.gammaDot * integ_.dt) - 1e-9));
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  auto last = t0;
  const long step0 = step_;
  // Correlation windows (eq. 5): in one, the mean flow moves a particle by
  // correlationDisplacement on average, gammaDot t <|y - Ly/2|> =
  // gammaDot t Ly/4 (0.5 d in the paper). Back to back over the steady part,
  // the last ending with the run; at least one (the run's last steps).
  const long window = std::min(
      total, long(std::ceil(4.0 * cfg_.correlationDisplacement / (box_.gammaDot * box_.L.y() * integ_.dt))));
  window_ = window;
  const long steadySteps =
      total - long(std::ceil(cfg_.transientStrain / (box_.gammaDot * integ_.dt) - 1e-9));
  const long firstWindow = total - window * std::max(1L, steadySteps / std::max(1L, window));
  while (step_ < total) {
    step();
    if (step_ % sampleEvery_ == 0) sample();
    if (step_ > firstWindow) {
      vbar_.resize(3 * p_.size(), 0.0);
      for (std::size_t i = 0; i < p_.size(); ++i) {
        vbar_[3 * i] += p_.vx[i] - box_.streaming(p_.y[i]);
        vbar_[3 * i + 1] += p_.vy[i];
        vbar_[3 * i + 2] += p_.vz[i];
      }
      if (++vbarSamples_ == window) closeCorrelationWindow();
    }
    if (checkpointEvery_ > 0 && step_ % checkpointEvery_ == 0 && step_ < total) {
      list_.build(p_, box_);  // same list in a restarted run as here
      writeCheckpoint(cfg_.output + "/checkpoint.bin");
    }
    if (snapshotEvery_ > 0 && step_ % snapshotEvery_ == 0) {
      char name[64];
      std::snprintf(name, sizeof name, "/snapshot_%08ld.xyz", step_);
      writeSnapshot(cfg_.output + name);
    }
    if (step_ == stopAtStep) return;
    if (progress) {
      const auto now = clock::now();
      if (std::chrono::duration<double>(now - last).count() > 2.0 || step_ == total) {
        last = now;
        const double el = std::chrono::duration<double>(now - t0).count();
        const double rate = double(step_ - step0) / std::max(el, 1e-9);
        const double left = double(total - step_) / std::max(rate, 1e-9);
        double sxy = 0, P = 0;
        if (!samples_.empty()) {
          const Mat3 s = samples_.back().stress.total();
          sxy = s(0, 1);
          P = StressSample::pressure(s);
        }
        std::fprintf(stderr,
                     "\rstrain %.3f/%.3f (%5.1f%%)  %.3g particle-steps/s  left %5.0f s  "
                     "sigmaXY^ %.3e  P^ %.3e   ",
                     box_.strain, cfg_.strain, 100.0 * double(step_) / double(total),
                     rate * double(p_.size()), left, sxy, P);
        std::fflush(stderr);
      }
    }
  }
  if (progress) std::fprintf(stderr, "\n");
  writeResults();
  // a finished run needs no checkpoint
  std::error_code ec;
  fs::remove(cfg_.output + "/checkpoint.bin", ec);
}

void Simulation::closeCorrelationWindow() {
  std::vector<double> v = vbar_;
  for (double& x : v) x /= double(vbarSamples_);
  const Correlation corr = velocityCorrelation(p_, box_, v);
  if (corrSum_.size() != corr.c.size()) {
    corrSum_.assign(corr.c.size(), 0.0);
    corrPairs_.assign(corr.c.size(), 0);
  }
  for (std::size_t b = 0; b < corr.c.size(); ++b) {
    corrSum_[b] += corr.c[b];
    corrPairs_[b] += corr.n[b];
  }
  windowXi_.push_back(correlationLength(corr.r, corr.c));
  // the same without the rattlers (fewer than kRattlerContacts contacts at
  // the window's end), and their share of the particles and of |vbar|^2
  const std::vector<int> z = contactCounts(p_, box_);
  std::vector<char> keep(p_.size(), 1);
  double all = 0.0, ofRattlers = 0.0;
  long rattlers = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const double v2 = v[3 * i] * v[3 * i] + v[3 * i + 1] * v[3 * i + 1] + v[3 * i + 2] * v[3 * i + 2];
    all += v2;
    if (z[i] < kRattlerContacts) {
      keep[i] = 0;
      ++rattlers;
      ofRattlers += v2;
    }
  }
  const Correlation noRattlers = velocityCorrelation(p_, box_, v, kCorrelationBin, 10.0, &keep);
  if (corrSumNoRattlers_.size() != noRattlers.c.size()) corrSumNoRattlers_.assign(noRattlers.c.size(), 0.0);
  for (std::size_t b = 0; b < noRattlers.c.size(); ++b) corrSumNoRattlers_[b] += noRattlers.c[b];
  rattlerSums_[0] += double(rattlers) / double(p_.size());
  rattlerSums_[1] += all > 0.0 ? ofRattlers / all : 0.0;
  std::fill(vbar_.begin(), vbar_.end(), 0.0);
  vbarSamples_ = 0;
}

// ---------------------------------------------------------------- output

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
  // Shear components of a stress: with non-central forces (the contact
  // spring, the tangential lubrication) the pair virial is not symmetric
  // sample by sample, and without the lubrication torque not even on
  // average. -(1/V) sum r_x F_y is the stress on planes normal to x (what
  // LAMMPS's pxy reports), -(1/V) sum r_y F_x the one on planes normal to y
  // (a rheometer's wall, and the one that does the work of the shear);
  // sigmaXYHat is their mean, the symmetric part.
  auto rxFy = [](const Mat3& m) { return m(0, 1); };
  auto ryFx = [](const Mat3& m) { return m(1, 0); };
  auto sym = [](const Mat3& m) { return 0.5 * (m(0, 1) + m(1, 0)); };
  const double g = cfg_.gammaDotHat, eta = cfg_.etaHat;
  auto powerIn = [g, &ryFx](const Sample& s) { return g * ryFx(s.stress.total()); };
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

  // steady state: samples past the transient
  std::vector<const Sample*> steady;
  for (const Sample& s : samples_)
    if (s.strain >= cfg_.transientStrain) steady.push_back(&s);
  auto series = [&](auto f) {
    std::vector<double> v;
    for (const Sample* s : steady) v.push_back(f(*s));
    return blockAverage(v);
  };
  // a number, or null where it was not measured (NaN, infinite)
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  auto me = [&num](const MeanError& m) { return nlohmann::json{{"mean", m.mean}, {"error", num(m.error)}}; };
  // a shear component by contribution, and its mean total
  auto shear = [&](auto component, double* totalMean) {
    const MeanError t = series([&](const Sample& s) { return component(s.stress.total()); });
    if (totalMean) *totalMean = t.mean;
    return nlohmann::json{{"total", me(t)},
                          {"contact", me(series([&](const Sample& s) { return component(s.stress.contact); }))},
                          {"fluid", me(series([&](const Sample& s) { return component(s.stress.fluid); }))},
                          {"kinetic", me(series([&](const Sample& s) { return component(s.stress.kinetic); }))}};
  };
  double sT = 0.0, sF = 0.0;
  const nlohmann::json sigmaSym = shear(sym, &sT);
  sF = sigmaSym["fluid"]["mean"].get<double>();
  const MeanError pT = series([](const Sample& s) { return StressSample::pressure(s.stress.total()); });
  const MeanError pC = series([](const Sample& s) { return StressSample::pressure(s.stress.contact); });
  const MeanError pF = series([](const Sample& s) { return StressSample::pressure(s.stress.fluid); });
  const MeanError pK = series([](const Sample& s) { return StressSample::pressure(s.stress.kinetic); });
  const MeanError aC = series([](const Sample& s) { return s.fabricContact(0, 1); });
  const MeanError aL = series([](const Sample& s) { return s.fabricLub(0, 1); });
  const double n = double(p_.size());
  const MeanError z = series([n](const Sample& s) { return 2.0 * double(s.contacts) / n; });
  const MeanError spin = series([g](const Sample& s) { return s.spinZ / (-0.5 * g); });
  const MeanError in = series(powerIn);
  const MeanError dl = series([](const Sample& s) { return s.dissipationLubrication; });
  const MeanError df = series([](const Sample& s) { return s.dissipationFriction; });
  // (dissipated - put in)/put in, its error from the series of the difference
  const MeanError gap = series([&](const Sample& s) {
    return s.dissipationLubrication + s.dissipationFriction - powerIn(s);
  });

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
  j["steadySamples"] = steady.size();
  j["sigmaXYHat"] = sigmaSym;
  j["sigmaXYHat_rxFy"] = shear(rxFy, nullptr);
  j["sigmaXYHat_ryFx"] = shear(ryFx, nullptr);
  j["sigmaXYHat_antisymmetric"] =
      me(series([&](const Sample& s) { return 0.5 * (rxFy(s.stress.total()) - ryFx(s.stress.total())); }));
  j["PHat"] = {{"total", me(pT)}, {"contact", me(pC)}, {"fluid", me(pF)}, {"kinetic", me(pK)}};
  // Normal stresses. sigma is the particles' stress (tension positive; x the
  // flow, y the gradient, z the vorticity direction), and it is the whole
  // stress of this DEM: the fluid acts only through the pair lubrication,
  // which is in it, so it is the particle stress Sigma_p of the suspension
  // balance model. N1 = sigma_xx - sigma_yy, N2 = sigma_yy - sigma_zz, by
  // part; lambda2 = sigma_yy/sigma_xx and lambda3 = sigma_zz/sigma_xx (Sigma_p
  // = -(3P/(1 + lambda2 + lambda3)) diag(1, lambda2, lambda3) in that frame),
  // of the total and of each part (analysis/Stress.hpp normalStressRatio).
  j["N1Hat"] = shear([](const Mat3& m) { return m(0, 0) - m(1, 1); }, nullptr);
  j["N2Hat"] = shear([](const Mat3& m) { return m(1, 1) - m(2, 2); }, nullptr);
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
  // eq. 5 averaged over the windows, xi fitted to it (with the fit's error),
  // and the windows' own xi (mean and its standard error)
  j["correlationLength"] = nullptr;
  const std::size_t windows = windowXi_.size();
  if (windows > 0) {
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
  // Section IV: the second harmonic of every angular distribution
  auto harmonicJson = [&](auto bins) {
    std::vector<Fourier2> f;
    for (const Sample* s : steady) f.push_back(secondHarmonic(bins(*s), kAngleBins));
    const Harmonic h = harmonicOf(f);
    return nlohmann::json{{"mean", num(h.mean.mean)},       {"meanError", num(h.mean.error)},
                          {"amplitude", num(h.amplitude)},  {"amplitudeError", num(h.amplitudeError)},
                          {"relative", num(h.relative)},    {"relativeError", num(h.relativeError)},
                          {"axisDeg", num(h.axisDeg)},      {"axisErrorDeg", num(h.axisErrorDeg)}};
  };
  nlohmann::json radial;
  for (int d = 0; d < kRadialDefinitions; ++d) {
    radial["contact"][radialName(d)] = harmonicJson([d](const Sample& s) { return s.contactRadial[d]; });
    radial["lubrication"][radialName(d)] = harmonicJson([d](const Sample& s) { return s.lubRadial[d]; });
  }
  radial["relativeVelocity"] = harmonicJson([](const Sample& s) { return s.relVelByAngle; });
  j["radial"] = radial;
  writeAtomically(cfg_.output + "/summary.json", [&](std::ostream& o) { o << j.dump(2) << "\n"; });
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
  writeSnapshot(cfg_.output + "/final.xyz");
}

// ----------------------------------------------------------- checkpoints

namespace {

// 4: damper slabs by the lower sphere of each pair (two colours)
// 5: samples and pair sums carry the dissipation and the mean spin
// 6: three readings of the radial distributions; correlation windows back to back
// 7: the list-build count, and a checksum of every byte at the end
// 8: eq. 5 without the rattlers, and the rattlers' shares
const char kMagic[] = "demShear-checkpoint-8";

/// 64-bit FNV-1a of a byte range
std::uint64_t checksum(const char* data, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t k = 0; k < n; ++k) {
    h ^= static_cast<unsigned char>(data[k]);
    h *= 1099511628211ull;
  }
  return h;
}

template <class T>
void put(std::ostream& o, const T& v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
void get(std::istream& i, T& v) {
  i.read(reinterpret_cast<char*>(&v), sizeof v);
  if (!i) throw std::runtime_error("checkpoint is truncated");
}
template <class T>
void putVec(std::ostream& o, const std::vector<T>& v) {
  put(o, std::uint64_t(v.size()));
  o.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(T)));
}
template <class T>
void getVec(std::istream& i, std::vector<T>& v) {
  std::uint64_t n;
  get(i, n);
  v.resize(n);
  i.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T)));
  if (!i) throw std::runtime_error("checkpoint is truncated");
}
void putString(std::ostream& o, const std::string& s) {
  put(o, std::uint64_t(s.size()));
  o.write(s.data(), std::streamsize(s.size()));
}
std::string getString(std::istream& i) {
  std::uint64_t n;
  get(i, n);
  if (n > (1u << 20)) throw std::runtime_error("not a demShear checkpoint");
  std::string s(n, '\0');
  i.read(&s[0], std::streamsize(n));
  return s;
}

// The two directions of Simulation::visitCheckpoint: the same calls write
// or read the same bytes
struct CheckpointWriter {
  std::ostream& o;
  template <class T>
  void value(const T& v) { put(o, v); }
  template <class T>
  void vector(const std::vector<T>& v) { putVec(o, v); }
  void dampers(const ForceField& ff) { putVec(o, ff.packDampers()); }
};
struct CheckpointReader {
  std::istream& i;
  template <class T>
  void value(T& v) { get(i, v); }
  template <class T>
  void vector(std::vector<T>& v) { getVec(i, v); }
  void dampers(ForceField& ff) {
    std::vector<double> d;
    getVec(i, d);
    ff.unpackDampers(d);
  }
};

}  // namespace

// Format 8 (kMagic): after the magic, the fingerprint and the thread count,
// these fields in this order. A field added here changes the format: bump
// kMagic and say what it added in its history above.
template <class Self, class IO>
void Simulation::visitCheckpoint(Self& s, IO& io) {
  io.value(s.step_);
  io.value(s.box_.strain);
  io.value(s.box_.L);
  io.value(s.integ_.dt);
  for (auto* v : Particles::stateFieldsOf(s.p_)) io.vector(*v);
  io.vector(s.list_.rowStart);
  io.vector(s.list_.partner);
  io.vector(s.list_.margin);
  io.vector(s.list_.range2);
  io.vector(s.list_.workStart);
  for (auto* v : {&s.list_.hx, &s.list_.hy, &s.list_.hz}) io.vector(*v);
  for (auto* v : {&s.ff_.fx, &s.ff_.fy, &s.ff_.fz, &s.ff_.tx, &s.ff_.ty, &s.ff_.tz}) io.vector(*v);
  io.dampers(s.ff_);
  io.value(s.lastSums_);
  io.vector(s.samples_);  // its length, then the samples: as written one by one before
  io.vector(s.vbar_);
  io.value(s.vbarSamples_);
  io.vector(s.corrSum_);
  io.vector(s.corrPairs_);
  io.vector(s.windowXi_);
  io.vector(s.corrSumNoRattlers_);
  io.vector(s.rattlerSums_);
  io.value(s.list_.builds);
}

void Simulation::writeCheckpoint(const std::string& path) const {
  // the body, then its checksum (a restart refuses a file whose bytes changed)
  std::ostringstream body(std::ios::binary);
  {
    std::ostream& o = body;
    putString(o, kMagic);
    putString(o, cfg_.fingerprint());
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    put(o, threads);
    CheckpointWriter w{o};
    visitCheckpoint(*this, w);
  }
  const std::string bytes = body.str();
  const std::uint64_t sum = checksum(bytes.data(), bytes.size());
  writeAtomically(
      path,
      [&](std::ostream& o) {
        o.write(bytes.data(), std::streamsize(bytes.size()));
        put(o, sum);
      },
      true);
}

void Simulation::restart(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ConfigError("--restart " + path + ": cannot read the file");
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  std::istringstream in(bytes, std::ios::binary);
  try {
    const std::string magic = getString(in);
    const std::string family = "demShear-checkpoint-";
    if (magic != kMagic) {
      if (magic.compare(0, family.size(), family) == 0)
        throw ConfigError("--restart " + path + " was written by another version of demShear (checkpoint format " +
                          magic.substr(family.size()) + "; this version reads format " +
                          std::string(kMagic).substr(family.size()) + "): run the point again from the start");
      throw std::runtime_error("not a demShear checkpoint");
    }
    // every byte as written: the body's checksum in its last 8 bytes
    std::uint64_t stored = 0;
    if (bytes.size() < sizeof stored) throw std::runtime_error("checkpoint is truncated");
    std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
    if (stored != checksum(bytes.data(), bytes.size() - sizeof stored))
      throw ConfigError("--restart " + path +
                        ": the checksum does not match: the file was changed or damaged since demShear wrote it; "
                        "run the point again from the start");
    const std::string fp = getString(in);
    if (fp != cfg_.fingerprint())
      throw ConfigError("--restart " + path + " was written by a run with other settings:\n  file: " + fp +
                        "\n  now:  " + cfg_.fingerprint());
    int threads;
    get(in, threads);
    int now = 1;
#ifdef _OPENMP
    now = omp_get_max_threads();
#endif
    if (threads != now)
      std::fprintf(stderr,
                   "demShear: warning: the checkpoint was written with %d threads, this run has %d: "
                   "the result will equal the uninterrupted run only to round-off\n",
                   threads, now);
    p_.resize(0);
    CheckpointReader r{in};
    visitCheckpoint(*this, r);
    const std::size_t n = p_.x.size();
    for (auto* v : {&p_.mass, &p_.inertia, &p_.invMass, &p_.invInertia}) v->resize(n);
    for (std::size_t i = 0; i < n; ++i) p_.setRadius(i, p_.radius[i]);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw ConfigError("--restart " + path + ": " + e.what());
  }
  configureList();
  list_.markBuilt(p_, box_);
  setIntervals();
  if (box_.strain >= cfg_.strain - 1e-12)
    throw ConfigError("--restart " + path + " is at strain " + std::to_string(box_.strain) +
                      ", at or past this run's strain " + std::to_string(cfg_.strain) +
                      ": give a larger --strain to continue it");
}

}  // namespace demShear
