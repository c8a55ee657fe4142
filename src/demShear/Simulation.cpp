#include "Simulation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "analysis/Correlation.hpp"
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

}  // namespace demShear
