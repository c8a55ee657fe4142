// writeAtomically (src/demShear/io/Files.hpp) on a full disk: the temporary
// file is a link to /dev/full, whose writes fail with ENOSPC. The error must
// say so, the temporary must be gone and the previous file untouched.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "io/Files.hpp"

namespace fs = std::filesystem;

TEST(Files, AFullDiskNamesTheReasonAndLeavesNoTemporary) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const fs::path dir = fs::temp_directory_path() / ("demShearFullDisk" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "summary.json").string();
  { std::ofstream(path) << "previous\n"; }
  fs::create_symlink("/dev/full", path + ".tmp");
  std::string message;
  try {
    demShear::writeAtomically(path, [](std::ostream& o) {
      for (int k = 0; k < 100000; ++k) o << "a line that fills the buffer\n";
    });
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("error writing " + path + ".tmp"), std::string::npos) << message;
  EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(fs::symlink_status(path + ".tmp"))) << "the temporary stayed";
  std::ifstream in(path);
  std::stringstream was;
  was << in.rdbuf();
  EXPECT_EQ(was.str(), "previous\n");
  fs::remove_all(dir);
}
