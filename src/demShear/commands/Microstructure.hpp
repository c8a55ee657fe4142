// demShear microstructure: Section IV's table from finished runs (Figs. 4-6).
#pragma once

#include <string>
#include <vector>

namespace demShear {

/// Read summary.json of every run folder given (a folder with
/// points/*/summary.json, i.e. a sweep, gives all its points), print a table
/// per run and network to stdout, and write `csv` (one row per run, columns
/// named <network>_<reading>_<quantity>); returns the number of runs read.
/// Throws std::runtime_error naming the file when a summary lacks Section IV's
/// data (a run of an older demShear) or is not JSON.
std::size_t microstructureTable(const std::vector<std::string>& runs, const std::string& csv);

}  // namespace demShear
