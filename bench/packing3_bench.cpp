// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Sphere packing benchmark (packing3.h): a cube sized for about N spheres
// (default 100 000) with radii uniform in [1, 1.5] um at the target porosity
// 0.38, packed on one core. Prints the wall time, porosity, coordination and
// the other figures of the packing.
// Usage: debond_packing3_bench [N] [seed]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "specimen/packing3.h"

using namespace debond;

int main(int argc, char** argv) {
  constexpr Real kUm = 1e-6;
  const long target = argc > 1 ? std::atol(argv[1]) : 100000;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  if (target < 1) {
    std::fprintf(stderr, "usage: debond_packing3_bench [N >= 1] [seed]\n");
    return 2;
  }
  SpherePackParams params;
  params.sizes = SizeDistribution::uniform(1 * kUm, 1.5 * kUm);
  params.seed = seed;
  // Mean of r^3 for r uniform in [1, 1.5] um: (a + b)(a^2 + b^2) / 4.
  const Real meanCube = (1 + 1.5) * (1 + 2.25) / 4 * kUm * kUm * kUm;
  const Real volume =
      static_cast<Real>(target) * 4.0 / 3.0 * kPi * meanCube / (1 - params.porosity);
  const Real side = std::cbrt(volume);
  const Region3 box = Region3::box({0, 0, 0}, {side, side, side});

  const auto t0 = std::chrono::steady_clock::now();
  const SpherePack pack = packSpheres(box, params);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const SpherePackStats& s = pack.stats;
  std::printf("sphere packing, cube of side %.4g um, radii uniform in [1, 1.5] um, seed %llu\n",
              side / kUm, static_cast<unsigned long long>(seed));
  std::printf("  spheres              %zu\n", s.count);
  std::printf("  wall time            %.3f s (%zu FIRE iterations, %zu stages, %s)\n", seconds,
              s.iterations, s.stages, s.converged ? "converged" : "NOT converged");
  std::printf("  porosity             %.4f (target %.4f)\n", s.porosity, s.targetPorosity);
  std::printf("  coordination         %.3f all, %.3f interior (%zu interior, %zu rattlers)\n",
              s.meanCoordination, s.interiorCoordination, s.interiorCount, s.interiorRattlers);
  std::printf("  max overlap / R      %.3g\n", s.maxOverlapRatio);
  std::printf("  max crossing / Rmin  %.3g\n", s.maxCrossing / (1 * kUm));
  std::printf("  KS distance          %.3g\n", s.ksDistance);
  std::printf("  fabric eigenvalues   %.4f %.4f %.4f (anisotropy %.4f)\n", s.fabric[0], s.fabric[1],
              s.fabric[2], s.anisotropy);
  return s.converged ? 0 : 1;
}
