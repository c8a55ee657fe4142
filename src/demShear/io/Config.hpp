// Settings of a demShear run, read from a TOML file and/or flags. The
// defaults are RunConfig's member initialisers; settings() declares, once
// for every setting, its TOML table and key, its flag, its meaning and what
// it takes part in (restarts, reuse of finished points): the TOML reader,
// the CLI, --help, the fingerprints and the README check all come from it.
// Every error names where the value came from (file:line: table.key, or
// --flag) and what is allowed.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace demShear {

struct RunConfig {
  // [system]
  double phi = 0.56;               ///< solid volume fraction [-]
  std::int64_t particles = 2000;   ///< number of spheres [-]
  double sizeRatio = 1.4;          ///< large/small diameter [-]
  std::int64_t seed = 1;           ///< initial positions [-]
  // [flow]
  double gammaDotHat = 1e-3;       ///< gammaDot d/sqrt(kn/(rho d)) [-]
  double etaHat = 2.15e-3;         ///< etaF/sqrt(kn rho d) [-] (the paper's Fig. 2 value)
  // [contact]
  double friction = 1.0;           ///< Coulomb coefficient mu_p [-]
  double ktOverKn = 2.0 / 7.0;     ///< tangential/normal stiffness [-]
  // [lubrication]
  bool lubrication = true;         ///< lubrication forces on/off
  double hInner = 0.001;           ///< inner cut-off / d_ij [-]
  double hOuter = 0.05;            ///< outer cut-off / d_ij [-]
  std::string normalLubrication = "implicit";  ///< eq. 1a as "implicit" pair dampers or "explicit" forces
  std::string tangentialLubrication = "surface";  ///< eq. 1b on the "surface" sliding velocity, the "centres'" or "none"
  bool lubricationTorque = true;   ///< the tangential lubrication's torque on both spheres
  // [model]
  std::string preset;              ///< a named set of the settings above ("" : none; see presets())
  // [run]
  double strain = 5.0;             ///< total strain [-]
  double transientStrain = 1.0;    ///< strain discarded before averaging [-]
  double dtSafety = 0.1;           ///< time step safety factor (see Integrator.hpp) [-]
  double sampleStrain = 0.005;     ///< strain between stress samples [-]
  double checkpointStrain = 0.5;   ///< strain between checkpoints (0: none) [-]
  double snapshotStrain = 0.0;     ///< strain between particle snapshots (0: final only) [-]
  double correlationDisplacement = 0.5;  ///< mean displacement by the mean flow over one eq. 5 window [d]
  std::int64_t threads = 0;        ///< OpenMP threads (0: all) [-]
  std::string output = "demShear-run";  ///< output folder

  /// Where each value came from: "file:line: table.key" or "--flag"
  std::map<std::string, std::string> source;

  /// Read a TOML file; unknown tables or keys are errors, except the
  /// tables named in `otherTables` (read by someone else, e.g. [sweep]).
  void readToml(const std::string& path, const std::vector<std::string>& otherTables = {});
  /// Set what `preset` names (after the file and the flags are read); a key
  /// set explicitly to another value than the preset's is refused.
  void applyPreset();
  /// Check every value; throws ConfigError naming the source.
  void validate() const;
  /// Stable text of the settings a restart must share with its checkpoint
  /// ("key=value key=value ...")
  std::string fingerprint() const;
  /// Those a finished run's results depend on, for a sweep to reuse a point
  /// (fingerprint's, the total strain and what is averaged, not the
  /// checkpoint cadence)
  std::string resultsFingerprint() const;
};

/// One setting of RunConfig (exactly one of the member pointers is set)
struct Setting {
  const char* table;   ///< TOML table
  const char* key;     ///< TOML key
  const char* name;    ///< its name in RunConfig::source, presets and fingerprints
  const char* flag;    ///< demShear run's flag, or nullptr (file only)
  double RunConfig::*real = nullptr;
  std::int64_t RunConfig::*integer = nullptr;
  bool RunConfig::*boolean = nullptr;
  std::string RunConfig::*text = nullptr;
  const char* help = "";
  bool restart = true;   ///< a restart must keep it
  bool results = true;   ///< a finished point's results depend on it
  std::vector<std::string> choices = {};  ///< the values a text setting allows

  /// The value as text (numbers with 17 digits: read back exactly; fewer for people)
  std::string value(const RunConfig& c, int digits = 17) const;
  /// Set from text (a flag's argument, a preset's value), read as the TOML
  /// value it spells: the literals the file accepts (0.5, 1e-3, 2_000,
  /// true), no others; a wrong type throws ConfigError naming `where`
  void set(RunConfig& c, const std::string& text, const std::string& where) const;
};
/// Every setting, in the order of the TOML tables
const std::vector<Setting>& settings();

/// A named model: the settings it fixes (key as in RunConfig::source, value as text)
struct Preset {
  const char* name;
  const char* description;
  std::vector<std::pair<const char*, const char*>> settings;
};
const std::vector<Preset>& presets();

struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace demShear
