#include "Bench.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "Simulation.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace demShear {

namespace {

struct BenchResult {
  double particleSteps;  ///< particle-steps per second
  double dt;             ///< time step [t0]
  double strainPerHour;  ///< strain per hour of wall time
};

BenchResult benchmark(RunConfig c, long steps, int threads) {
  c.threads = threads;
  c.checkpointStrain = 0.0;
  Simulation sim(c);
  sim.initialise();
  for (int k = 0; k < 200; ++k) sim.step();  // leave the initial transient of the list
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) sim.step();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {double(steps) * double(sim.particles().size()) / s, sim.timeStep(),
          3600.0 * double(steps) * sim.timeStep() * c.gammaDotHat / s};
}

/// Two single-thread runs at once, one on each CPU: what the machine gives
/// two independent workers (faster, slower). A fixed split of the work
/// between two threads waits for the slower CPU: at most twice its speed.
std::pair<double, double> sideBySide(const RunConfig& c, long steps) {
  BenchResult a{0, 0, 0}, b{0, 0, 0};
  std::thread other([&] { b = benchmark(c, steps, 1); });
  a = benchmark(c, steps, 1);
  other.join();
  return {std::max(a.particleSteps, b.particleSteps), std::min(a.particleSteps, b.particleSteps)};
}

/// Synchronisations of an implicit lubricated step on 2 threads: two
/// parallel regions (a fork and a join each), the barrier before each damper
/// sweep, a barrier per colour of each sweep, the barrier before the force
/// reduction (Integrator::step)
constexpr int kSyncsPerStep = 11;

/// What the host gives any 2-thread code that synchronises as often as a
/// demShear step: a fixed amount of arithmetic (no memory traffic, nothing
/// shared) done on 1 thread, then split over 2 threads that meet at a barrier
/// after every `grain` seconds of one-thread work; the speed-up. A virtual
/// CPU that the host takes away for a while stalls the other at the next
/// barrier, which two independent runs side by side do not show.
double synchronisedScaling(double grain) {
  auto work = [](long n, double x) {
    for (long k = 0; k < n; ++k) x = x * 0.9999999 + 1e-7 * std::sqrt(x + double(k));
    return x;
  };
  using clock = std::chrono::steady_clock;
  // grain in units of work, from a short calibration
  long perGrain = 1000;
  for (;;) {
    const auto t0 = clock::now();
    volatile double sink = work(perGrain, 1.0);
    (void)sink;
    if (std::chrono::duration<double>(clock::now() - t0).count() > 2e-3) break;
    perGrain *= 2;
  }
  {
    const auto t0 = clock::now();
    volatile double sink = work(perGrain, 1.0);
    (void)sink;
    perGrain = std::max(2L, long(double(perGrain) * grain / std::chrono::duration<double>(clock::now() - t0).count()));
  }
  const long grains = std::max(10L, long(0.5 / grain));  // about half a second on one thread
  double sink = 0.0;
  auto t0 = clock::now();
  for (long g = 0; g < grains; ++g) sink += work(perGrain, 1.0 + double(g));
  const double one = std::chrono::duration<double>(clock::now() - t0).count();
  t0 = clock::now();
#pragma omp parallel num_threads(2) reduction(+ : sink)
  for (long g = 0; g < grains; ++g) {
    sink += work(perGrain / 2, 1.0 + double(g));
#pragma omp barrier
  }
  const double two = std::chrono::duration<double>(clock::now() - t0).count();
  volatile double keep = sink;  // the work is not optimised away
  (void)keep;
  return one / two;
}

/// The round trip of a cache line between two threads [s] (one writes a
/// flag, the other answers): what every datum written on one CPU and read on
/// the other costs, e.g. the particles near the planes where two threads'
/// halves of the box meet
double cacheLineRoundTrip() {
  struct alignas(64) Flag {
    std::atomic<long> v{0};
  };
  Flag flag;
  const long rounds = 100000;
  std::thread other([&] {
    for (long k = 0; k < rounds; ++k) {
      while (flag.v.load(std::memory_order_acquire) != 2 * k + 1) {
      }
      flag.v.store(2 * k + 2, std::memory_order_release);
    }
  });
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < rounds; ++k) {
    flag.v.store(2 * k + 1, std::memory_order_release);
    while (flag.v.load(std::memory_order_acquire) != 2 * k + 2) {
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  other.join();
  return s / double(rounds);
}

}  // namespace

int benchCommand(long benchSteps, long long benchN, int benchRepeats) {
  // the state point is demShear run's default (RunConfig), N aside
  RunConfig c;
  c.particles = benchN;
  int maxThreads = 1;
#ifdef _OPENMP
  maxThreads = omp_get_num_procs();
#endif
  // Each case is timed `repeats` times, the 1- and 2-thread runs in turn, and
  // the fastest run of each case is reported: on a shared machine other
  // work only ever slows a run down, so the fastest is the closest to
  // what the code costs.
  RunConfig expl = c;
  expl.normalLubrication = "explicit";
  RunConfig dry = c;
  dry.lubrication = false;
  BenchResult lub1{0, 0, 0}, lub2{0, 0, 0}, exp1{0, 0, 0}, dry1{0, 0, 0};
  auto keepFastest = [](BenchResult& best, const BenchResult& r) {
    if (r.particleSteps > best.particleSteps) best = r;
  };
  std::vector<double> ratios;
  std::vector<std::pair<double, double>> pairs;
  std::vector<double> synced, roundTrips;
  double grain = 0.0;  // one-thread work between synchronisations of a step [s]
  for (int r = 0; r < benchRepeats; ++r) {
    const BenchResult one = benchmark(c, benchSteps, 1);
    keepFastest(lub1, one);
    if (maxThreads >= 2) {
      const BenchResult two = benchmark(c, benchSteps, 2);
      keepFastest(lub2, two);
      ratios.push_back(two.particleSteps / one.particleSteps);
      pairs.push_back(sideBySide(c, benchSteps));
      grain = double(benchN) / one.particleSteps / kSyncsPerStep;
      synced.push_back(synchronisedScaling(grain));
      roundTrips.push_back(cacheLineRoundTrip());
    }
    keepFastest(exp1, benchmark(expl, benchSteps, 1));
    keepFastest(dry1, benchmark(dry, benchSteps, 1));
  }
  std::printf("demShear bench: N = %lld, phi = %g, gammaDotHat = %g, etaHat = %g, mu_p = %g, %ld steps,\n"
              "  fastest of %d runs per case\n",
              static_cast<long long>(benchN), c.phi, c.gammaDotHat, c.etaHat, c.friction, benchSteps,
              benchRepeats);
  std::printf("  %-34s %10s %18s %14s\n", "case", "dt", "particle-steps/s", "strain/hour");
  auto line = [](const char* name, const BenchResult& r, const std::string& note) {
    std::printf("  %-34s %10.3e %18.3e %14.3g  %s\n", name, r.dt, r.particleSteps, r.strainPerHour,
                note.c_str());
  };
  char buf[96];
  line("lubricated implicit, 1 thread", lub1, "");
  if (lub2.particleSteps > 0) {
    std::snprintf(buf, sizeof buf, "(%.2fx one thread)", lub2.particleSteps / lub1.particleSteps);
    line("lubricated implicit, 2 threads", lub2, buf);
  }
  if (!ratios.empty()) {
    std::printf("  2 threads / 1 thread, run by run:");
    for (double q : ratios) std::printf(" %.2fx", q);
    std::printf("\n");
    // the host's share: two independent 1-thread runs at once
    std::printf("  two 1-thread runs side by side (the two CPUs), run by run:");
    for (const auto& [fast, slow] : pairs) std::printf(" %.2fe6+%.2fe6", fast / 1e6, slow / 1e6);
    double bestSlow = 0.0;
    for (const auto& pr : pairs) bestSlow = std::max(bestSlow, pr.second);
    std::printf("\n  a fixed 2-thread split waits for the slower CPU: at most 2 x %.3e = %.2fx the fastest 1-thread run\n",
                bestSlow, 2.0 * bestSlow / lub1.particleSteps);
    // the host's share when the threads synchronise as often as a step does
    std::printf("  arithmetic alone on 2 threads, a barrier every %.0f us of 1-thread work (%d a step), run by run:",
                1e6 * grain, kSyncsPerStep);
    for (double q : synced) std::printf(" %.2fx", q);
    std::printf("\n  a cache line from one CPU to the other and back, run by run:");
    for (double q : roundTrips) std::printf(" %.0f ns", 1e9 * q);
    std::printf("\n");
  }
  std::snprintf(buf, sizeof buf, "(implicit: %.2fx the strain rate of work)", lub1.strainPerHour / exp1.strainPerHour);
  line("lubricated explicit, 1 thread", exp1, buf);
  line("dry, 1 thread", dry1, "");
  return 0;
}

}  // namespace demShear
