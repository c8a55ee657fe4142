#include "Config.hpp"

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

namespace demShear {

namespace {

std::string where(const toml::node& n, const std::string& path, const std::string& key) {
  std::ostringstream s;
  s << path << ":" << n.source().begin.line << ": " << key;
  return s.str();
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

  // every known key: its table, type and member
  struct Key {
    const char* table;
    const char* key;
    char kind;  // d: double, i: integer, b: bool, s: string
    void* member;
    const char* name = nullptr;  ///< its name in `source` and in messages, if not the key
  };
  const Key keys[] = {
      {"system", "phi", 'd', &phi},
      {"system", "particles", 'i', &particles},
      {"system", "sizeRatio", 'd', &sizeRatio},
      {"system", "seed", 'i', &seed},
      {"flow", "gammaDotHat", 'd', &gammaDotHat},
      {"flow", "etaHat", 'd', &etaHat},
      {"contact", "friction", 'd', &friction},
      {"contact", "ktOverKn", 'd', &ktOverKn},
      {"lubrication", "enabled", 'b', &lubrication, "lubrication"},
      {"lubrication", "hInner", 'd', &hInner},
      {"lubrication", "hOuter", 'd', &hOuter},
      {"lubrication", "normal", 's', &normalLubrication, "normalLubrication"},
      {"lubrication", "tangential", 's', &tangentialLubrication, "tangentialLubrication"},
      {"lubrication", "torque", 'b', &lubricationTorque, "lubricationTorque"},
      {"model", "preset", 's', &preset},
      {"run", "strain", 'd', &strain},
      {"run", "transientStrain", 'd', &transientStrain},
      {"run", "dtSafety", 'd', &dtSafety},
      {"run", "sampleStrain", 'd', &sampleStrain},
      {"run", "checkpointStrain", 'd', &checkpointStrain},
      {"run", "snapshotStrain", 'd', &snapshotStrain},
      {"run", "correlationDisplacement", 'd', &correlationDisplacement},
      {"run", "threads", 'i', &threads},
      {"run", "output", 's', &output},
  };

  for (const auto& [tname, tnode] : t) {
    const std::string table(tname.str());
    bool other = false;
    for (const auto& o : otherTables) other = other || o == table;
    if (other) continue;
    const toml::table* sub = tnode.as_table();
    bool knownTable = false;
    for (const Key& k : keys) knownTable = knownTable || table == k.table;
    if (!sub || !knownTable)
      throw ConfigError(where(tnode, path, table) +
                        ": unknown table (allowed: [system], [flow], [contact], [lubrication], [model], [run])");
    for (const auto& [kname, node] : *sub) {
      const std::string key(kname.str());
      const Key* found = nullptr;
      std::string allowed;
      for (const Key& k : keys) {
        if (table != k.table) continue;
        allowed += std::string(allowed.empty() ? "" : ", ") + k.key;
        if (key == k.key) found = &k;
      }
      const std::string full = table + "." + key;
      if (!found) throw ConfigError(where(node, path, full) + ": unknown key (allowed in [" + table + "]: " + allowed + ")");
      switch (found->kind) {
        case 'd': {
          auto v = node.value<double>();
          if (!v) throw ConfigError(where(node, path, full) + ": must be a number");
          *static_cast<double*>(found->member) = *v;
          break;
        }
        case 'i': {
          auto v = node.value<std::int64_t>();
          if (!v || !node.is_integer()) throw ConfigError(where(node, path, full) + ": must be an integer");
          *static_cast<std::int64_t*>(found->member) = *v;
          break;
        }
        case 'b': {
          auto v = node.value<bool>();
          if (!v) throw ConfigError(where(node, path, full) + ": must be true or false");
          *static_cast<bool*>(found->member) = *v;
          break;
        }
        default: {
          auto v = node.value<std::string>();
          if (!v) throw ConfigError(where(node, path, full) + ": must be a string");
          *static_cast<std::string*>(found->member) = *v;
        }
      }
      source[found->name ? found->name : key] = where(node, path, full);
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
  if (normalLubrication != "implicit" && normalLubrication != "explicit")
    throw ConfigError(src("normalLubrication", "--normal-lubrication") +
                      " must be \"implicit\" or \"explicit\", got \"" + normalLubrication + "\"");
  if (tangentialLubrication != "surface" && tangentialLubrication != "centres" && tangentialLubrication != "none")
    throw ConfigError(src("tangentialLubrication", "--tangential-lubrication") +
                      " must be \"surface\", \"centres\" or \"none\", got \"" + tangentialLubrication + "\"");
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
  check(checkpointStrain >= 0.0, "checkpointStrain", "checkpointStrain", "must be >= 0", checkpointStrain);
  check(correlationDisplacement > 0.0, "correlationDisplacement", "correlationDisplacement", "must be > 0",
        correlationDisplacement);
  check(snapshotStrain >= 0.0, "snapshotStrain", "snapshotStrain", "must be >= 0", snapshotStrain);
  check(threads >= 0, "threads", "--threads", "must be >= 0", double(threads));
}

std::string RunConfig::fingerprint() const {
  std::ostringstream s;
  s.precision(17);
  s << "phi=" << phi << " particles=" << particles << " sizeRatio=" << sizeRatio << " seed=" << seed
    << " gammaDotHat=" << gammaDotHat << " etaHat=" << etaHat << " friction=" << friction
    << " ktOverKn=" << ktOverKn << " lubrication=" << lubrication << " hInner=" << hInner
    << " hOuter=" << hOuter << " normalLubrication=" << normalLubrication
    << " tangentialLubrication=" << tangentialLubrication << " lubricationTorque=" << lubricationTorque
    << " preset=" << preset << " dtSafety=" << dtSafety << " sampleStrain=" << sampleStrain
    << " checkpointStrain=" << checkpointStrain << " correlationDisplacement=" << correlationDisplacement;
  return s.str();
}

const std::vector<Preset>& presets() {
  // The paper's model as we read it: what tutorials/demShear/measured/reproduction
  // found to reproduce its viscous regime and Table I (README, "beside the paper")
  static const std::vector<Preset> all = {
      {"NessSun2015",
       "the paper's model as we read it: eq. 1b on the surfaces' sliding velocity, its force without a torque",
       {{"tangentialLubrication", "surface"}, {"lubricationTorque", "false"}}},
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
    const std::string k(key), v(value);
    std::string* text = nullptr;
    bool* flag = nullptr;
    if (k == "tangentialLubrication") text = &tangentialLubrication;
    else if (k == "lubricationTorque") flag = &lubricationTorque;
    else throw std::logic_error("preset " + preset + " sets an unknown key " + k);
    const std::string now = text ? *text : (*flag ? "true" : "false");
    auto it = source.find(k);
    if (it != source.end() && now != v)
      throw ConfigError(it->second + " = " + now + " contradicts " + by + " \"" + preset + "\", which sets " + k +
                        " = " + v + ": remove one of the two");
    if (text) *text = v;
    else *flag = v == "true";
    if (it == source.end()) source[k] = by + " \"" + preset + "\"";
  }
}

}  // namespace demShear
