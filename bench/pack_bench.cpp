// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Packing benchmark. Times the random dense packing of (1) the microbond
// specimen of SCENARIOS.md section 6: the fibre strip 0 <= y <= 14.17 um over
// x in [-333.35, 233.35] um united with the upper half of the droplet ellipse
// (semi-axes 183.35 and 143.3 um), radii uniform in [1, 1.5] um, porosity
// target 0.16 (the paper has 7618 particles); and (2) a rectangle of about
// 100 000 discs. Prints particle counts, seconds and the packing report.
// Usage: debond_pack_bench [--quick] (--quick skips the 100 000-disc case).
#include <chrono>
#include <cstdio>
#include <cstring>

#include "specimen/packing.h"

using namespace debond;

namespace {

constexpr Real kUm = 1e-6;

void run(const char* name, const Region& region, const PackingParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  const Packing p = packDiscs(region, params);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const PackingReport& r = p.report;
  std::printf("%s\n", name);
  std::printf("  particles            %zu\n", r.particleCount);
  std::printf("  seconds              %.3f (%d complete packing%s, density knob %.3f)\n", seconds,
              r.attempts, r.attempts == 1 ? "" : "s", r.density);
  if (r.densified) {
    std::printf("  densified            %zu discs inserted, %zu removed at jamming, %zu steps; "
                "%zu holes filled, %zu loose discs settled\n",
                r.inserted, r.removedAtJamming, r.relaxationSteps, r.holesFilled, r.settled);
  }
  std::printf("  region area          %.6g um^2\n", r.regionArea / (kUm * kUm));
  std::printf("  porosity             %.4f (target %.4f; bulk %.4f over %.4g um^2)\n", r.porosity,
              r.targetPorosity, r.bulkPorosity, r.bulkArea / (kUm * kUm));
  std::printf("  coordination         %.3f all, %.3f interior (%zu interior, min %u contacts)\n",
              r.meanCoordination, r.interiorCoordination, r.interiorCount, r.minInteriorContacts);
  std::printf("  contacts             %zu (gap < %.3g um)\n", r.contactCount,
              r.contactTolerance / kUm);
  std::printf("  floaters removed     %zu\n", r.floatersRemoved);
  std::printf("  max overlap / R      %.3g\n", r.maxOverlapRatio);
  std::printf("  max crossing         %.3g um\n", r.maxCrossing / kUm);
  std::printf("  anisotropy           %.4f\n", r.anisotropy);
  std::printf("  radius min/mean/max  %.4f / %.4f / %.4f um (Kolmogorov distance %.4f)\n",
              r.radiusMin / kUm, r.radiusMean / kUm, r.radiusMax / kUm, r.sizeDeviation);
  for (const std::string& problem : r.problems) std::printf("  problem: %s\n", problem.c_str());
  if (!r.densifyNote.empty()) std::printf("  note: %s\n", r.densifyNote.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  PackingParams params;
  params.sizes = SizeDistribution::uniform(1 * kUm, 1.5 * kUm);
  params.porosity = 0.16;
  const Region microbond = Region::rectangle({-333.35 * kUm, 0}, {233.35 * kUm, 14.17 * kUm}) |
                           Region::halfEllipse({0, 0}, {183.35 * kUm, 143.3 * kUm}, Axis::Y, 0);
  run("microbond specimen (SCENARIOS.md section 6; paper: 7618 particles)", microbond, params);
  if (!quick) {
    // 100 000 discs of mean area pi * 1.583 um^2 at porosity ~0.17: a square of side ~794 um.
    const Real side = 794 * kUm;
    run("rectangle, about 100 000 discs", Region::rectangle({0, 0}, {side, side}), params);
  }
  return 0;
}
