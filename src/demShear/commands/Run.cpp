#include "commands/Run.hpp"

#include <cstdio>
#include <filesystem>

#include "Simulation.hpp"
#include "calibration/Sweep.hpp"

namespace demShear {

CLI::App* RunCommand::add(CLI::App& app) {
  CLI::App* run = app.add_subcommand("run", "run one state point, write DIR/summary.json and time series");
  run->add_option("--config", configFile, "TOML settings ([system] [flow] [contact] [lubrication] [model] [run]); flags override it");
  const RunConfig defaults;
  for (const Setting& k : settings()) {
    if (!k.flag) continue;
    const std::string dflt = k.value(defaults, 6);
    std::string help = std::string(k.help) + " (default " + (dflt.empty() ? "none" : dflt) + "; [" + k.table + "] " +
                       k.key + ")";
    if (std::string(k.name) == "preset")
      for (const Preset& m : presets()) help += std::string("; \"") + m.name + "\": " + m.description;
    CLI::Option* o = run->add_option(k.flag, flagText[k.name], help)
                         ->type_name(k.real ? "X" : k.integer ? "N" : k.boolean ? "true|false" : "TEXT");
    if (!k.choices.empty()) o->check(CLI::IsMember(k.choices));
    settingOptions.emplace_back(o, &k);
  }
  run->add_flag("--no-lubrication", noLub, "dry granular run (no lubrication forces)");
  run->add_option("--restart", restartFile, "continue from DIR/checkpoint.bin of an interrupted run");
  run->add_flag("--quiet", quiet, "no progress line");
  run->add_flag("--overwrite", overwrite, "run into a folder that holds another run's results or checkpoint, replacing them");
  run->add_option("--seeds", seedList, "an ensemble: one run per seed (DIR/points/...), concurrently, and DIR/flowcurve.csv with the means and errors over the seeds")
      ->delimiter(',');

  return run;
}

int RunCommand::execute() {
  RunConfig file;
  if (!configFile.empty()) {
    file.readToml(configFile);
  }
  // flags override the file
  RunConfig merged = file;
  for (const auto& [o, k] : settingOptions)
    if (o->count()) {
      k->set(merged, flagText[k->name], k->flag);
      merged.source[k->name] = k->flag;
    }
  if (noLub) {
    merged.lubrication = false;
    merged.source["lubrication"] = "--no-lubrication";
  }
  merged.applyPreset();

  if (!seedList.empty()) {
    if (!restartFile.empty()) throw ConfigError("--seeds and --restart do not go together (an ensemble resumes by itself)");
    if (const std::int64_t* twice = repeatedValue(seedList))
      throw ConfigError("--seeds: " + std::to_string(*twice) + " is listed twice");
    // an ensemble is a one-point sweep over the seeds
    SweepConfig sc;
    sc.base = merged;
    sc.phi = {merged.phi};
    sc.gammaDotHat = {merged.gammaDotHat};
    sc.etaHat = {merged.etaHat};
    sc.seeds = seedList;
    sc.output = merged.output;
    sc.base.validate();
    std::printf("%s\n", runSweep(sc, !quiet).c_str());
    return 0;
  }
  // another run's results are never replaced without being asked
  if (restartFile.empty() && !overwrite) {
    for (const char* f : {"/checkpoint.bin", "/summary.json"}) {
      const std::string path = merged.output + f;
      if (!std::filesystem::exists(path)) continue;
      throw ConfigError(std::string(f) == "/checkpoint.bin"
                            ? path + " holds an interrupted run: continue it with --restart " + path +
                                  ", or start again with --overwrite"
                            : path + " holds a finished run: choose another --output, or replace it with --overwrite");
    }
  }
  Simulation sim(merged);
  if (!restartFile.empty())
    sim.restart(restartFile);
  else
    sim.initialise();
  if (!quiet)
    std::fprintf(stderr, "demShear: %zu particles, box %.3g d, dt %.3g t0, %s\n",
                 sim.particles().size(), sim.box().L.x(), sim.timeStep(),
                 merged.lubrication ? "lubricated" : "dry");
  sim.run(!quiet);
  std::printf("%s/summary.json\n", merged.output.c_str());
  return 0;
}

CLI::App* SweepCommand::add(CLI::App& app) {
  CLI::App* sweep = app.add_subcommand("sweep", "run a grid of state points from a TOML file, write OUTPUT/flowcurve.csv (resumable)");
  sweep->add_option("file", sweepFile, "sweep settings ([sweep] phi, gammaDotHat, etaHat, seeds, output, jobs + run tables)")
      ->required()->check(CLI::ExistingFile);
  return sweep;
}

int SweepCommand::execute() const {
  SweepConfig sc;
  sc.readToml(sweepFile);
  const std::string table = runSweep(sc, true);
  if (!table.empty()) std::printf("%s\n", table.c_str());
  return 0;
}

}  // namespace demShear
