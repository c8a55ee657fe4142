// demShear sweep: a grid of state points (phi x gammaDotHat x etaHat x
// seeds), run concurrently on the cores, resumable, and gathered into one
// flow-curve table. demShear fit and verify read that table.
//
// Sweep file (TOML): a [sweep] table plus the usual [system] [flow]
// [contact] [lubrication] [run] tables, which apply to every point:
//
//   [sweep]
//   phi = [0.50, 0.55, 0.60]
//   gammaDotHat = [1e-3, 1e-2]
//   etaHat = [2.15e-3]
//   seeds = [1, 2]
//   output = "sweep"     # folder: points/<point>/ and flowcurve.csv
//   jobs = 0             # points at a time (0: one per core)
//
// Resuming: a point whose summary.json exists is skipped when it was computed
// with the same settings, refused (naming the settings that differ) when not;
// a point with a checkpoint continues from it. A killed sweep loses at most the points in
// progress since their last checkpoint.
//
// MPI: `mpirun -np R demShear sweep FILE` splits the points between the R
// ranks round robin (the folder must be visible to all of them); jobs = 0
// then means the node's cores divided by its ranks. Rank 0 writes the
// table once every rank is done. The points and the table are the same as
// without MPI.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/Config.hpp"

namespace demShear {

struct SweepConfig {
  std::vector<double> phi, gammaDotHat, etaHat;
  std::vector<std::int64_t> seeds{1};
  std::string output = "sweep";
  std::int64_t jobs = 0;
  RunConfig base;  ///< settings shared by every point

  void readToml(const std::string& path);
};

/// The first value listed twice in v, or nullptr: a sweep value or seed twice
/// would run once, count twice and race in one folder
template <class T>
const T* repeatedValue(const std::vector<T>& v) {
  for (std::size_t a = 0; a < v.size(); ++a)
    for (std::size_t b = a + 1; b < v.size(); ++b)
      if (v[a] == v[b]) return &v[a];
  return nullptr;
}

/// Whether dir holds a finished run of exactly these settings (summary.json
/// with their fingerprint). A summary of other settings is refused
/// (ConfigError naming the settings that differ); one that is not JSON
/// counts as not finished.
bool finishedWithTheseSettings(const std::string& dir, const RunConfig& c);

/// Run the missing points (this rank's share) and write output/flowcurve.csv;
/// returns its path on rank 0 and "" on the other ranks
std::string runSweep(const SweepConfig& s, bool progress);

}  // namespace demShear
