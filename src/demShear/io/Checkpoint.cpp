// A run's checkpoint: every byte of the state a restart needs, in one
// binary file with a format tag and a checksum (Simulation::writeCheckpoint,
// Simulation::restart); written whole or not at all (writeAtomically).
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "Simulation.hpp"
#include "io/Files.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace demShear {

namespace {

// 4: damper slabs by the lower sphere of each pair (two colours)
// 5: samples and pair sums carry the dissipation and the mean spin
// 6: three readings of the radial distributions; correlation windows back to back
// 7: the list-build count, and a checksum of every byte at the end
// 8: eq. 5 without the rattlers, and the rattlers' shares
const char kMagic[] = "demShear-checkpoint-8";

/// 64-bit FNV-1a of a byte range
std::uint64_t checksum(const char* data, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t k = 0; k < n; ++k) {
    h ^= static_cast<unsigned char>(data[k]);
    h *= 1099511628211ull;
  }
  return h;
}

template <class T>
void put(std::ostream& o, const T& v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
void get(std::istream& i, T& v) {
  i.read(reinterpret_cast<char*>(&v), sizeof v);
  if (!i) throw std::runtime_error("checkpoint is truncated");
}
template <class T>
void putVec(std::ostream& o, const std::vector<T>& v) {
  put(o, std::uint64_t(v.size()));
  o.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(T)));
}
template <class T>
void getVec(std::istream& i, std::vector<T>& v) {
  std::uint64_t n;
  get(i, n);
  v.resize(n);
  i.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T)));
  if (!i) throw std::runtime_error("checkpoint is truncated");
}
void putString(std::ostream& o, const std::string& s) {
  put(o, std::uint64_t(s.size()));
  o.write(s.data(), std::streamsize(s.size()));
}
std::string getString(std::istream& i) {
  std::uint64_t n;
  get(i, n);
  if (n > (1u << 20)) throw std::runtime_error("not a demShear checkpoint");
  std::string s(n, '\0');
  i.read(&s[0], std::streamsize(n));
  return s;
}

// The two directions of Simulation::visitCheckpoint: the same calls write
// or read the same bytes
struct CheckpointWriter {
  std::ostream& o;
  template <class T>
  void value(const T& v) { put(o, v); }
  template <class T>
  void vector(const std::vector<T>& v) { putVec(o, v); }
  void dampers(const ForceField& ff) { putVec(o, ff.packDampers()); }
};
struct CheckpointReader {
  std::istream& i;
  template <class T>
  void value(T& v) { get(i, v); }
  template <class T>
  void vector(std::vector<T>& v) { getVec(i, v); }
  void dampers(ForceField& ff) {
    std::vector<double> d;
    getVec(i, d);
    ff.unpackDampers(d);
  }
};

}  // namespace

// Format 8 (kMagic): after the magic, the fingerprint and the thread count,
// these fields in this order. A field added here changes the format: bump
// kMagic and say what it added in its history above.
template <class Self, class IO>
void Simulation::visitCheckpoint(Self& s, IO& io) {
  io.value(s.step_);
  io.value(s.box_.strain);
  io.value(s.box_.L);
  io.value(s.integ_.dt);
  for (auto* v : Particles::stateFieldsOf(s.p_)) io.vector(*v);
  io.vector(s.list_.rowStart);
  io.vector(s.list_.partner);
  io.vector(s.list_.margin);
  io.vector(s.list_.range2);
  io.vector(s.list_.workStart);
  for (auto* v : {&s.list_.hx, &s.list_.hy, &s.list_.hz}) io.vector(*v);
  for (auto* v : {&s.ff_.fx, &s.ff_.fy, &s.ff_.fz, &s.ff_.tx, &s.ff_.ty, &s.ff_.tz}) io.vector(*v);
  io.dampers(s.ff_);
  io.value(s.lastSums_);
  io.vector(s.samples_);  // its length, then the samples: as written one by one before
  io.vector(s.vbar_);
  io.value(s.vbarSamples_);
  io.vector(s.corrSum_);
  io.vector(s.corrPairs_);
  io.vector(s.windowXi_);
  io.vector(s.corrSumNoRattlers_);
  io.vector(s.rattlerSums_);
  io.value(s.list_.builds);
}

void Simulation::writeCheckpoint(const std::string& path) const {
  // the body, then its checksum (a restart refuses a file whose bytes changed)
  std::ostringstream body(std::ios::binary);
  {
    std::ostream& o = body;
    putString(o, kMagic);
    putString(o, cfg_.fingerprint());
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    put(o, threads);
    CheckpointWriter w{o};
    visitCheckpoint(*this, w);
  }
  const std::string bytes = body.str();
  const std::uint64_t sum = checksum(bytes.data(), bytes.size());
  writeAtomically(
      path,
      [&](std::ostream& o) {
        o.write(bytes.data(), std::streamsize(bytes.size()));
        put(o, sum);
      },
      true);
}

void Simulation::restart(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ConfigError("--restart " + path + ": cannot read the file");
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  std::istringstream in(bytes, std::ios::binary);
  try {
    const std::string magic = getString(in);
    const std::string family = "demShear-checkpoint-";
    if (magic != kMagic) {
      if (magic.compare(0, family.size(), family) == 0)
        throw ConfigError("--restart " + path + " was written by another version of demShear (checkpoint format " +
                          magic.substr(family.size()) + "; this version reads format " +
                          std::string(kMagic).substr(family.size()) + "): run the point again from the start");
      throw std::runtime_error("not a demShear checkpoint");
    }
    // every byte as written: the body's checksum in its last 8 bytes
    std::uint64_t stored = 0;
    if (bytes.size() < sizeof stored) throw std::runtime_error("checkpoint is truncated");
    std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
    if (stored != checksum(bytes.data(), bytes.size() - sizeof stored))
      throw ConfigError("--restart " + path +
                        ": the checksum does not match: the file was changed or damaged since demShear wrote it; "
                        "run the point again from the start");
    const std::string fp = getString(in);
    if (fp != cfg_.fingerprint())
      throw ConfigError("--restart " + path + " was written by a run with other settings:\n  file: " + fp +
                        "\n  now:  " + cfg_.fingerprint());
    int threads;
    get(in, threads);
    int now = 1;
#ifdef _OPENMP
    now = omp_get_max_threads();
#endif
    if (threads != now)
      std::fprintf(stderr,
                   "demShear: warning: the checkpoint was written with %d threads, this run has %d: "
                   "the result will equal the uninterrupted run only to round-off\n",
                   threads, now);
    p_.resize(0);
    CheckpointReader r{in};
    visitCheckpoint(*this, r);
    const std::size_t n = p_.x.size();
    for (auto* v : {&p_.mass, &p_.inertia, &p_.invMass, &p_.invInertia}) v->resize(n);
    for (std::size_t i = 0; i < n; ++i) p_.setRadius(i, p_.radius[i]);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw ConfigError("--restart " + path + ": " + e.what());
  }
  configureList();
  list_.markBuilt(p_, box_);
  setIntervals();
  if (box_.strain >= cfg_.strain - 1e-12)
    throw ConfigError("--restart " + path + " is at strain " + std::to_string(box_.strain) +
                      ", at or past this run's strain " + std::to_string(cfg_.strain) +
                      ": give a larger --strain to continue it");
}

}  // namespace demShear
