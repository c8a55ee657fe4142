// demShear's subcommands that run simulations: `run` (one state point, or an
// ensemble over seeds) and `sweep` (a grid from a TOML file). Each command
// holds its options, adds itself to the command line and executes.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "io/Config.hpp"

namespace demShear {

struct RunCommand {
  std::string configFile, restartFile;
  bool noLub = false, quiet = false, overwrite = false;
  std::vector<std::int64_t> seedList;
  /// one option per setting with a flag (io/Config.cpp's settings()), as
  /// text: parsed, checked and recorded as the value's source after parsing
  std::map<std::string, std::string> flagText;
  std::vector<std::pair<CLI::Option*, const Setting*>> settingOptions;

  CLI::App* add(CLI::App& app);
  int execute();
};

struct SweepCommand {
  std::string sweepFile;

  CLI::App* add(CLI::App& app);
  int execute() const;
};

}  // namespace demShear
