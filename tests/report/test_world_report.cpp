// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// What a run shows of a World: bond states as dots at the right places in
// the picture, and the per-disc average stress written to ParaView.
#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "laws/parallel_bond3.h"
#include "report/world_report.h"
#include "scenes/scenes.h"
#include "world/install.h"

namespace debond {
namespace {

namespace fs = std::filesystem;

/// A row of four discs with three softening bonds.
World rowOfFour() {
  World w;
  w.group("matrix");
  LinearContactParams law;
  law.normalStiffness = 1e9;
  w.setContactLawAll(law);
  for (int k = 0; k < 4; ++k) w.particles.add({2e-6 * k, 0}, 1e-6, 1200, 1, 0);
  SofteningBond::Params p;
  p.normalStiffness = 1e9;
  p.tensileStrength = 10;
  p.shearStrength = 10;
  p.maxPlasticDisp = 1e-7;
  const BondRule rule{BondRule::kAnyGroup, BondRule::kAnyGroup, "matrix", p};
  installBonds(w, std::span(&rule, 1), 1e-8);
  return w;
}

struct Pixel {
  unsigned char r, g, b;
};

Pixel pixelAt(cairo_surface_t* s, int x, int y) {
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  const auto* px = reinterpret_cast<const std::uint32_t*>(data + y * stride) + x;
  return {static_cast<unsigned char>((*px >> 16) & 0xff),
          static_cast<unsigned char>((*px >> 8) & 0xff), static_cast<unsigned char>(*px & 0xff)};
}

TEST(WorldPicture, YieldedBondIsABlackDotAndBrokenBondARedDotAtTheirContactPoints) {
  World w = rowOfFour();
  ASSERT_TRUE(initialize(w).empty());
  auto& store = std::get<BondStore<SofteningBond>>(w.bonds);
  ASSERT_EQ(store.size(), 3u);
  store.state[0].status = BondStatus::Yielded;  // between discs 0 and 1: x = 1 um
  store.state[2].status = BondStatus::Broken;   // between discs 2 and 3: x = 5 um
  const fs::path dir = fs::temp_directory_path() / "debond-world-picture";
  fs::create_directories(dir);
  writeWorldPicture(w, dir / "bonds.png", {}, "bonds");

  PictureScene scene;
  scene.pos = w.particles.pos;
  scene.radius = w.particles.radius;
  scene.title = "bonds";
  const PictureFrame frame = pictureFrame(scene, PictureOptions{});
  cairo_surface_t* png = cairo_image_surface_create_from_png((dir / "bonds.png").c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  cairo_surface_flush(png);
  auto at = [&](Vec2 x) {
    const Vec2 p = frame.toPixel(x);
    return pixelAt(png, int(std::lround(p.x)), int(std::lround(p.y)));
  };
  const Pixel yielded = at({1e-6, 0}), intact = at({3e-6, 0}), broken = at({5e-6, 0});
  EXPECT_LT(yielded.r + yielded.g + yielded.b, 60) << "black dot at the yielded bond";
  EXPECT_GT(broken.r, 180);
  EXPECT_LT(broken.g, 80);
  EXPECT_LT(broken.b, 80) << "red dot at the broken bond";
  // No dot at the intact bond: neither black nor red (the group colour shows).
  EXPECT_GT(intact.r + intact.g + intact.b, 150);
  EXPECT_GT(intact.g, 80);
  cairo_surface_destroy(png);
  fs::remove_all(dir);
}

TEST(WorldVtu, TwoPressedDiscsCarryTheirContactStress) {
  // Two discs overlapping by u along x: each carries F = Kn u at its contact
  // point, distance R - u/2 from its centre; sigma_xx = -F (R - u/2) / (pi R^2 t).
  World w;
  w.group("grain");
  LinearContactParams law;
  law.normalStiffness = 1e6;
  w.setContactLawAll(law);
  const Real r = 1e-3, u = 1e-5;
  w.particles.add({0, 0}, r, 1000, 1, 0);
  w.particles.add({2 * r - u, 0}, r, 1000, 1, 0);
  ASSERT_TRUE(initialize(w).empty());
  const fs::path dir = fs::temp_directory_path() / "debond-world-vtu";
  fs::create_directories(dir);
  PvdIndex index;
  writeWorldVtu(w, dir, 0, index);
  const std::string text = [&] {
    std::ifstream in(dir / "particles_00000.vtu");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  const auto at = text.find("Name=\"stress\"");
  ASSERT_NE(at, std::string::npos);
  const auto start = text.find('>', at) + 1;
  std::istringstream values(text.substr(start, 400));
  double sxx0, syy0, sxy0;
  values >> sxx0 >> syy0 >> sxy0;
  const double expected = -1e6 * u * (r - u / 2) / (kPi * r * r);
  EXPECT_NEAR(sxx0, expected, 1e-9 * std::abs(expected));
  EXPECT_NEAR(syy0, 0, 1e-9 * std::abs(expected));
  fs::remove_all(dir);
}

TEST(WorldVtu, TwoPressedSpheresCarryTheirContactStressAndTheirBondIsALine) {
  // Two spheres overlapping by u along the diagonal direction d: each carries
  // F = Kn u at its contact point, R - u/2 from its centre, so its stress is
  // -F (R - u/2) d (x) d / (4/3 pi R^3): sigma_xx = sigma_yy = sigma_xy =
  // -F (R - u/2) / (2 V) for d = (1, 1, 0)/sqrt 2, and nothing along z.
  World3 w;
  w.group("grain");
  LinearContactParams law;
  law.normalStiffness = 1e6;
  w.setContactLawAll(law);
  const Real r = 1e-3, u = 1e-5;
  const Vec3 d = (1 / std::sqrt(2.0)) * Vec3{1, 1, 0};
  w.particles.add({0, 0, 0.5 * r}, r, 1000, 1, 0);
  w.particles.add(Vec3{0, 0, 0.5 * r} + (2 * r - u) * d, r, 1000, 1, 0);
  w.particles.add({5 * r, 0, 0.5 * r}, r, 1000, 1, 0);
  w.particles.spin[2] = {1, 2, 3};
  ParallelBond::Params pb;
  pb.normalStiffness = 1e12;
  pb.tensileStrength = 1e9;
  pb.shearStrength = 1e9;
  w.addBond<ParallelBond3>(1, 2, pb, w.bondKind("far"));
  ASSERT_TRUE(initialize(w).empty());
  const fs::path dir = fs::temp_directory_path() / "debond-world-vtu3";
  fs::create_directories(dir);
  PvdIndex index;
  writeWorldVtu(w, dir, 0, index);
  auto read = [&](const char* name) {
    std::ifstream in(dir / name);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string text = read("particles_00000.vtu");
  const auto at = text.find("Name=\"stress\" NumberOfComponents=\"6\"");
  ASSERT_NE(at, std::string::npos);
  std::istringstream values(text.substr(text.find('>', at) + 1, 600));
  double s[6];
  for (double& c : s) values >> c;
  const double expected = -1e6 * u * (r - u / 2) / (2 * (4.0 / 3.0) * kPi * r * r * r);
  std::printf(
      "[ vtu 3D ] stress of sphere 0: xx %.6e yy %.6e zz %.1e xy %.6e Pa, closed form "
      "%.6e\n",
      s[0], s[1], s[2], s[3], expected);
  EXPECT_NEAR(s[0], expected, 1e-9 * std::abs(expected));
  EXPECT_NEAR(s[1], expected, 1e-9 * std::abs(expected));
  EXPECT_NEAR(s[3], expected, 1e-9 * std::abs(expected));
  EXPECT_NEAR(s[2], 0, 1e-12 * std::abs(expected));
  EXPECT_NE(text.find("NumberOfPoints=\"3\""), std::string::npos);
  EXPECT_NE(text.find("Name=\"spin\" NumberOfComponents=\"3\""), std::string::npos);
  EXPECT_NE(text.find("1 2 3"), std::string::npos);  // sphere 2's spin
  const std::string bonds = read("bonds_00000.vtu");
  EXPECT_NE(bonds.find("NumberOfCells=\"1\""), std::string::npos);
  EXPECT_NE(bonds.find("0.005 0 5e-04"), std::string::npos) << bonds.substr(0, 2000);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace debond

namespace debond {
namespace {

// The loading force of driven particles is the force conjugate to the
// loading displacement: their product, summed over the steps, is the work
// the prescribed velocities put in, also when two grips are pulled apart.
TEST(LoadingForce, TimesTheLoadingDisplacementIsTheWorkOfTheGrips) {
  World w = scenes::bondedStrip(2000, 1e-6, 1.5e-6, 2540, 0.5, 1);
  ASSERT_TRUE(initialize(w).empty());
  Loading load;
  const ParticleStore& P = w.particles;
  std::vector<Vec2> start(P.size());
  int left = 0, right = 0;
  for (std::size_t p = 0; p < P.size(); ++p) {
    start[P.tag[p]] = P.pos[p];
    if ((P.fixity[p] & kFixVx) && P.fixedVel[p].x != 0) {
      load.driven.push_back(P.tag[p]);
      (P.fixedVel[p].x > 0 ? right : left) += 1;
    }
  }
  ASSERT_GT(left, 0);
  ASSERT_GT(right, 0);  // two grips, pulled apart
  run(w, 2000);         // past the start-up transient
  const Real work0 = w.energy.fixityWork;
  Real u = loadingDisplacement(w, load, start), force = loadingForce(w, load).x, work = 0;
  for (int k = 0; k < 2000; ++k) {
    run(w, 1);
    const Real uNext = loadingDisplacement(w, load, start);
    const Real fNext = loadingForce(w, load).x;
    work += 0.5 * (force + fNext) * (uNext - u);
    u = uNext;
    force = fNext;
  }
  const Real fixity = w.energy.fixityWork - work0;
  std::printf("work of the grips %.6e J, integral of F du %.6e J\n", fixity, work);
  ASSERT_GT(fixity, 0);
  EXPECT_NEAR(work / fixity, 1, 0.02);
}

/// Ten fibre discs along y = 0 and ten matrix discs above them, 2 um apart:
/// ten interface bonds (fibre k - matrix k) at x = 0, 2, ..., 18 um.
World interfaceStrip() {
  World w;
  const std::int32_t fibre = w.group("fibre"), matrix = w.group("matrix");
  LinearContactParams law;
  law.normalStiffness = 1e9;
  w.setContactLawAll(law);
  for (int k = 0; k < 10; ++k) w.particles.add({2e-6 * k, 0}, 1e-6, 2500, 1, fibre);
  for (int k = 0; k < 10; ++k) w.particles.add({2e-6 * k, 2e-6}, 1e-6, 1200, 1, matrix);
  SofteningBond::Params p;
  p.normalStiffness = 1e9;
  p.tensileStrength = 10;
  p.shearStrength = 10;
  p.maxPlasticDisp = 1e-7;
  const BondRule rule{fibre, matrix, "interface", p};
  installBonds(w, std::span(&rule, 1), 1e-8);
  return w;
}

/// Breaks the interface bond of fibre disc k (the disc's index is k).
void breakInterfaceAt(World& w, std::uint32_t k) {
  auto& store = std::get<BondStore<SofteningBond>>(w.bonds);
  for (std::size_t b = 0; b < store.size(); ++b)
    if (store.i[b] == k || store.j[b] == k) store.state[b].status = BondStatus::Broken;
}

TEST(DebondedLength, EachBrokenBondStandsForTheInterfaceHalfwayToItsNeighbours) {
  World w = interfaceStrip();
  ASSERT_TRUE(initialize(w).empty());
  ASSERT_EQ(std::get<BondStore<SofteningBond>>(w.bonds).size(), 10u);
  EXPECT_EQ(debondedLength(w), 0);
  // Bonds at 6, 8 and 10 um broken: from 5 um (halfway to the intact bond at
  // 4) to 11 um (halfway to 12).
  for (std::uint32_t k : {3u, 4u, 5u}) breakInterfaceAt(w, k);
  EXPECT_NEAR(debondedLength(w), 6e-6, 1e-18);
  // The first bond broken as well: it counts from its own x to halfway on.
  breakInterfaceAt(w, 0);
  EXPECT_NEAR(debondedLength(w), 7e-6, 1e-18);
}

TEST(DebondedLength, AThrownMatrixFragmentDoesNotStretchIt) {
  World w = interfaceStrip();
  ASSERT_TRUE(initialize(w).empty());
  for (std::uint32_t k : {3u, 4u, 5u}) breakInterfaceAt(w, k);
  // The matrix disc above fibre disc 4 flies off far beyond the specimen:
  // the bond is still placed by its fibre end, so nothing changes.
  w.particles.pos[10 + 4] = {500e-6, 300e-6};
  w.particles.pos[10 + 5] = {-200e-6, 50e-6};
  EXPECT_NEAR(debondedLength(w), 6e-6, 1e-18);
}

}  // namespace
}  // namespace debond
