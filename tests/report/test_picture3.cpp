// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Sections and projections of the sphere world: which spheres a plane cuts
// and with what radius (closed forms), which damaged bonds are drawn, the
// painter's order of a projection, and the files written.
#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>

#include "laws/parallel_bond3.h"
#include "report/picture3.h"

namespace debond {
namespace {

namespace fs = std::filesystem;

constexpr Real kR = 5e-6;  // sphere radius (unit: m)
constexpr int kN = 5;      // spheres per side

/// A simple-cubic block of kN^3 spheres of radius kR, spacing 2 kR, the
/// sphere (a, b, c) at 2 kR (a, b, c); index a + kN (b + kN c).
World3 cubicBlock() {
  World3 w;
  w.group("matrix");
  for (int c = 0; c < kN; ++c) {
    for (int b = 0; b < kN; ++b) {
      for (int a = 0; a < kN; ++a)
        w.particles.add({2 * kR * a, 2 * kR * b, 2 * kR * c}, kR, 1200, 1, 0);
    }
  }
  return w;
}

std::uint32_t at(int a, int b, int c) { return std::uint32_t(a + kN * (b + kN * c)); }

/// A bond of the 3D parallel-bond model between particles p and q with status s.
void addBond(World3& w, std::uint32_t p, std::uint32_t q, BondStatus s) {
  ParallelBond::Params pb;
  pb.normalStiffness = 1e12;
  pb.tensileStrength = 1e9;
  pb.shearStrength = 1e9;
  w.addBond<ParallelBond3>(p, q, pb, w.bondKind("matrix"));
  auto& store = std::get<BondStore<ParallelBond3, BondState3>>(w.bonds);
  store.state.back().status = s;
}

TEST(SphereSection, APlaneThroughALayerOfCentresCutsExactlyThatLayerAtFullRadius) {
  const World3 w = cubicBlock();
  for (int k = 0; k < kN; ++k) {
    SectionView3 view;
    view.origin = {0, 0, 2 * kR * k};
    const ViewGeometry3 g = sectionGeometry(w, view);
    ASSERT_EQ(g.discs.size(), std::size_t(kN * kN)) << "layer " << k;
    for (const ViewDisc3& d : g.discs) {
      const Vec3 x = w.particles.pos[d.particle];
      EXPECT_EQ(x.z, 2 * kR * k);
      EXPECT_DOUBLE_EQ(d.radius, kR);
      EXPECT_DOUBLE_EQ(d.centre.x, x.x);  // default frame: x right, y up
      EXPECT_DOUBLE_EQ(d.centre.y, x.y);
    }
  }
  std::printf("[ section ] z = z_k: %d discs of radius %.3e m per layer (closed form %d, %.3e)\n",
              kN * kN, kR, kN * kN, kR);
}

TEST(SphereSection, APlaneHalfARadiusOffTheLayerCutsItAtRootThreeOverTwoR) {
  const World3 w = cubicBlock();
  SectionView3 view;
  view.origin = {0, 0, 2 * kR * 2 + 0.5 * kR};
  const ViewGeometry3 g = sectionGeometry(w, view);
  ASSERT_EQ(g.discs.size(), std::size_t(kN * kN));
  const Real expected = 0.5 * std::sqrt(3.0) * kR;
  for (const ViewDisc3& d : g.discs) {
    EXPECT_EQ(w.particles.pos[d.particle].z, 4 * kR);
    EXPECT_NEAR(d.radius, expected, 1e-12 * kR);
    EXPECT_NEAR(d.depth, -0.5 * kR, 1e-12 * kR);
  }
  std::printf(
      "[ section ] z = z_2 + R/2: %zu discs, radius %.9e m, closed form sqrt(3)/2 R = %.9e\n",
      g.discs.size(), g.discs[0].radius, expected);
}

TEST(SphereSection, AnObliquePlaneCutsEachSphereAtTheClosedFormRadius) {
  const World3 w = cubicBlock();
  SectionView3 view;
  // (x - o) . n = (2 kR (a + b + c) - 12.8 kR) / sqrt 3: two diagonal layers
  // are cut, a + b + c = 6 at -0.46 kR and a + b + c = 7 at 0.69 kR.
  view.origin = {4.1 * kR, 3.7 * kR, 5.0 * kR};
  view.normal = {1, 1, 1};  // normalised by the frame
  view.up = {0, 0, 1};
  // The frame by hand: e_y = (-1, -1, 2)/sqrt 6, e_x = e_y x n = (-1, 1, 0)/sqrt 2.
  const Vec3 n = (1 / std::sqrt(3.0)) * Vec3{1, 1, 1};
  const Vec3 ey = (1 / std::sqrt(6.0)) * Vec3{-1, -1, 2};
  const Vec3 ex = (1 / std::sqrt(2.0)) * Vec3{-1, 1, 0};
  std::map<std::uint32_t, ViewDisc3> byParticle;
  for (const ViewDisc3& d : sectionGeometry(w, view).discs) byParticle[d.particle] = d;
  int cut = 0;
  Real minRadius = kR, maxRadius = 0;
  for (std::uint32_t p = 0; p < w.particles.size(); ++p) {
    const Vec3 r = w.particles.pos[p] - view.origin;
    const Real d = dot(r, n);
    const auto it = byParticle.find(p);
    if (std::abs(d) >= kR) {
      EXPECT_EQ(it, byParticle.end()) << "sphere " << p << " at distance " << d << " is not cut";
      continue;
    }
    ++cut;
    ASSERT_NE(it, byParticle.end()) << "sphere " << p << " at distance " << d << " is cut";
    const Real radius = std::sqrt(kR * kR - d * d);
    EXPECT_NEAR(it->second.radius, radius, 1e-12 * kR);
    EXPECT_NEAR(it->second.centre.x, dot(r, ex), 1e-12 * kR);
    EXPECT_NEAR(it->second.centre.y, dot(r, ey), 1e-12 * kR);
    minRadius = std::min(minRadius, radius);
    maxRadius = std::max(maxRadius, radius);
  }
  EXPECT_EQ(std::size_t(cut), byParticle.size());
  EXPECT_GT(cut, 10);
  std::printf("[ section ] oblique plane n = (1,1,1)/sqrt3: %d spheres cut, radii %.3e..%.3e m\n",
              cut, minRadius, maxRadius);
}

TEST(SphereSection, ABrokenBondWithinHalfADiameterOfThePlaneIsDrawnOneFartherIsNot) {
  World3 w = cubicBlock();
  const Real D = 2 * kR;
  // Bonds along x in layer c = 2 (z = 2D): contact points at z = 2D.
  addBond(w, at(1, 1, 2), at(2, 1, 2), BondStatus::Broken);
  addBond(w, at(1, 3, 2), at(2, 3, 2), BondStatus::Yielded);
  addBond(w, at(3, 3, 2), at(4, 3, 2), BondStatus::Intact);
  ASSERT_NEAR(meanSphereDiameter(w), D, 1e-12 * D);
  auto dotsAt = [&](Real offset) {
    SectionView3 view;
    view.origin = {0, 0, 2 * D + offset};
    return sectionGeometry(w, view).dots;
  };
  const std::vector<ViewDot3> near = dotsAt(0.4 * D), far = dotsAt(0.6 * D);
  ASSERT_EQ(near.size(), 2u) << "the broken and the yielded bond, not the intact one";
  EXPECT_EQ(near[0].status, BondStatus::Broken);
  EXPECT_NEAR(near[0].at.x, 3 * kR, 1e-12 * kR);  // x_i + R
  EXPECT_NEAR(near[0].at.y, 2 * kR, 1e-12 * kR);
  EXPECT_NEAR(near[0].depth, -0.4 * D, 1e-12 * kR);
  EXPECT_EQ(near[1].status, BondStatus::Yielded);
  EXPECT_EQ(dotsAt(-0.4 * D).size(), 2u) << "either side of the plane";
  EXPECT_TRUE(far.empty());
  EXPECT_TRUE(dotsAt(-0.6 * D).empty());
  std::printf("[ section ] damage dots at 0.4 D: %zu, at 0.6 D: %zu (expected 2, 0)\n", near.size(),
              far.size());
}

TEST(SphereProjection, EverySphereIsADiscOfItsRadiusDrawnFarToNear) {
  World3 w = cubicBlock();
  addBond(w, at(0, 0, 0), at(0, 0, 1), BondStatus::Broken);
  SectionView3 view;
  view.normal = {0.3, -0.2, 1};
  view.up = {0, 1, 0.1};
  const ViewGeometry3 g = projectionGeometry(w, view);
  ASSERT_EQ(g.discs.size(), w.particles.size());
  const PlaneFrame3 f = planeFrame(view);
  std::vector<bool> seen(w.particles.size(), false);
  for (std::size_t k = 0; k < g.discs.size(); ++k) {
    const ViewDisc3& d = g.discs[k];
    seen[d.particle] = true;
    EXPECT_EQ(d.radius, kR);
    EXPECT_NEAR(d.depth, dot(w.particles.pos[d.particle], f.n), 1e-12 * kR);
    if (k > 0) {
      EXPECT_LE(g.discs[k - 1].depth, d.depth) << "far first";
    }
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](bool s) { return s; }));
  // n has components (+, -, +): the farthest sphere is (0, kN-1, 0), the nearest (kN-1, 0, kN-1).
  EXPECT_EQ(g.discs.front().particle, at(0, kN - 1, 0));
  EXPECT_EQ(g.discs.back().particle, at(kN - 1, 0, kN - 1));
  ASSERT_EQ(g.dots.size(), 1u);
  EXPECT_EQ(g.dots[0].status, BondStatus::Broken);
  std::printf("[ projection ] %zu discs for %zu spheres, depth %.3e..%.3e m, %zu dot\n",
              g.discs.size(), w.particles.size(), g.discs.front().depth, g.discs.back().depth,
              g.dots.size());
  view.damageDots = false;
  EXPECT_TRUE(projectionGeometry(w, view).dots.empty());
}

TEST(SphereView, ABadPlaneIsRefused) {
  const World3 w = cubicBlock();
  SectionView3 zero;
  zero.normal = {};
  EXPECT_THROW(sectionGeometry(w, zero), std::invalid_argument);
  SectionView3 parallel;
  parallel.up = {0, 0, 2};
  EXPECT_THROW(projectionGeometry(w, parallel), std::invalid_argument);
  SectionView3 nan;
  nan.normal = {std::nan(""), 0, 1};
  EXPECT_THROW(sectionGeometry(w, nan), std::invalid_argument);
}

struct Pixel {
  int r, g, b;
};

struct Png {
  explicit Png(const fs::path& path) : s(cairo_image_surface_create_from_png(path.c_str())) {
    cairo_surface_flush(s);
  }
  ~Png() { cairo_surface_destroy(s); }
  Png(const Png&) = delete;
  Png& operator=(const Png&) = delete;
  bool ok() const { return cairo_surface_status(s) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(s); }
  int height() const { return cairo_image_surface_get_height(s); }
  Pixel at(int x, int y) const {
    const unsigned char* data = cairo_image_surface_get_data(s);
    const auto* px =
        reinterpret_cast<const std::uint32_t*>(data + y * cairo_image_surface_get_stride(s)) + x;
    return {int((*px >> 16) & 0xff), int((*px >> 8) & 0xff), int(*px & 0xff)};
  }
  cairo_surface_t* s;
};

std::uintmax_t sizeOf(const fs::path& p) { return fs::exists(p) ? fs::file_size(p) : 0; }

TEST(SpherePicture, SectionAndProjectionWritePngAndSvgOfTheExpectedSize) {
  World3 w = cubicBlock();
  addBond(w, at(1, 1, 2), at(2, 1, 2), BondStatus::Broken);
  const fs::path dir = fs::temp_directory_path() / "debond-picture3";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A window 100 um x 50 um over the block: at the default 1600 px width,
  // 16 px per um, a plot 800 px high; with a title and the scale bar the
  // font is max(12, round(1600 / 70)) = 23 px, the title band round(1.8 x 23)
  // = 41 px and the footer round(2.4 x 23) = 55 px: 896 px in all.
  const PictureBox box{{-20e-6, -10e-6}, {80e-6, 40e-6}};
  SectionView3 view;
  view.origin = {0, 0, 4 * kR};
  for (const Picture3Mode mode : {Picture3Mode::Section, Picture3Mode::Projection}) {
    const std::string name = mode == Picture3Mode::Section ? "section" : "projection";
    const fs::path png = dir / (name + ".png"), svg = dir / (name + ".svg");
    writeWorldPicture3(w, png, svg, name, view, mode, box);
    EXPECT_GT(sizeOf(png), 0u);
    ASSERT_GT(sizeOf(svg), 0u);
    std::ifstream in(svg);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(text.find("<svg"), std::string::npos);
    const Png image(png);
    ASSERT_TRUE(image.ok());
    EXPECT_EQ(image.width(), 1600);
    EXPECT_EQ(image.height(), 896);
    // Pixel of the point (x, y) (unit: m) of the plane.
    auto pixel = [&](Real x, Real y) {
      return image.at(int((x - box.lo.x) * 1.6e7), int(41 + (box.hi.y - y) * 1.6e7));
    };
    const Pixel centre = pixel(4 * kR + 0.3 * kR, 4 * kR + 0.3 * kR),
                outside = pixel(-15e-6, 35e-6);
    const Pixel dot = pixel(3 * kR, 2 * kR);
    std::printf(
        "[ picture3 ] %s: %dx%d px, png %ju B, svg %ju B; sphere rgb (%d,%d,%d), "
        "outside (%d,%d,%d), broken bond (%d,%d,%d)\n",
        name.c_str(), image.width(), image.height(), sizeOf(png), sizeOf(svg), centre.r, centre.g,
        centre.b, outside.r, outside.g, outside.b, dot.r, dot.g, dot.b);
    EXPECT_LT(centre.r, 140);  // matrix blue (0.36, 0.56, 0.86)
    EXPECT_GT(centre.b, 180);
    EXPECT_EQ(outside.r + outside.g + outside.b, 3 * 255) << "white outside the block";
    EXPECT_GT(dot.r, 180);
    EXPECT_LT(dot.g + dot.b, 160) << "red dot at the broken bond";
  }
  // A second write replaces the files, as the disc pictures do, and leaves no .tmp.
  writeWorldPicture3(w, dir / "section.png", dir / "section.svg", "again", view);
  EXPECT_TRUE(Png(dir / "section.png").ok());
  EXPECT_FALSE(fs::exists(dir / "section.png.tmp"));
  fs::remove_all(dir);
}

TEST(SpherePicture, AProjectionShowsTheNearerOfTwoOverlappingSpheres) {
  // Two spheres of different groups, one behind the other along z: the
  // projection seen from +z shows the one at larger z, seen from -z the other,
  // whatever the group order.
  World3 w;
  w.group("fibre");
  w.group("matrix");
  w.particles.add({0, 0, 0}, kR, 1200, 1, 0);       // fibre, far from +z
  w.particles.add({0, 0, 3 * kR}, kR, 1200, 1, 1);  // matrix, near from +z
  const fs::path dir = fs::temp_directory_path() / "debond-picture3-order";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const PictureBox box{{-2 * kR, -2 * kR}, {2 * kR, 2 * kR}};
  auto centreColour = [&](Vec3 normal) {
    SectionView3 view;
    view.normal = normal;
    writeWorldPicture3(w, dir / "p.png", {}, "", view, Picture3Mode::Projection, box);
    const Png image(dir / "p.png");
    EXPECT_TRUE(image.ok());
    return image.at(image.width() / 2 + 3, image.width() / 2 + 3);  // no title band
  };
  const Pixel fromAbove = centreColour({0, 0, 1}), fromBelow = centreColour({0, 0, -1});
  std::printf("[ picture3 ] overlap seen from +z rgb (%d,%d,%d), from -z (%d,%d,%d)\n", fromAbove.r,
              fromAbove.g, fromAbove.b, fromBelow.r, fromBelow.g, fromBelow.b);
  EXPECT_GT(fromAbove.b, fromAbove.g) << "matrix blue in front";
  EXPECT_GT(fromBelow.g, fromBelow.b) << "fibre green in front";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace debond
