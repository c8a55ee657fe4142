// Run settings: presets and the readings of eq. 1b, from TOML files and flags.
#include <gtest/gtest.h>

#include <filesystem>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "io/Config.hpp"

using namespace demShear;

namespace {

std::string writeToml(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(RunConfig c) {
  try {
    c.applyPreset();
    c.validate();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Config, PresetSetsTheReadingOfEquation1b) {
  RunConfig c;
  c.preset = "NessSun2015";
  c.source["preset"] = "--preset";
  c.applyPreset();
  c.validate();
  EXPECT_EQ(c.tangentialLubrication, "surface");
  EXPECT_FALSE(c.lubricationTorque);
  // the settings say where they came from
  EXPECT_NE(c.source.at("lubricationTorque").find("NessSun2015"), std::string::npos);
  // and the fingerprint of a checkpoint sees them
  RunConfig plain;
  EXPECT_NE(c.fingerprint(), plain.fingerprint());
}

TEST(Config, PresetContradictedByAnExplicitKeyIsRefused) {
  const std::string path = writeToml("demShearPresetClash.toml",
                                     "[model]\npreset = \"NessSun2015\"\n[lubrication]\ntorque = true\n");
  RunConfig c;
  c.readToml(path);
  const std::string e = errorOf(c);
  EXPECT_NE(e.find("demShearPresetClash.toml:4: lubrication.torque = true contradicts"), std::string::npos) << e;
  EXPECT_NE(e.find("demShearPresetClash.toml:2: model.preset \"NessSun2015\""), std::string::npos) << e;
  // the same value as the preset's is no contradiction
  const std::string same = writeToml("demShearPresetSame.toml",
                                     "[model]\npreset = \"NessSun2015\"\n[lubrication]\ntorque = false\n");
  RunConfig d;
  d.readToml(same);
  EXPECT_EQ(errorOf(d), "");
}

TEST(Config, UnknownPresetAndReadingAreRefusedWithTheAllowedOnes) {
  RunConfig c;
  c.preset = "Ness2015";
  c.source["preset"] = "--preset";
  const std::string e = errorOf(c);
  EXPECT_NE(e.find("--preset must be one of \"NessSun2015\", got \"Ness2015\""), std::string::npos) << e;
  const std::string path = writeToml("demShearBadTangential.toml", "[lubrication]\ntangential = \"centre\"\n");
  RunConfig d;
  d.readToml(path);
  const std::string f = errorOf(d);
  EXPECT_NE(f.find("demShearBadTangential.toml:2: lubrication.tangential must be \"surface\", \"centres\" or \"none\""),
            std::string::npos)
      << f;
}

// src/demShear/README.md's settings block says what settings() says: every
// setting with its table and default, and nothing else
TEST(Config, ReadmeSettingsBlockAgreesWithTheTable) {
  std::ifstream in(SVM_SOURCE_DIR "/src/demShear/README.md");
  ASSERT_TRUE(in) << "cannot read src/demShear/README.md";
  std::string line, table;
  bool inBlock = false;
  std::map<std::string, std::string> documented;  // table.key -> default text
  while (std::getline(in, line)) {
    if (line.rfind("```toml", 0) == 0) { inBlock = true; continue; }
    if (inBlock && line.rfind("```", 0) == 0) break;
    if (!inBlock) continue;
    const std::string body = line.substr(0, line.find('#'));
    std::size_t at = 0;
    if (body.size() > 0 && body[0] == '[') {
      table = body.substr(1, body.find(']') - 1);
      at = body.find(']') + 1;
    }
    std::stringstream s(body.substr(at));
    for (std::string entry; std::getline(s, entry, ',');) {
      const auto eq = entry.find('=');
      if (eq == std::string::npos) continue;
      auto trim = [](std::string x) {
        x.erase(0, x.find_first_not_of(" \t"));
        x.erase(x.find_last_not_of(" \t") + 1);
        return x;
      };
      documented[table + "." + trim(entry.substr(0, eq))] = trim(entry.substr(eq + 1));
    }
  }
  const RunConfig defaults;
  for (const Setting& k : settings()) {
    const std::string full = std::string(k.table) + "." + k.key;
    auto it = documented.find(full);
    ASSERT_NE(it, documented.end()) << full << " is not in the README's settings block";
    std::string v = it->second;
    if (k.text) {
      ASSERT_GE(v.size(), 2u) << full;
      EXPECT_EQ(v.substr(1, v.size() - 2), defaults.*(k.text)) << full;
    } else if (k.boolean) {
      EXPECT_EQ(v, k.value(defaults)) << full;
    } else {
      EXPECT_NEAR(std::stod(v), std::stod(k.value(defaults)), 1e-4 * std::fabs(std::stod(k.value(defaults))) + 1e-12)
          << full << ": README " << v;
    }
    documented.erase(it);
  }
  for (const auto& [key, value] : documented) ADD_FAILURE() << key << " is in the README but not a setting";
}

// A flag's text means what the same literal means in the file: Setting::set
// reads it as a TOML value, so both accept and refuse the same things
TEST(Config, FlagsAndTheFileReadTheSameLiterals) {
  const Setting* phi = nullptr;
  const Setting* particles = nullptr;
  const Setting* torque = nullptr;
  for (const Setting& k : settings()) {
    if (std::string(k.name) == "phi") phi = &k;
    if (std::string(k.name) == "particles") particles = &k;
    if (std::string(k.name) == "lubricationTorque") torque = &k;
  }
  ASSERT_TRUE(phi && particles && torque);
  struct Case {
    const Setting* k;
    const char* literal;
  };
  const Case cases[] = {{phi, "0.56"},      {phi, "5.6e-1"},     {phi, "+0.56"}, {phi, "1"},
                        {phi, "0.5.6"},     {phi, "yes"},        {particles, "2_000"},
                        {particles, "2000"}, {particles, "2e3"}, {particles, "20.5"},
                        {torque, "true"},   {torque, "false"},   {torque, "yes"}, {torque, "1"}};
  for (const Case& t : cases) {
    RunConfig fromFile, fromFlag;
    bool fileOk = true, flagOk = true;
    try {
      fromFile.readToml(writeToml("literal.toml", std::string("[") + t.k->table + "]\n" + t.k->key + " = " +
                                                      t.literal + "\n"));
    } catch (const ConfigError&) {
      fileOk = false;
    }
    try {
      t.k->set(fromFlag, t.literal, t.k->flag ? t.k->flag : t.k->name);
    } catch (const ConfigError& e) {
      flagOk = false;
      EXPECT_NE(std::string(e.what()).find(std::string("got ") + t.literal), std::string::npos) << e.what();
    }
    EXPECT_EQ(fileOk, flagOk) << t.k->name << " = " << t.literal;
    if (fileOk && flagOk) {
      EXPECT_EQ(t.k->value(fromFile), t.k->value(fromFlag)) << t.k->name << " = " << t.literal;
    }
  }
}
