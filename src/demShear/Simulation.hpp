// One simple-shear run: state, physics, sampling, checkpoints, output.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "analysis/Stress.hpp"
#include "io/Config.hpp"
#include "physics/ForceField.hpp"
#include "physics/Integrator.hpp"
#include "state/Box.hpp"
#include "state/NeighbourList.hpp"
#include "state/Particles.hpp"

namespace demShear {

/// One row of the time series
struct Sample {
  double strain;
  StressSample stress;
  Mat3 fabricContact, fabricLub;
  long contacts, lubricated;
  double spinZ;                  ///< mean angular velocity about z (the vorticity axis)
  double dissipationLubrication; ///< power the lubrication takes, per volume (PairSums)
  double dissipationFriction;    ///< power the sliding contacts take, per volume
  RadialBins contactRadial, lubRadial;  ///< Fig. 4, every reading (RadialDefinition)
  double relVelByAngle[kAngleBins];
};

/// The samples past the transient strain, which the averages are over
using SteadySamples = std::vector<const Sample*>;

class Simulation {
 public:
  explicit Simulation(const RunConfig& c);

  /// Fresh initial state from the seed
  void initialise();
  /// Continue from a checkpoint written by a run with the same settings
  void restart(const std::string& checkpointPath);
  /// Run to the configured strain; progress on stderr when `progress`.
  /// stopAtStep >= 0 stops there without writing results, as a killed run
  /// would (for tests of restarts).
  void run(bool progress, long stopAtStep = -1);
  /// Write summary.json, timeseries.csv and the final snapshot
  void writeResults() const;

  // For tests and benchmarks
  void step();
  const Particles& particles() const { return p_; }
  Particles& particles() { return p_; }
  const LeesEdwardsBox& box() const { return box_; }
  LeesEdwardsBox& box() { return box_; }
  const ForceField& forces() const { return ff_; }
  const std::vector<Sample>& samples() const { return samples_; }
  double timeStep() const { return integ_.dt; }
  long steps() const { return step_; }

  void writeCheckpoint(const std::string& path) const;

 private:
  /// The state a checkpoint holds, each field once, in the file's order:
  /// io is a writer (Self = const Simulation) or a reader (Self = Simulation)
  /// (io/Checkpoint.cpp)
  template <class Self, class IO>
  static void visitCheckpoint(Self& s, IO& io);
  void sample();
  void setIntervals();
  /// Refuse a strain that takes more steps than any run could
  void checkStepCount() const;
  void configureList();
  /// The correlation of the window that just ended (eq. 5), added to the sums
  void closeCorrelationWindow();

  // Output (io/Results.cpp): writeResults' steps
  void writeSnapshot(const std::string& path) const;
  void writeTimeseries() const;
  /// the run's settings and size, summary.json's first keys
  nlohmann::json runDescription() const;
  /// the stresses, normal stress differences and ratios, dissipation, fabric
  void addStressSummary(nlohmann::json& j, const SteadySamples& steady) const;
  /// eq. 5's correlation length (and correlation.csv)
  void addCorrelationSummary(nlohmann::json& j) const;
  /// Section IV's second harmonics of the angular distributions
  void addRadialSummary(nlohmann::json& j, const SteadySamples& steady) const;
  /// Fig. 4's distributions, radial.csv
  void writeRadialCsv(const SteadySamples& steady) const;
  /// the power the shear puts in, per volume, in a sample
  double powerIn(const Sample& s) const;

  RunConfig cfg_;
  Particles p_;
  LeesEdwardsBox box_;
  NeighbourList list_;
  ForceField ff_;
  Integrator integ_;
  PairSums lastSums_;
  std::vector<Sample> samples_;
  long step_ = 0;
  long sampleEvery_ = 1;
  long checkpointEvery_ = 0;
  long snapshotEvery_ = 0;
  std::vector<double> vbar_;  ///< summed peculiar velocities over the current correlation window
  long vbarSamples_ = 0;
  std::vector<double> corrSum_;    ///< C(r) summed over the finished windows
  std::vector<long> corrPairs_;    ///< pairs per bin, summed likewise
  std::vector<double> windowXi_;   ///< xi of each finished window (NaN where C does not decay)
  std::vector<double> corrSumNoRattlers_;  ///< C(r) without the rattlers, summed likewise
  /// per finished window, summed: the rattlers' share of the particles and
  /// of sum |vbar|^2 (kRattlerContacts)
  std::vector<double> rattlerSums_ = std::vector<double>(2, 0.0);
  long window_ = 0;                ///< steps per correlation window
};

}  // namespace demShear
