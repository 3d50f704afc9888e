// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The engine benchmark program. Fixed scenes from scenes/ are warmed up, then
// timed over a number of steps; the program prints particles, steps, seconds
// and ns per particle-step (median of the repeats) and can append CSV rows.
//   B2: unbonded discs, radii uniform in [1, 1.5] um, friction 0.5, densely
//       packed by compression between four walls.
//   B1: every touching pair parallel-bonded, end strips pulled apart.
#include <fmt/format.h>
#include <omp.h>
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "scenes/scenes.h"
#include "world/world.h"

using namespace debond;

namespace {

struct Timing {
  std::size_t particles = 0;
  std::int64_t steps = 0;
  double seconds = 0;
  double nsPerParticleStep() const { return seconds * 1e9 / (double(particles) * double(steps)); }
};

World makeCase(const std::string& name, std::size_t n) {
  if (name == "B2") {
    World w = scenes::granularBox(n, 1e-6, 1.5e-6, 2500, 1e9, 0.5, 2.0, 1);
    return w;
  }
  return scenes::bondedStrip(n, 1e-6, 1.5e-6, 2540, 0.1, 1);
}

/// Peak resident memory of this process so far (unit: bytes).
double peakRssBytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1024.0 * static_cast<double>(u.ru_maxrss);  // Linux reports KiB
}

Timing timeCase(const std::string& name, std::size_t n, std::int64_t steps, std::int64_t warmup,
                std::int64_t sortInterval) {
  World w = makeCase(name, n);
  w.settings.sortInterval = sortInterval;
  const auto problems = initialize(w);
  if (!problems.empty()) {
    fmt::print(stderr, "bench: {}\n", problems.front());
    std::exit(1);
  }
  const std::uint32_t s0 = run(w, warmup);
  if (s0 & (kStepNaN | kStepEnergyBlowUp)) {
    fmt::print(stderr, "bench: {}\n", describeStatus(w, s0));
    std::exit(1);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::uint32_t s1 = run(w, steps);
  const auto t1 = std::chrono::steady_clock::now();
  if (s1 & (kStepNaN | kStepEnergyBlowUp)) {
    fmt::print(stderr, "bench: {}\n", describeStatus(w, s1));
    std::exit(1);
  }
  return {w.particles.size(), steps, std::chrono::duration<double>(t1 - t0).count()};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"debond engine benchmarks (ns per particle-step)"};
  std::vector<std::string> cases{"B2", "B1"};
  std::size_t n = 10000;
  std::int64_t steps = 2000, warmup = 3000;
  int threads = 1, repeat = 3;
  std::int64_t sortInterval = 0;
  std::string csv;
  app.add_option("--case", cases, "cases to run (B1, B2)");
  app.add_option("-n,--particles", n, "particles per scene");
  app.add_option("--steps", steps, "timed steps");
  app.add_option("--warmup", warmup, "untimed steps before timing");
  app.add_option("--threads", threads, "OpenMP threads");
  app.add_option("--repeat", repeat, "repeats (the median is reported)");
  app.add_option("--sort", sortInterval,
                 "Hilbert re-sort every N neighbour rebuilds (0 = never, the default of runs)");
  app.add_option("--csv", csv, "append results to this CSV file");
  CLI11_PARSE(app, argc, argv);
  omp_set_num_threads(threads);

  fmt::print("{:<5} {:>10} {:>8} {:>8} {:>10} {:>22} {:>16}\n", "case", "particles", "threads",
             "steps", "seconds", "ns/particle-step (med)", "peak RSS B/part");
  for (const auto& name : cases) {
    std::vector<Timing> runs;
    for (int r = 0; r < repeat; ++r) runs.push_back(timeCase(name, n, steps, warmup, sortInterval));
    // Peak RSS over the process: one case per process gives that case's figure.
    const double bytesPerParticle = peakRssBytes() / static_cast<double>(runs.front().particles);
    std::sort(runs.begin(), runs.end(),
              [](const Timing& a, const Timing& b) { return a.seconds < b.seconds; });
    const Timing& med = runs[runs.size() / 2];
    fmt::print("{:<5} {:>10} {:>8} {:>8} {:>10.3f} {:>22.2f} {:>16.0f}\n", name, med.particles,
               threads, med.steps, med.seconds, med.nsPerParticleStep(), bytesPerParticle);
    if (!csv.empty()) {
      std::ofstream out(csv, std::ios::app);
      out << fmt::format("{},{},{},{},{:.6f},{:.3f},{:.0f}\n", name, med.particles, threads,
                         med.steps, med.seconds, med.nsPerParticleStep(), bytesPerParticle);
    }
  }
  return 0;
}
