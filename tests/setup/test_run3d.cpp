// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The run driver's sphere-world path on a scenario made in code: a bonded
// simple cubic bar pulled at one end by a boundary velocity, into a run
// folder (history, summary, specimen, final state, VTU frames), and a run
// resumed from a mid-run checkpoint that ends bit for bit where the
// uninterrupted run ends.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/json_summary.h"
#include "run/run_driver.h"
#include "setup/build_world3.h"
#include "world/world_file.h"
#include "world3_defs.h"

namespace debond {
namespace {

namespace fs = std::filesystem;
using test::box3;
using test::cubicBar;
using test::parallelRule;
using test::posAt;

constexpr Real R = 1e-6;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A 6 x 2 x 2 bar along x, held at x = R and pulled along +x at x = 11R.
/// The bonded lattice is made first and saved; the run reads it back as a
/// saved specimen (specimen.kind = "file").
ScenarioDef pulledBar() {
  ScenarioDef def = cubicBar(R, 6, 2, 2);
  def.bonds.push_back(parallelRule("bar", "bar", "bar", 1e15, 5e6));
  const BuildResult3 lattice = buildWorld3(def);
  EXPECT_TRUE(lattice.errors.empty());
  const fs::path file = fs::temp_directory_path() / "debond-run3d-bar.dbw";
  std::ofstream(file, std::ios::binary) << lattice.specimen;
  def.specimen.kind = SpecimenDef::Kind::File;
  def.specimen.file = file.string();
  def.bonds.clear();
  BoundaryDef held;
  held.name = "held";
  held.select.region3 = box3({-1, -1, -1}, {2 * R, 1, 1});
  held.fixVx = held.fixVy = held.fixVz = true;
  held.at = posAt(30, "boundary[0].select");
  BoundaryDef grip = held;
  grip.name = "grip";
  grip.select.region3 = box3({10 * R, -1, -1}, {1, 1, 1});
  grip.velocity3 = {0.05, 0, 0};
  grip.at = posAt(35, "boundary[1].select");
  def.boundaries = {held, grip};
  def.loading.source = "boundary:grip";
  def.stop.steps = 400;
  def.output.recordEvery = 10;
  def.output.checkpointEvery = 100;
  def.output.vtuEvery = 200;
  return def;
}

RunHooks quiet() {
  RunHooks h;
  h.out = nullptr;
  h.err = nullptr;
  return h;
}

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("debond-run3d-" + name);
  fs::remove_all(d);
  return d;
}

TEST(Run3d, WritesTheRunFolderOfASphereWorld) {
  const ScenarioDef def = pulledBar();
  RunRequest req;
  req.scenario = "bar.toml";
  req.outDir = freshDir("folder").string();
  const RunOutcome out = runScenarioDef(def, req, quiet());
  ASSERT_EQ(out.code, 0) << (out.messages.empty() ? "" : out.messages[0]);
  const fs::path dir = out.dir;
  for (const char* f : {"history.csv", "summary.json", "specimen.dbw", "final.dbw", "scenario.toml",
                        "particles.pvd", "particles_00000.vtu", "bonds_00000.vtu"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "checkpoint.dbw"));
  EXPECT_TRUE(isSphereWorldFile(dir / "final.dbw"));
  EXPECT_TRUE(isSphereWorldFile(dir / "specimen.dbw"));
  World3 w;
  ASSERT_EQ(loadWorld(dir / "final.dbw", w), "");
  EXPECT_EQ(w.stepCount, 400);
  EXPECT_EQ(w.particles.size(), 24u);
  // The header: the loading columns, energies, bond counts, contacts.
  std::istringstream history(slurp(dir / "history.csv"));
  std::string header;
  std::getline(history, header);
  EXPECT_EQ(header.rfind("time_s,step,disp_m,force_N,disp_x_m,disp_y_m,disp_z_m,force_x_N,"
                         "force_y_N,force_z_N,kinetic_J",
                         0),
            0u)
      << header;
  EXPECT_NE(header.find("bar_intact,bar_yielded,bar_broken,contacts,wall_contacts"),
            std::string::npos)
      << header;
  // A row at the start and every 10 steps: 41 rows.
  int rows = 0;
  for (std::string line; std::getline(history, line);) ++rows;
  EXPECT_EQ(rows, 41);
  const auto summary = readJsonFile(dir / "summary.json");
  EXPECT_EQ(summary["dimension"], 3);
  EXPECT_EQ(summary["steps"], 400);
  EXPECT_EQ(summary["status"], "completed");
  // The grip moved 400 dt at 0.05 m/s.
  EXPECT_NEAR(summary["results"]["final_displacement_m"].get<double>(), 400 * w.dt * 0.05,
              1e-9 * 400 * w.dt * 0.05);
  EXPECT_EQ(summary["results"]["bonds"]["bar"]["intact"].get<int>() +
                summary["results"]["bonds"]["bar"]["yielded"].get<int>() +
                summary["results"]["bonds"]["bar"]["broken"].get<int>(),
            5 * 2 * 2 + 6 * 1 * 2 + 6 * 2 * 1);
  EXPECT_GT(summary["results"]["peak_force_N"].get<double>(), 0);
}

TEST(Run3d, ResumedFromACheckpointEndsBitForBitAsTheWholeRun) {
  const ScenarioDef def = pulledBar();
  const fs::path snapshot = freshDir("snapshot");
  RunRequest req;
  req.scenario = "bar.toml";
  req.outDir = freshDir("whole").string();
  // Copy the run folder at step 150: its checkpoint is the one of step 100,
  // its history a few rows past it (as a killed run leaves them).
  RunHooks hooks = quiet();
  hooks.callbackEvery = 150;
  const fs::path whole = req.outDir;
  std::int64_t copied = 0;
  hooks.callback3 = [&](World3&, std::int64_t step) {
    if (copied == 0) fs::copy(whole, snapshot, fs::copy_options::recursive), copied = step;
    return true;
  };
  const RunOutcome out = runScenarioDef(def, req, hooks);
  ASSERT_EQ(out.code, 0);
  ASSERT_EQ(copied, 150);
  ASSERT_TRUE(fs::exists(snapshot / "checkpoint.dbw"));
  ASSERT_TRUE(isSphereWorldFile(snapshot / "checkpoint.dbw"));
  const RunOutcome resumed = resumeRunDef(snapshot, def, {}, quiet());
  ASSERT_EQ(resumed.code, 0) << (resumed.messages.empty() ? "" : resumed.messages[0]);
  EXPECT_EQ(slurp(snapshot / "final.dbw"), slurp(whole / "final.dbw"));
  EXPECT_EQ(slurp(snapshot / "history.csv"), slurp(whole / "history.csv"));
  EXPECT_FALSE(fs::exists(snapshot / "checkpoint.dbw"));
}

TEST(Run3d, ABadScenarioWritesNothing) {
  ScenarioDef def = pulledBar();
  def.boundaries[1].select.region3 = box3({1, 1, 1}, {2, 2, 2});
  RunRequest req;
  req.scenario = "bar.toml";
  req.outDir = freshDir("bad").string();
  const RunOutcome out = runScenarioDef(def, req, quiet());
  EXPECT_EQ(out.code, 2);
  EXPECT_FALSE(fs::exists(req.outDir));
  ASSERT_FALSE(out.messages.empty());
  EXPECT_NE(out.messages[0].find(
                "bar.toml:35:1: boundary[1].select: boundary 'grip' selects no particles"),
            std::string::npos)
      << out.messages[0];
}

}  // namespace
}  // namespace debond
