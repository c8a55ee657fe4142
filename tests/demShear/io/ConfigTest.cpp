// Run settings: presets and the readings of eq. 1b, from TOML files and flags.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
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
