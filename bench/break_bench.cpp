// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// B1 on a random packing with breaking bonds: the cost of bonds that break a
// few at a time. About 10 000 discs (radii uniform in [1, 1.5] um, porosity
// 0.16) packed in a 4:1 rectangle, every touching pair parallel-bonded, the
// end strips pulled apart. Two cases over the same steps: "breaking" (each
// bond's tensile and shear strengths scattered over a decade by a fixed
// hash of its index, so that bonds break a few at a time) and "unbreakable"
// (strengths 1e12 Pa). Prints ns per particle-step of each (median of the
// repeats, the cases interleaved), the bonds broken per timed step and the
// ratio breaking / unbreakable.
// Usage: debond_break_bench [--particles N] [--steps S] [--warmup W]
//        [--threads T] [--repeat R]
#include <fmt/format.h>
#include <omp.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <vector>

#include "specimen/packing.h"
#include "world/install.h"
#include "world/world.h"

using namespace debond;

namespace {

constexpr Real kStrength = 6e6;  // Pa: the weakest bonds; the strongest 10x

World bondedPacking(const Packing& pack, bool breaking, Real pullSpeed) {
  World w;
  w.group("fibre");
  LinearContactParams law;
  law.modulus = 60e9;
  law.stiffnessRatio = 2.5;
  law.friction = 0.5;
  w.setContactLawAll(law);
  Real xLo = pack.pos[0].x, xHi = pack.pos[0].x, rMax = 0;
  for (std::size_t p = 0; p < pack.pos.size(); ++p) {
    w.particles.add(pack.pos[p], pack.radius[p], 2540, w.settings.thickness, 0);
    xLo = std::min(xLo, pack.pos[p].x);
    xHi = std::max(xHi, pack.pos[p].x);
    rMax = std::max(rMax, pack.radius[p]);
  }
  ParallelBond::Params pb;
  pb.modulus = 60e9;
  pb.stiffnessRatio = 2.5;
  pb.tensileStrength = breaking ? kStrength : 1e12;
  pb.shearStrength = breaking ? kStrength : 1e12;
  const BondRule rule{BondRule::kAnyGroup, BondRule::kAnyGroup, "fibre", pb};
  installBonds(w, std::span(&rule, 1), 1e-3 * 1e-6);
  if (breaking) {
    // Strengths spread over [1, 10] x kStrength by a fixed hash of the index.
    auto& B = std::get<BondStore<ParallelBond, BondState>>(w.bonds);
    for (std::size_t b = 0; b < B.size(); ++b) {
      std::uint64_t h = (b + 1) * 0x9E3779B97F4A7C15ull;
      h ^= h >> 31;
      const Real u = Real(h % 1000003) / 1000003.0;
      const Real f = std::pow(10.0, u);
      B.coeffs[b].tensileForce *= f;
      B.coeffs[b].shearForce *= f;
    }
  }
  for (std::size_t p = 0; p < w.particles.size(); ++p) {
    const Real x = w.particles.pos[p].x;
    if (x < xLo + 6 * rMax || x > xHi - 6 * rMax) {
      w.particles.fixity[p] = kFixVx | kFixVy;
      w.particles.fixedVel[p] = {x < xLo + 6 * rMax ? -pullSpeed : pullSpeed, 0};
      w.particles.vel[p] = w.particles.fixedVel[p];
    }
  }
  w.settings.localDamping = 0.7;
  return w;
}

struct Timing {
  double seconds = 0;
  std::uint64_t broken = 0;  // bonds broken over the timed steps
  std::int64_t rebuilds = 0;
};

Timing timeCase(const Packing& pack, bool breaking, Real pullSpeed, std::int64_t warmup,
                std::int64_t steps) {
  World w = bondedPacking(pack, breaking, pullSpeed);
  const auto problems = initialize(w);
  if (!problems.empty()) {
    fmt::print(stderr, "bench: {}\n", problems.front());
    std::exit(1);
  }
  run(w, warmup);
  const std::uint64_t broken0 = w.bondCounts.total(BondStatus::Broken);
  const std::int64_t rebuilds0 = w.rebuildCount;
  const auto t0 = std::chrono::steady_clock::now();
  const std::uint32_t s = run(w, steps);
  const auto t1 = std::chrono::steady_clock::now();
  if (s & kStepFailure) {
    fmt::print(stderr, "bench: {}\n", describeStatus(w, s));
    std::exit(1);
  }
  return {std::chrono::duration<double>(t1 - t0).count(),
          w.bondCounts.total(BondStatus::Broken) - broken0, w.rebuildCount - rebuilds0};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"B1 on a random packing: breaking bonds against unbreakable ones"};
  std::size_t n = 10000;
  std::int64_t steps = 2000, warmup = 3000;
  int threads = 1, repeat = 3;
  Real pullSpeed = 0.5;
  app.add_option("-n,--particles", n, "discs (about)");
  app.add_option("--steps", steps, "timed steps");
  app.add_option("--warmup", warmup, "untimed steps before timing");
  app.add_option("--threads", threads, "OpenMP threads");
  app.add_option("--repeat", repeat, "repeats of each case (the median is reported)");
  app.add_option("--speed", pullSpeed, "pull speed of each end (unit: m/s)");
  CLI11_PARSE(app, argc, argv);
  omp_set_num_threads(threads);

  PackingParams params;
  const Real discArea = kPi * params.sizes.meanSquareRadius();
  const Real area = Real(n) * discArea / (1 - params.porosity);
  const Real height = std::sqrt(area / 4);
  const Packing pack = packDiscs(Region::rectangle({0, 0}, {4 * height, height}), params);
  const double particles = double(pack.pos.size());

  std::vector<double> nsBreak, nsWhole, rate, rebuildsBreak, rebuildsWhole;
  for (int r = 0; r < repeat; ++r) {
    const Timing b = timeCase(pack, true, pullSpeed, warmup, steps);
    const Timing u = timeCase(pack, false, pullSpeed, warmup, steps);
    nsBreak.push_back(b.seconds * 1e9 / (particles * double(steps)));
    nsWhole.push_back(u.seconds * 1e9 / (particles * double(steps)));
    rate.push_back(double(b.broken) / double(steps));
    rebuildsBreak.push_back(double(b.rebuilds));
    rebuildsWhole.push_back(double(u.rebuilds));
    fmt::print(
        "repeat {}: breaking {:.2f} ns ({} broken, {} rebuilds), unbreakable {:.2f} ns ({} "
        "rebuilds)\n",
        r, nsBreak.back(), b.broken, b.rebuilds, nsWhole.back(), u.rebuilds);
  }
  const double mb = median(nsBreak), mu = median(nsWhole);
  fmt::print("{:<12} {:>10} {:>8} {:>8} {:>18} {:>14} {:>10}\n", "case", "particles", "threads",
             "steps", "ns/particle-step", "broken/step", "rebuilds");
  fmt::print("{:<12} {:>10} {:>8} {:>8} {:>18.2f} {:>14.3f} {:>10.0f}\n", "breaking",
             pack.pos.size(), threads, steps, mb, median(rate), median(rebuildsBreak));
  fmt::print("{:<12} {:>10} {:>8} {:>8} {:>18.2f} {:>14.3f} {:>10.0f}\n", "unbreakable",
             pack.pos.size(), threads, steps, mu, 0.0, median(rebuildsWhole));
  fmt::print("ratio breaking / unbreakable: {:.3f} (range {:.3f} to {:.3f})\n", mb / mu,
             *std::min_element(nsBreak.begin(), nsBreak.end()) /
                 *std::max_element(nsWhole.begin(), nsWhole.end()),
             *std::max_element(nsBreak.begin(), nsBreak.end()) /
                 *std::min_element(nsWhole.begin(), nsWhole.end()));
  return 0;
}
