#include "Config.hpp"

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <toml++/toml.h>

namespace demShear {

namespace {

std::string where(const toml::node& n, const std::string& path, const std::string& key) {
  std::ostringstream s;
  s << path << ":" << n.source().begin.line << ": " << key;
  return s.str();
}

// What a setting's value must be, for messages
const char* kind(const Setting& k) {
  return k.real ? "a number" : k.integer ? "an integer" : k.boolean ? "true or false" : "a string";
}

// The one conversion of a TOML value into a setting, for the file's nodes
// and for a flag's or preset's text alike (Setting::set reads that text as
// the TOML value it spells); false when the value is not of the setting's kind
bool assign(const Setting& k, RunConfig& c, const toml::node& node) {
  if (k.real) {
    const auto v = node.value<double>();
    if (v) c.*k.real = *v;
    return bool(v);
  }
  if (k.integer) {
    const auto v = node.value<std::int64_t>();
    if (v && node.is_integer()) c.*k.integer = *v;
    return v && node.is_integer();
  }
  if (k.boolean) {
    const auto v = node.value<bool>();
    if (v) c.*k.boolean = *v;
    return bool(v);
  }
  const auto v = node.value<std::string>();
  if (v) c.*k.text = *v;
  return bool(v);
}

}  // namespace

void RunConfig::readToml(const std::string& path, const std::vector<std::string>& otherTables) {
  if (std::filesystem::is_directory(path)) throw ConfigError(path + ": is a folder, not a TOML settings file");
  if (!std::filesystem::exists(path)) throw ConfigError(path + ": no such file");
  toml::table t;
  try {
    t = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << path << ":" << e.source().begin.line << ": " << e.description();
    throw ConfigError(s.str());
  }

  for (const auto& [tname, tnode] : t) {
    const std::string table(tname.str());
    bool other = false;
    for (const auto& o : otherTables) other = other || o == table;
    if (other) continue;
    const toml::table* sub = tnode.as_table();
    bool knownTable = false;
    for (const Setting& k : settings()) knownTable = knownTable || table == k.table;
    if (!sub || !knownTable)
      throw ConfigError(where(tnode, path, table) +
                        ": unknown table (allowed: [system], [flow], [contact], [lubrication], [model], [run])");
    for (const auto& [kname, node] : *sub) {
      const std::string key(kname.str());
      const Setting* found = nullptr;
      std::string allowed;
      for (const Setting& k : settings()) {
        if (table != k.table) continue;
        allowed += std::string(allowed.empty() ? "" : ", ") + k.key;
        if (key == k.key) found = &k;
      }
      const std::string full = table + "." + key;
      if (!found) throw ConfigError(where(node, path, full) + ": unknown key (allowed in [" + table + "]: " + allowed + ")");
      if (!assign(*found, *this, node)) throw ConfigError(where(node, path, full) + ": must be " + kind(*found));
      source[found->name] = where(node, path, full);
    }
  }
}

void RunConfig::validate() const {
  auto src = [this](const std::string& key, const std::string& flag) {
    auto it = source.find(key);
    return it != source.end() ? it->second : flag + " (default)";
  };
  auto check = [&](bool ok, const std::string& key, const std::string& flag, const std::string& rule,
                   double value) {
    if (!ok) {
      std::ostringstream s;
      s << src(key, flag) << " " << rule << ", got " << value;
      throw ConfigError(s.str());
    }
  };
  check(phi > 0.0 && phi < 0.74, "phi", "--phi",
        "must lie in (0, 0.74): no packing of spheres is denser than 0.74", phi);
  check(particles >= 2, "particles", "--particles", "must be >= 2", double(particles));
  check(sizeRatio >= 1.0, "sizeRatio", "sizeRatio", "must be >= 1", sizeRatio);
  check(gammaDotHat > 0.0 && gammaDotHat <= 1.0, "gammaDotHat", "--gamma-dot-hat",
        "must lie in (0, 1]: at gammaDotHat = 1 a contact is sheared by a diameter in its own relaxation time, "
        "the overlaps are of the order of the particles (the paper's soft limit); beyond it the linear-spring "
        "model has no meaning",
        gammaDotHat);
  check(etaHat >= 0.0, "etaHat", "--eta-hat", "must be >= 0", etaHat);
  check(friction >= 0.0, "friction", "--friction", "must be >= 0", friction);
  check(ktOverKn >= 0.0, "ktOverKn", "ktOverKn", "must be >= 0", ktOverKn);
  check(hInner > 0.0, "hInner", "hInner", "must be > 0", hInner);
  check(hOuter > hInner, "hOuter", "hOuter", "must exceed hInner", hOuter);
  check(strain > 0.0, "strain", "--strain", "must be > 0", strain);
  check(transientStrain >= 0.0 && transientStrain < strain, "transientStrain", "transientStrain",
        "must lie in [0, strain)", transientStrain);
  for (const Setting& k : settings()) {  // the text settings' choices
    if (!k.text || k.choices.empty()) continue;
    const std::string& v = this->*(k.text);
    bool ok = false;
    std::string list;
    for (std::size_t c = 0; c < k.choices.size(); ++c) {
      ok = ok || v == k.choices[c];
      list += (c == 0 ? "" : c + 1 == k.choices.size() ? " or " : ", ") + ("\"" + k.choices[c] + "\"");
    }
    if (!ok)
      throw ConfigError(src(k.name, k.flag ? k.flag : std::string(k.table) + "." + k.key) + " must be " + list +
                        ", got \"" + v + "\"");
  }
  if (!preset.empty()) {
    bool known = false;
    std::string names;
    for (const Preset& m : presets()) {
      known = known || preset == m.name;
      names += std::string(names.empty() ? "" : ", ") + "\"" + m.name + "\"";
    }
    if (!known) throw ConfigError(src("preset", "--preset") + " must be one of " + names + ", got \"" + preset + "\"");
  }
  check(dtSafety > 0.0 && dtSafety <= 1.0, "dtSafety", "dtSafety", "must lie in (0, 1]", dtSafety);
  check(sampleStrain > 0.0, "sampleStrain", "sampleStrain", "must be > 0", sampleStrain);
  // the averages need samples, and a block error needs ten of them
  check((strain - transientStrain) / sampleStrain >= 10.0 - 1e-9, "sampleStrain", "sampleStrain",
        "leaves fewer than 10 samples in the averaged strain (strain - transientStrain = " +
            std::to_string(strain - transientStrain) + "): lower it, or average over more strain",
        sampleStrain);
  check(checkpointStrain >= 0.0, "checkpointStrain", "checkpointStrain", "must be >= 0", checkpointStrain);
  check(correlationDisplacement > 0.0, "correlationDisplacement", "correlationDisplacement", "must be > 0",
        correlationDisplacement);
  check(snapshotStrain >= 0.0, "snapshotStrain", "snapshotStrain", "must be >= 0", snapshotStrain);
  check(threads >= 0, "threads", "--threads", "must be >= 0", double(threads));
}

std::string Setting::value(const RunConfig& c, int digits) const {
  std::ostringstream s;
  s.precision(digits);
  if (real) s << c.*real;
  else if (integer) s << c.*integer;
  else if (boolean) s << (c.*boolean ? "true" : "false");
  else s << c.*text;
  return s.str();
}

void Setting::set(RunConfig& c, const std::string& t, const std::string& where) const {
  if (text) {  // the text as it is (a TOML string would need quotes)
    c.*text = t;
    return;
  }
  // the flag's text as the TOML value it spells: the same literals as the file
  bool ok = false;
  try {
    const toml::table v = toml::parse("v = " + t);
    ok = v.size() == 1 && v.get("v") && assign(*this, c, *v.get("v"));
  } catch (const toml::parse_error&) {
  }
  if (!ok) throw ConfigError(where + " must be " + kind(*this) + ", got " + t);
}

const std::vector<Setting>& settings() {
  using R = RunConfig;
  // one builder for every kind: the member pointer's type says which it is
  auto make = [](const char* table, const char* key, const char* name, const char* flag, auto R::*m,
                 const char* help, bool restart = true, bool results = true) {
    Setting s{table, key, name, flag};
    using T = std::remove_reference_t<decltype(std::declval<R&>().*m)>;
    if constexpr (std::is_same_v<T, double>) s.real = m;
    else if constexpr (std::is_same_v<T, std::int64_t>) s.integer = m;
    else if constexpr (std::is_same_v<T, bool>) s.boolean = m;
    else s.text = m;
    s.help = help;
    s.restart = restart;
    s.results = results;
    return s;
  };
  auto t = [&make](const char* table, const char* key, const char* name, const char* flag, std::string R::*m,
                   const char* help, std::vector<std::string> choices, bool restart = true, bool results = true) {
    Setting s = make(table, key, name, flag, m, help, restart, results);
    s.choices = std::move(choices);
    return s;
  };
  static const std::vector<Setting> all = {
      make("system", "phi", "phi", "--phi", &R::phi, "solid volume fraction"),
      make("system", "particles", "particles", "--particles", &R::particles, "number of spheres"),
      make("system", "sizeRatio", "sizeRatio", nullptr, &R::sizeRatio, "large/small diameter (equal volumes of each)"),
      make("system", "seed", "seed", "--seed", &R::seed, "seed of the initial state"),
      make("flow", "gammaDotHat", "gammaDotHat", "--gamma-dot-hat", &R::gammaDotHat,
        "shear rate gammaDot sqrt(rho d^3/kn)"),
      make("flow", "etaHat", "etaHat", "--eta-hat", &R::etaHat, "fluid viscosity etaF/sqrt(kn rho d)"),
      make("contact", "friction", "friction", "--friction", &R::friction, "Coulomb friction mu_p"),
      make("contact", "ktOverKn", "ktOverKn", nullptr, &R::ktOverKn, "tangential/normal contact stiffness"),
      make("lubrication", "enabled", "lubrication", nullptr, &R::lubrication,
        "lubrication forces (--no-lubrication: a dry granular run)"),
      make("lubrication", "hInner", "hInner", nullptr, &R::hInner, "inner cut-off of the gap / d_ij"),
      make("lubrication", "hOuter", "hOuter", nullptr, &R::hOuter, "outer cut-off of the gap / d_ij"),
      t("lubrication", "normal", "normalLubrication", "--normal-lubrication", &R::normalLubrication,
        "eq. 1a as pairwise exact \"implicit\" dampers (allows a 10x larger dt) or \"explicit\" forces",
        {"implicit", "explicit"}),
      t("lubrication", "tangential", "tangentialLubrication", "--tangential-lubrication", &R::tangentialLubrication,
        "eq. 1b on the surfaces' \"surface\" sliding velocity, the \"centres\"' relative velocity, or \"none\"",
        {"surface", "centres", "none"}),
      make("lubrication", "torque", "lubricationTorque", "--lubrication-torque", &R::lubricationTorque,
        "true: the tangential lubrication force turns both spheres (-a n x F_t); false: it moves the centres only"),
      t("model", "preset", "preset", "--preset", &R::preset, "a named model that sets the settings it names", {}),
      make("run", "strain", "strain", "--strain", &R::strain, "total strain", false, true),
      make("run", "transientStrain", "transientStrain", "--transient-strain", &R::transientStrain,
        "strain left out of the averages", false, true),
      make("run", "dtSafety", "dtSafety", nullptr, &R::dtSafety, "time step safety factor (Integrator.hpp)"),
      make("run", "sampleStrain", "sampleStrain", nullptr, &R::sampleStrain, "strain between stress samples"),
      make("run", "checkpointStrain", "checkpointStrain", nullptr, &R::checkpointStrain,
        "strain between checkpoints (0: none)", true, false),
      make("run", "snapshotStrain", "snapshotStrain", nullptr, &R::snapshotStrain,
        "strain between particle snapshots (0: the final one only)", false, false),
      make("run", "correlationDisplacement", "correlationDisplacement", nullptr, &R::correlationDisplacement,
        "mean displacement by the mean flow over one velocity-correlation window [d]"),
      make("run", "threads", "threads", "--threads", &R::threads, "OpenMP threads (0: all)", false, false),
      t("run", "output", "output", "--output", &R::output, "output folder", {}, false, false),
  };
  return all;
}

std::string RunConfig::fingerprint() const {
  std::string s;
  for (const Setting& k : settings())
    if (k.restart) s += (s.empty() ? "" : " ") + std::string(k.name) + "=" + k.value(*this);
  return s;
}

std::string RunConfig::resultsFingerprint() const {
  std::string s;
  for (const Setting& k : settings())
    if (k.results) s += (s.empty() ? "" : " ") + std::string(k.name) + "=" + k.value(*this);
  return s;
}

const std::vector<Preset>& presets() {
  // The paper's model as we read it: the reading of eq. 1b closest to Table I's
  // viscous regime in tutorials/demShear/reproduction (1.1-1.6x its eta_s,
  // fluid-dominated; the default reading is 2-6x): its README has the numbers
  static const std::vector<Preset> all = {
      {"NessSun2015",
       "the paper's model as we read it: eq. 1b on the surfaces' sliding velocity, its force without a torque",
       // a model of the lubrication: a dry run (--no-lubrication) contradicts it
       {{"lubrication", "true"}, {"tangentialLubrication", "surface"}, {"lubricationTorque", "false"}}},
  };
  return all;
}

void RunConfig::applyPreset() {
  if (preset.empty()) return;
  const Preset* m = nullptr;
  for (const Preset& q : presets())
    if (preset == q.name) m = &q;
  if (!m) return;  // validate() names the allowed ones
  const std::string by = source.count("preset") ? source.at("preset") : "--preset";
  for (const auto& [key, value] : m->settings) {
    const Setting* k = nullptr;
    for (const Setting& q : settings())
      if (std::string(q.name) == key) k = &q;
    if (!k) throw std::logic_error("preset " + preset + " sets an unknown key " + key);
    const std::string now = k->value(*this), v(value);
    auto it = source.find(key);
    if (it != source.end() && now != v)
      throw ConfigError(it->second + " = " + now + " contradicts " + by + " \"" + preset + "\", which sets " + key +
                        " = " + v + ": remove one of the two");
    k->set(*this, v, by);
    if (it == source.end()) source[key] = by + " \"" + preset + "\"";
  }
}

}  // namespace demShear
