#include "Sweep.hpp"

#include "io/FlowCurveTable.hpp"

#include "Ranks.hpp"

#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <tuple>
#include <toml++/toml.h>

#include "Simulation.hpp"
#include "io/Files.hpp"

namespace demShear {

namespace fs = std::filesystem;

void SweepConfig::readToml(const std::string& path) {
  base.readToml(path, {"sweep"});
  toml::table t;
  try {
    t = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw ConfigError(path + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  const toml::table* s = t["sweep"].as_table();
  if (!s) throw ConfigError(path + ": no [sweep] table (phi, gammaDotHat, etaHat, seeds, output, jobs)");
  auto where = [&](const toml::node& n, const std::string& key) {
    return path + ":" + std::to_string(n.source().begin.line) + ": sweep." + key;
  };
  auto numbers = [&](const std::string& key, std::vector<double>& out, bool required) {
    const toml::node* n = s->get(key);
    if (!n) {
      if (required) throw ConfigError(path + ": sweep." + key + " is missing (a list of numbers)");
      return;
    }
    const toml::array* a = n->as_array();
    if (!a || a->empty()) throw ConfigError(where(*n, key) + ": must be a non-empty list of numbers");
    out.clear();
    for (const auto& e : *a) {
      auto v = e.value<double>();
      if (!v) throw ConfigError(where(e, key) + ": must be a number");
      out.push_back(*v);
    }
  };
  for (const auto& [k, n] : *s) {
    const std::string key(k.str());
    if (key != "phi" && key != "gammaDotHat" && key != "etaHat" && key != "seeds" && key != "output" &&
        key != "jobs")
      throw ConfigError(where(n, key) + ": unknown key (allowed in [sweep]: phi, gammaDotHat, etaHat, seeds, output, jobs)");
  }
  numbers("phi", phi, true);
  numbers("gammaDotHat", gammaDotHat, true);
  etaHat = {base.etaHat};
  numbers("etaHat", etaHat, false);
  std::vector<double> sd;
  numbers("seeds", sd, false);
  auto once = [&](const std::string& key, const std::vector<double>& v) {
    if (const double* twice = repeatedValue(v)) {
      std::ostringstream m;
      m << where(*s->get(key), key) << ": " << *twice << " is listed twice";
      throw ConfigError(m.str());
    }
  };
  once("phi", phi);
  once("gammaDotHat", gammaDotHat);
  if (s->get("etaHat")) once("etaHat", etaHat);
  if (!sd.empty()) once("seeds", sd);
  if (!sd.empty()) {
    seeds.clear();
    for (double v : sd) seeds.push_back(std::int64_t(v));
  }
  if (auto o = (*s)["output"].value<std::string>()) output = *o;
  if (auto j = (*s)["jobs"].value<std::int64_t>()) jobs = *j;
  if (jobs < 0) throw ConfigError(where(*s->get("jobs"), "jobs") + ": must be >= 0 (0: one point per core)");
  // every point must be valid on its own
  for (double p : phi)
    for (double g : gammaDotHat)
      for (double e : etaHat) {
        RunConfig c = base;
        c.phi = p;
        c.gammaDotHat = g;
        c.etaHat = e;
        c.source["phi"] = c.source["gammaDotHat"] = c.source["etaHat"] = path + ": [sweep] point";
        c.applyPreset();
        c.validate();
      }
}

namespace {

std::string pointName(double phi, double g, double eta, std::int64_t seed) {
  char b[160];
  std::snprintf(b, sizeof b, "phi%.4g_g%.4g_eta%.4g_seed%lld", phi, g, eta, static_cast<long long>(seed));
  return b;
}

/// One state point of a sweep and its folder
struct Point {
  double phi, g, eta;
  std::int64_t seed;
  std::string dir;
};

/// Every (phi, gammaDotHat, etaHat, seed) of the sweep, in the table's order
std::vector<Point> sweepPoints(const SweepConfig& s) {
  std::vector<Point> points;
  for (double p : s.phi)
    for (double g : s.gammaDotHat)
      for (double e : s.etaHat)
        for (std::int64_t seed : s.seeds)
          points.push_back({p, g, e, seed, s.output + "/points/" + pointName(p, g, e, seed)});
  return points;
}

/// Run (or resume, or keep where finished with these settings) this rank's
/// share of the points; throws naming every point that failed, on any rank
void runPoints(const SweepConfig& s, const std::vector<Point>& points, bool progress) {
  fs::create_directories(s.output + "/points");
  // MPI ranks (if any) take the points round robin; within a rank, `jobs`
  // threads take them one after the other. Each point is a one-thread run,
  // so its result does not depend on who ran it.
  const int rank = Ranks::rank(), ranks = Ranks::size();
  std::vector<std::size_t> mine;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (int(k % std::size_t(ranks)) == rank) mine.push_back(k);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  unsigned jobs = s.jobs > 0 ? unsigned(s.jobs) : std::max(1u, cores / unsigned(Ranks::localSize()));
  char who[32] = "";
  if (ranks > 1) std::snprintf(who, sizeof who, " rank %d/%d", rank, ranks);
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex printMutex;
  std::vector<std::string> errors;
  auto worker = [&] {
    for (;;) {
      const std::size_t m = next++;
      if (m >= mine.size()) return;
      const Point& pt = points[mine[m]];
      try {
        RunConfig c = s.base;
        c.phi = pt.phi;
        c.gammaDotHat = pt.g;
        c.etaHat = pt.eta;
        c.seed = pt.seed;
        c.threads = 1;
        c.output = pt.dir;
        c.applyPreset();
        if (!finishedWithTheseSettings(pt.dir, c)) {
          Simulation sim(c);
          if (fs::exists(pt.dir + "/checkpoint.bin"))
            sim.restart(pt.dir + "/checkpoint.bin");
          else
            sim.initialise();
          sim.run(false);
        }
        const std::size_t n = ++done;
        if (progress) {
          std::lock_guard<std::mutex> lock(printMutex);
          std::fprintf(stderr, "sweep%s: %zu/%zu points done (%s)\n", who, n, mine.size(), pt.dir.c_str());
        }
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(printMutex);
        errors.push_back(pt.dir + ": " + e.what());
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < jobs; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  // every rank waits here for the others
  const long failed = Ranks::sumOverRanks(long(errors.size()));
  if (failed > 0) {
    std::string all;
    for (const auto& e : errors) all += "\n  " + e;
    if (errors.empty()) all = " (on other ranks)";
    throw std::runtime_error("sweep" + std::string(who) + ": " + std::to_string(failed) + " points failed:" + all);
  }
}

/// The flow-curve row of a state point from its runs' summaries: the mean
/// over seeds; errors from the seeds' scatter and their own block errors,
/// whichever is larger
std::array<double, flowCurve::Count> flowCurveRow(double phi, double g, double eta,
                                                  const std::vector<nlohmann::json>& runs) {
  const double n = double(runs.size());
  auto mean = [&](auto get) {
    double m = 0;
    for (const auto& j : runs) m += get(j);
    return m / n;
  };
  auto err = [&](auto get, auto getErr) {
    const double m = mean(get);
    double var = 0, own = 0;
    for (const auto& j : runs) {
      var += (get(j) - m) * (get(j) - m);
      const double e = getErr(j);
      own += std::isfinite(e) ? e * e : 0.0;
    }
    // one seed without a block error: not measured, never 0
    if (n < 2 && !(own > 0.0)) return std::nan("");
    const double scatter = n > 1 ? std::sqrt(var / (n - 1) / n) : 0.0;
    return std::max(scatter, std::sqrt(own) / n);
  };
  auto val = [](const nlohmann::json& v) { return v.is_null() ? std::nan("") : v.get<double>(); };
  auto f = [&](const char* a, const char* b) {
    return [=](const nlohmann::json& j) { return val(j[a][b]["mean"]); };
  };
  auto fe = [&](const char* a, const char* b) {
    return [=](const nlohmann::json& j) { return val(j[a][b]["error"]); };
  };
  const double sT = mean(f("sigmaXYHat", "total")), pT = mean(f("PHat", "total"));
  auto scalar = [&](const char* a) { return mean([=](const nlohmann::json& j) { return val(j[a]); }); };
  auto meanOf = [&](const char* a) { return mean([=](const nlohmann::json& j) { return val(j[a]["mean"]); }); };
  using namespace flowCurve;
  std::array<double, Count> row;
  row[Phi] = phi;
  row[GammaDotHat] = g;
  row[EtaHat] = eta;
  row[St] = eta > 0 ? g / eta : std::nan("");
  row[Seeds] = n;
  row[SigmaXY] = sT;
  row[SigmaXYErr] = err(f("sigmaXYHat", "total"), fe("sigmaXYHat", "total"));
  row[SigmaXYContact] = mean(f("sigmaXYHat", "contact"));
  row[SigmaXYFluid] = mean(f("sigmaXYHat", "fluid"));
  row[SigmaXYKinetic] = mean(f("sigmaXYHat", "kinetic"));
  row[P] = pT;
  row[PErr] = err(f("PHat", "total"), fe("PHat", "total"));
  row[PContact] = mean(f("PHat", "contact"));
  row[PFluid] = mean(f("PHat", "fluid"));
  row[PKinetic] = mean(f("PHat", "kinetic"));
  row[Mu] = sT / pT;
  row[EtaS] = eta > 0 ? sT / (eta * g) : std::nan("");
  row[FabricA12Contact] = mean(f("fabricA12", "contact"));
  row[FabricA12Lubrication] = mean(f("fabricA12", "lubrication"));
  row[CorrelationLength] = scalar("correlationLength");
  row[SigmaXYrxFy] = mean(f("sigmaXYHat_rxFy", "total"));
  row[SigmaXYryFx] = mean(f("sigmaXYHat_ryFx", "total"));
  row[CoordinationNumber] = meanOf("coordinationNumber");
  row[SpinOverFlowRotation] = meanOf("spinOverFlowRotation");
  row[DissipationImbalance] = mean(f("dissipation", "imbalance"));
  // the number at a path of keys; NaN where a summary has no such entry
  // (those written before the normal stresses were reported)
  auto at = [&](std::vector<const char*> keys) {
    return [=](const nlohmann::json& j) {
      const nlohmann::json* p = &j;
      for (const char* k : keys) {
        if (!p->contains(k)) return std::nan("");
        p = &(*p)[k];
      }
      return val(*p);
    };
  };
  row[N1] = mean(at({"N1Hat", "total", "mean"}));
  row[N1Err] = err(at({"N1Hat", "total", "mean"}), at({"N1Hat", "total", "error"}));
  row[N1Contact] = mean(at({"N1Hat", "contact", "mean"}));
  row[N1Fluid] = mean(at({"N1Hat", "fluid", "mean"}));
  row[N1Kinetic] = mean(at({"N1Hat", "kinetic", "mean"}));
  row[N2] = mean(at({"N2Hat", "total", "mean"}));
  row[N2Err] = err(at({"N2Hat", "total", "mean"}), at({"N2Hat", "total", "error"}));
  row[N2Contact] = mean(at({"N2Hat", "contact", "mean"}));
  row[N2Fluid] = mean(at({"N2Hat", "fluid", "mean"}));
  row[N2Kinetic] = mean(at({"N2Hat", "kinetic", "mean"}));
  row[Lambda2] = mean(at({"anisotropy", "total", "lambda2", "mean"}));
  row[Lambda2Err] = err(at({"anisotropy", "total", "lambda2", "mean"}), at({"anisotropy", "total", "lambda2", "error"}));
  row[Lambda3] = mean(at({"anisotropy", "total", "lambda3", "mean"}));
  row[Lambda3Err] = err(at({"anisotropy", "total", "lambda3", "mean"}), at({"anisotropy", "total", "lambda3", "error"}));
  return row;
}

}  // namespace

bool finishedWithTheseSettings(const std::string& dir, const RunConfig& c) {
  const std::string path = dir + "/summary.json";
  if (!fs::exists(path)) return false;
  nlohmann::json j;
  try {
    std::ifstream in(path);
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    // written atomically by demShear: whatever broke it, the point runs again
    std::fprintf(stderr, "sweep: %s is not readable JSON (%s): the point runs again\n", path.c_str(), e.what());
    return false;
  }
  const std::string now = c.resultsFingerprint();
  const std::string then = j.contains("settings") && j["settings"].is_string() ? j["settings"].get<std::string>() : "";
  if (then == now) return true;
  // name the settings that differ (the fingerprint is "key=value key=value ...")
  auto split = [](const std::string& f) {
    std::map<std::string, std::string> m;
    std::istringstream in(f);
    for (std::string kv; in >> kv;) {
      const auto eq = kv.find('=');
      if (eq != std::string::npos) m[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
    return m;
  };
  const auto a = split(then), b = split(now);
  std::string diff;
  for (const auto& [k, v] : b) {
    auto it = a.find(k);
    const std::string old = it == a.end() ? "(not recorded)" : it->second;
    if (old != v) diff += "\n    " + k + ": " + old + " there, " + v + " now";
  }
  if (then.empty()) diff = "\n    (the point was run by a demShear that did not record its settings)";
  throw ConfigError(path + " was computed with other settings:" + diff +
                    "\n  use another [sweep] output folder, or remove " + dir + " to run the point again");
}

std::string runSweep(const SweepConfig& s, bool progress) {
  const std::vector<Point> points = sweepPoints(s);
  runPoints(s, points, progress);
  if (Ranks::rank() != 0) return "";  // rank 0 gathers the table
  std::map<std::tuple<double, double, double>, std::vector<nlohmann::json>> groups;
  for (const Point& pt : points) {
    std::ifstream in(pt.dir + "/summary.json");
    nlohmann::json j;
    in >> j;
    groups[{pt.phi, pt.g, pt.eta}].push_back(j);
  }
  const std::string table = s.output + "/flowcurve.csv";
  writeAtomically(table, [&](std::ostream& o) {
    o.precision(10);
    o << flowCurve::header() << "\n";
    for (const auto& [key, runs] : groups) {
      const auto& [phi, g, eta] = key;
      const std::array<double, flowCurve::Count> row = flowCurveRow(phi, g, eta, runs);
      for (std::size_t k = 0; k < flowCurve::Count; ++k) o << (k ? "," : "") << row[k];
      o << "\n";
    }
  });
  return table;
}

}  // namespace demShear
