// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Packing benchmark. Times the random dense packing of (1) the microbond
// specimen of docs/virtual-tests.md section 6: the fibre strip 0 <= y <= 14.17 um over
// x in [-333.35, 233.35] um united with the upper half of the droplet ellipse
// (semi-axes 183.35 and 143.3 um), radii uniform in [1, 1.5] um, porosity
// target 0.16 (the paper has 7618 particles); and (2) a rectangle of about
// 100 000 discs. Prints particle counts, seconds and the packing report.
// Usage: debond_pack_bench [--quick] (--quick skips the 100 000-disc case).
//        debond_pack_bench --sizes N1,N2,... [tolerance]: rectangles of aspect
//        2:1 sized for about N discs each at the target porosity 0.16 (radii
//        uniform in [1, 1.5] um), one table row each: discs, porosity, bulk
//        porosity, coordination, seconds, whether densified.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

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
    std::printf(
        "  densified            %zu discs inserted, %zu removed at jamming, %zu steps; "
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

void sizeTable(const char* list, const PackingParams& params) {
  std::printf("%8s %9s %10s %8s %8s %12s %9s %9s %s\n", "target", "discs", "porosity", "bulk",
              "coord", "interior", "seconds", "removed", "stage");
  const Real discArea = kPi * params.sizes.meanSquareRadius();
  for (const char* p = list; *p;) {
    char* end = nullptr;
    const double n = std::strtod(p, &end);
    if (end == p) break;
    p = *end == ',' ? end + 1 : end;
    const Real area = n * discArea / (1 - params.porosity);
    const Real height = std::sqrt(area / 2);
    const Region region = Region::rectangle({0, 0}, {2 * height, height});
    const auto t0 = std::chrono::steady_clock::now();
    const Packing packing = packDiscs(region, params);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const PackingReport& r = packing.report;
    std::printf("%8.0f %9zu %10.4f %8.4f %8.3f %12.3f %9.1f %9zu %s%s\n", n, r.particleCount,
                r.porosity, r.bulkPorosity, r.meanCoordination, r.interiorCoordination, seconds,
                r.removedAtJamming,
                r.densified ? (r.pressed ? "densified, pressed" : "densified") : "front",
                r.ok() ? "" : " (problems)");
    for (const std::string& problem : r.problems) std::printf("    problem: %s\n", problem.c_str());
    if (!r.densifyNote.empty()) std::printf("    note: %s\n", r.densifyNote.c_str());
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  PackingParams params;
  params.sizes = SizeDistribution::uniform(1 * kUm, 1.5 * kUm);
  params.porosity = 0.16;
  if (argc > 2 && std::strcmp(argv[1], "--sizes") == 0) {
    if (argc > 3) params.porosityTolerance = std::atof(argv[3]);
    sizeTable(argv[2], params);
    return 0;
  }
  const Region microbond = Region::rectangle({-333.35 * kUm, 0}, {233.35 * kUm, 14.17 * kUm}) |
                           Region::halfEllipse({0, 0}, {183.35 * kUm, 143.3 * kUm}, Axis::Y, 0);
  run("microbond specimen (docs/virtual-tests.md section 6; paper: 7618 particles)", microbond,
      params);
  if (!quick) {
    // 100 000 discs of mean area pi * 1.583 um^2 at porosity ~0.17: a square of side ~794 um.
    const Real side = 794 * kUm;
    run("rectangle, about 100 000 discs", Region::rectangle({0, 0}, {side, side}), params);
  }
  return 0;
}
