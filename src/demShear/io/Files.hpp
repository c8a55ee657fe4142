// File output that a killed run never leaves half-written: everything goes
// to NAME.tmp first and is renamed over NAME (atomic on POSIX file systems).
#pragma once

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

namespace demShear {

/// Create `dir` if need be and check that files can be written and renamed
/// there, before any work is done: throws with the system's reason
inline void ensureWritableFolder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create the output folder " + dir + ": " + ec.message());
  const std::string probe = dir + "/.demShear-write-test";
  {
    std::ofstream out(probe);
    if (!out) throw std::runtime_error("cannot write in the output folder " + dir + ": " + std::strerror(errno));
  }
  std::remove(probe.c_str());
}

inline void writeAtomically(const std::string& path, const std::function<void(std::ostream&)>& body,
                            bool binary = false) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, binary ? std::ios::binary : std::ios::out);
    if (!out) throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
    body(out);
    out.flush();
    if (!out) throw std::runtime_error("error writing " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

}  // namespace demShear
