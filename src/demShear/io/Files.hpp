// File output that a killed run never leaves half-written: everything goes
// to NAME.tmp first and is renamed over NAME (atomic on POSIX file systems).
#pragma once

#include <cstdio>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

namespace demShear {

inline void writeAtomically(const std::string& path, const std::function<void(std::ostream&)>& body,
                            bool binary = false) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, binary ? std::ios::binary : std::ios::out);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    body(out);
    out.flush();
    if (!out) throw std::runtime_error("error writing " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

}  // namespace demShear
