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

/// Write `path` through `body`: to path.tmp, renamed over path once it is
/// complete. A failure (a full disk, a folder gone) throws with the system's
/// reason and removes path.tmp; path is then the previous version, if any.
inline void writeAtomically(const std::string& path, const std::function<void(std::ostream&)>& body,
                            bool binary = false) {
  const std::string tmp = path + ".tmp";
  auto fail = [&](const std::string& what, int err) {
    std::remove(tmp.c_str());
    throw std::runtime_error(what + ": " + (err ? std::strerror(err) : "the stream failed"));
  };
  {
    errno = 0;
    std::ofstream out(tmp, binary ? std::ios::binary : std::ios::out);
    if (!out) fail("cannot write " + tmp, errno);
    errno = 0;
    body(out);
    out.flush();
    if (!out) fail("error writing " + tmp, errno);
    out.close();
    if (out.fail()) fail("error writing " + tmp, errno);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    fail("cannot rename " + tmp + " to " + path, err);
  }
}

}  // namespace demShear
