// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The bond stage alone, its vector path against the scalar law bond by bond
// (and against the loop that delivered each bond's force through memory),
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

/// The stage's loop as it was before the scatter held particle i in
/// registers (ForceTarget::deliver per bond), for comparison.
template <class Store>
void previousStage(Store& B, const ForceTarget& t, Real dt) {
  using M = typename Store::Model;
  FrameBatch<64> frames;
  for (std::size_t run = 0; run < B.size(); run += frames.kSize) {
    const std::size_t count = std::min(B.size() - run, frames.kSize);
    makeFrames(frames, count, B.i.data() + run, B.j.data() + run, t.pos, t.radius, t.vel, t.spin,
               dt);
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t b = run + k;
      BondState& s = B.state[b];
      if (s.status == BondStatus::Broken) continue;
      const ContactFrame f = frames.frame(k);
      const BondStepResult r = M::step(B.coeffs[b], f, s);
      t.deliver(b, B.i[b], B.j[b], f, r.force);
    }
  }
}

template <class Store>
double timePrevious(Store& store, World& w, const std::vector<BondState>& saved, int calls) {
  const ForceTarget target(w.particles, w.records.data(), true);
  double total = 0;
  for (int c = 0; c < calls; ++c) {
    store.state = saved;
    const double t0 = threadSeconds();
    previousStage(store, target, w.dt);
    total += threadSeconds() - t0;
  }
  return total;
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
  std::vector<double> vec, sca, prev;
  for (int r = 0; r < repeat; ++r) {
    prev.push_back(timePrevious(store, w, saved, calls));
    sca.push_back(timeStage<BondPath::Scalar>(store, w, saved, calls, partial));
    vec.push_back(timeStage<BondPath::Vector>(store, w, saved, calls, partial));
  }
  const double bonds = double(store.size()) * calls;
  const double s = median(sca) * 1e9 / bonds, v = median(vec) * 1e9 / bonds;
  const double p = median(prev) * 1e9 / bonds;
  fmt::print(
      "bonds {}  per-bond deliver {:.2f}  scalar {:.2f}  vector {:.2f} ns/bond  "
      "scalar/per-bond {:.3f}  vector/scalar {:.3f}\n",
      store.size(), p, s, v, s / p, v / s);
  return 0;
}
