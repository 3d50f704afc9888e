// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The bond stage alone, its vector path against the scalar law bond by bond,
// on the B1 scene (parallel bonds) after a warm-up: each repeat evaluates
// the stage `--calls` times from the same saved bond states with each path,
// interleaved, and the program prints the median thread CPU time per bond
// of each path and their ratio. CPU time rather than wall time, so that a
// shared machine's other work counts less.
#include <fmt/format.h>
#include <omp.h>
#include <time.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <vector>

#include "bonds/bond_stage.h"
#include "scenes/scenes.h"
#include "world/world.h"

using namespace debond;

namespace {

double threadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

template <BondPath kPath, class Store>
double timeStage(Store& store, World& w, const std::vector<BondState>& saved, int calls,
                 std::vector<Real>& partial) {
  const ForceTarget target(w.particles, w.records.data(), true);
  double total = 0;
  for (int c = 0; c < calls; ++c) {
    store.state = saved;
    const double t0 = threadSeconds();
    evaluateBonds<kPath>(store, target, 0, w.dt, partial);
    total += threadSeconds() - t0;
  }
  return total;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bond stage benchmark: vector path against the scalar law"};
  std::size_t n = 10000;
  int warmup = 2000, calls = 200, repeat = 7;
  app.add_option("-n,--particles", n, "particles of the B1 scene");
  app.add_option("--warmup", warmup, "steps run before timing");
  app.add_option("--calls", calls, "stage evaluations per repeat and path");
  app.add_option("--repeat", repeat, "repeats (the median is reported)");
  CLI11_PARSE(app, argc, argv);
  omp_set_num_threads(1);

  World w = scenes::bondedStrip(n, 1e-6, 1.5e-6, 2540, 0.1, 1);
  const auto problems = initialize(w);
  if (!problems.empty()) {
    fmt::print(stderr, "bond_stage_bench: {}\n", problems.front());
    return 1;
  }
  run(w, warmup);
  auto& store = std::get<BondStore<ParallelBond>>(w.bonds);
  const std::vector<BondState> saved = store.state;
  std::vector<Real> partial;
  std::vector<double> vec, sca;
  for (int r = 0; r < repeat; ++r) {
    sca.push_back(timeStage<BondPath::Scalar>(store, w, saved, calls, partial));
    vec.push_back(timeStage<BondPath::Vector>(store, w, saved, calls, partial));
  }
  const double bonds = double(store.size()) * calls;
  const double s = median(sca) * 1e9 / bonds, v = median(vec) * 1e9 / bonds;
  fmt::print("bonds {}  scalar {:.2f} ns/bond  vector {:.2f} ns/bond  vector/scalar {:.3f}\n",
             store.size(), s, v, v / s);
  return 0;
}
