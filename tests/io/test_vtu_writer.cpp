// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// VTU/PVD output: a small particle frame and bond frame plus a .pvd index are
// written, then read back by VTK itself (check_vtu.py under /usr/bin/python3,
// skipped when python3-vtk9 is missing), which checks point and cell counts
// and field values. The PVD index also round-trips through PvdIndex::read.
#include <gtest/gtest.h>

#include <cstdlib>

#include "io/atomic_file.h"
#include "io/vtu_writer.h"
#include "io_test_dir.h"

namespace debond {
namespace {

// The values check_vtu.py expects: keep the two in step.
constexpr int kParticleCount = 5;
Real radiusOf(int k) { return 1e-6 * (1 + 0.25 * k); }

struct Frame {
  std::vector<Vec2> pos, vel;
  std::vector<Real> radius, force, spin;
  std::vector<std::int32_t> group, i, j, kind, state;
  std::vector<Stress2D> stress;
  Frame() {
    for (int k = 0; k < kParticleCount; ++k) {
      pos.push_back({2e-6 * k, 0.5e-6 * k});
      vel.push_back({0.1 * k, -0.2 * k});
      radius.push_back(radiusOf(k));
      group.push_back(k % 2);
      stress.push_back({-1e6 * k, 2e6 * k, 3e5 * k});
      spin.push_back(10.0 * k);
    }
    for (int b = 0; b + 1 < kParticleCount; ++b) {
      i.push_back(b);
      j.push_back(b + 1);
      kind.push_back(b % 3);
      state.push_back(b == 3 ? 2 : 0);
      force.push_back(-0.5 * b);
    }
  }
  ParticlesVtuView particles(double t) const {
    return {.pos = pos,
            .radius = radius,
            .velocity = vel,
            .group = group,
            .stress = stress,
            .extra = {{"spin", spin}},
            .time = t};
  }
  BondsVtuView bonds(double t) const {
    return {.points = pos, .i = i, .j = j, .kind = kind, .state = state, .force = force, .time = t};
  }
};

bool pythonHasVtk() {
  return std::system("/usr/bin/python3 -c 'import vtkmodules.vtkIOXML' >/dev/null 2>&1") == 0;
}

TEST(IoVtuWriter, ParaViewReadsParticlesBondsAndIndex) {
  const test::ScratchDir dir;
  const Frame fr;
  PvdIndex pvd;
  for (int step = 0; step < 2; ++step) {
    const double t = 1e-6 * step;
    const std::string p = "particles_" + std::to_string(step) + ".vtu";
    const std::string b = "bonds_" + std::to_string(step) + ".vtu";
    writeParticlesVtu(dir / p, fr.particles(t));
    writeBondsVtu(dir / b, fr.bonds(t));
    pvd.add(t, p, 0);
    pvd.add(t, b, 1);
  }
  pvd.write(dir / "run.pvd");
  EXPECT_EQ(test::countTmpFiles(dir.path()), 0);
  EXPECT_EQ(readFile(dir / "particles_0.vtu").rfind("<?xml", 0), 0u);

  if (!pythonHasVtk()) GTEST_SKIP() << "/usr/bin/python3 cannot import vtk (python3-vtk9)";
  const std::string cmd = std::string("/usr/bin/python3 ") + DEBOND_IO_TEST_SOURCE_DIR +
                          "/check_vtu.py " + dir.path().string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

TEST(IoVtuWriter, OptionalFieldsMayBeLeftOut) {
  const test::ScratchDir dir;
  const Frame fr;
  writeParticlesVtu(dir / "p.vtu", {.pos = fr.pos, .radius = fr.radius});
  const std::string text = readFile(dir / "p.vtu");
  EXPECT_EQ(text.find("velocity"), std::string::npos);
  EXPECT_EQ(text.find("TimeValue"), std::string::npos);
  writeBondsVtu(dir / "b.vtu", {.points = fr.pos, .i = fr.i, .j = fr.j});
  writeParticlesVtu(dir / "empty.vtu", {});
}

TEST(IoVtuWriter, MismatchedSizesThrow) {
  const test::ScratchDir dir;
  const Frame fr;
  EXPECT_THROW(writeParticlesVtu(dir / "p.vtu", {.pos = fr.pos, .radius = {fr.radius.data(), 2}}),
               std::invalid_argument);
  EXPECT_THROW(
      writeParticlesVtu(dir / "p.vtu",
                        {.pos = fr.pos, .radius = fr.radius, .group = {fr.group.data(), 1}}),
      std::invalid_argument);
  const std::vector<std::int32_t> far = {0, 0, 0, 99};
  EXPECT_THROW(writeBondsVtu(dir / "b.vtu", {.points = fr.pos, .i = fr.i, .j = far}),
               std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "p.vtu"));
}

TEST(IoVtuWriter, PvdIndexRoundTripsAndErasesAfterResumeTime) {
  const test::ScratchDir dir;
  PvdIndex pvd;
  pvd.add(0.0, "frames/p_0.vtu");
  pvd.add(1.0 / 3.0, "frames/a&b \"q\".vtu", 1);
  pvd.add(2.0, "frames/p_2.vtu");
  pvd.write(dir / "run.pvd");
  PvdIndex back = PvdIndex::read(dir / "run.pvd");
  ASSERT_EQ(back.entries().size(), 3u);
  EXPECT_EQ(back.entries()[1].time, 1.0 / 3.0);
  EXPECT_EQ(back.entries()[1].file, "frames/a&b \"q\".vtu");
  EXPECT_EQ(back.entries()[1].part, 1);
  back.eraseAfter(1.0);
  EXPECT_EQ(back.entries().size(), 2u);
}

}  // namespace
}  // namespace debond
