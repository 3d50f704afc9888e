// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// A program built against an installed debond (find_package(debond)): two
// discs pressed into each other, released at rest and stepped 100 times.
// Checks, against closed forms: at every step the force between them is
// kn * overlap (the velocity change of each disc is kn * overlap * dt / m),
// and the total momentum stays zero. With a scenario file as argument it
// also parses it, and with an output folder after it runs 20 steps of it
// into that folder through the library's run driver, as `debond run` does.
// Exit 0 when all holds, 1 otherwise.
#include <debond/run/run_driver.h>
#include <debond/scenario/parse.h>
#include <debond/world/world.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

int main(int argc, char** argv) {
  using namespace debond;
  int failures = 0;
  auto fail = [&](const char* what, double got, double want) {
    std::fprintf(stderr, "FAIL: %s: %.17g, expected %.17g\n", what, got, want);
    ++failures;
  };

  const Real r = 0.01, kn = 1e5, overlap0 = 1e-4;
  World w;
  const std::int32_t g = w.group("disc");
  LinearContactParams law;
  law.normalStiffness = kn;
  law.friction = 0.5;
  w.setContactLawAll(law);
  const std::uint32_t a = w.particles.add({0, 0}, r, 1000, 1, g);
  const std::uint32_t b = w.particles.add({2 * r - overlap0, 0}, r, 1000, 1, g);
  w.settings.fixedTimeStep = 1e-5;  // sqrt(m/kn) is 1.8e-3 s
  for (const std::string& e : initialize(w)) {
    std::fprintf(stderr, "FAIL: initialize: %s\n", e.c_str());
    ++failures;
  }
  if (failures) return 1;

  const Real m = w.particles.mass[w.particles.indexOf(b)];
  for (int k = 0; k < 100; ++k) {
    const auto& p = w.particles;
    const Vec2 xa = p.pos[p.indexOf(a)], xb = p.pos[p.indexOf(b)];
    const Vec2 vb = p.vel[p.indexOf(b)];
    const Real overlap = 2 * r - length(xb - xa);
    if (const std::uint32_t bits = step(w); bits != 0) fail("step status bits", bits, 0);
    // Leapfrog: v(t + dt/2) = v(t - dt/2) + F(x(t)) dt / m, F = kn * overlap along x.
    const Real force = m * (w.particles.vel[w.particles.indexOf(b)].x - vb.x) / w.dt;
    if (!(std::abs(force - kn * overlap) <= 1e-6 * kn * overlap0))
      fail("normal force", force, kn * overlap);
  }
  const auto& p = w.particles;
  const Vec2 va = p.vel[p.indexOf(a)], vb = p.vel[p.indexOf(b)];
  const Real momentum = m * va.x + m * vb.x;
  if (!(std::abs(momentum) <= 1e-12 * m * std::abs(vb.x))) fail("total momentum", momentum, 0);
  if (!(vb.x > 0 && va.x < 0)) fail("discs pushed apart, vb.x", vb.x, 1);
  if (w.stepCount != 100) fail("step count", double(w.stepCount), 100);

  if (argc > 1) {
    const ParseResult res = parseScenario(argv[1], {});
    for (const Diagnostic& d : res.errors) {
      std::fprintf(stderr, "FAIL: %s\n", formatDiagnostic(d).c_str());
      ++failures;
    }
    if (!res.scenario) ++failures;
  }
  if (argc > 2) {
    RunRequest request;
    request.scenario = argv[1];
    request.overrides = {"stop.steps=20"};
    request.outDir = argv[2];
    RunHooks quiet;
    quiet.out = nullptr;
    const RunOutcome run = runScenario(request, quiet);
    if (run.code != 0) fail("runScenario exit code", run.code, 0);
    for (const char* f : {"history.csv", "summary.json", "final.dbw", "stage3-end.png"})
      if (!std::filesystem::is_regular_file(run.dir / f)) {
        std::fprintf(stderr, "FAIL: the run folder %s has no %s\n", run.dir.c_str(), f);
        ++failures;
      }
  }
  std::printf("debond %s: %s\n", DEBOND_VERSION, failures ? "FAILED" : "two discs as expected");
  return failures ? 1 : 0;
}
