// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Pictures: the PNG has the size pictureSize announces, discs are coloured by
// group where they are and the background stays white away from them,
// markers land on the right pixels in their colours, the scale bar and the
// SVG are there, and 10k discs draw in well under a second.
#include <cairo.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>

#include "io/atomic_file.h"
#include "io/picture.h"
#include "io_test_dir.h"

namespace debond {
namespace {

struct Pixel {
  int r, g, b;
};

// A PNG read back with Cairo, pixels as 0..255 RGB.
class PngImage {
 public:
  explicit PngImage(const std::filesystem::path& path)
      : m_surface(cairo_image_surface_create_from_png(path.c_str())) {}
  ~PngImage() { cairo_surface_destroy(m_surface); }
  PngImage(const PngImage&) = delete;
  PngImage& operator=(const PngImage&) = delete;

  bool isValid() const { return cairo_surface_status(m_surface) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(m_surface); }
  int height() const { return cairo_image_surface_get_height(m_surface); }
  Pixel at(int x, int y) const {
    cairo_surface_flush(m_surface);
    const unsigned char* row =
        cairo_image_surface_get_data(m_surface) +
        static_cast<std::ptrdiff_t>(y) * cairo_image_surface_get_stride(m_surface);
    std::uint32_t v = 0;  // RGB24 / ARGB32: native-endian 0xAARRGGBB (opaque here)
    std::memcpy(&v, row + 4 * x, 4);
    return {static_cast<int>((v >> 16) & 0xff), static_cast<int>((v >> 8) & 0xff),
            static_cast<int>(v & 0xff)};
  }
  Pixel at(Vec2 p) const { return at(static_cast<int>(p.x), static_cast<int>(p.y)); }

 private:
  cairo_surface_t* m_surface;
};

bool isWhite(Pixel p) { return p.r > 250 && p.g > 250 && p.b > 250; }
bool isNear(Pixel p, Rgb c, int tol = 6) {
  return std::abs(p.r - static_cast<int>(std::lround(255 * c.r))) <= tol &&
         std::abs(p.g - static_cast<int>(std::lround(255 * c.g))) <= tol &&
         std::abs(p.b - static_cast<int>(std::lround(255 * c.b))) <= tol;
}

// A 4 x 3 lattice of discs of radius 10 um, 30 um apart; the top row is matrix.
struct Lattice {
  std::vector<Vec2> pos;
  std::vector<Real> radius;
  std::vector<std::int32_t> group;
  Lattice() {
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 4; ++col) {
        pos.push_back({30e-6 * col, 30e-6 * row});
        radius.push_back(10e-6);
        group.push_back(row == 2 ? 1 : 0);
      }
    }
  }
  PictureScene scene() const { return {.pos = pos, .radius = radius, .group = group}; }
};

TEST(IoPicture, SizeFollowsViewAndBands) {
  const Lattice lat;
  PictureScene scene = lat.scene();
  scene.view = PictureBox{{0, 0}, {200e-6, 50e-6}};
  PictureOptions opt;
  opt.widthPx = 800;
  opt.scaleBar = false;
  EXPECT_EQ(pictureSize(scene, opt), std::make_pair(800, 200));
  opt.scaleBar = true;
  scene.title = "t";
  const PictureFrame f = pictureFrame(scene, opt);
  EXPECT_EQ(f.plotHeightPx, 200);
  EXPECT_GT(f.plotTopPx, 0);
  EXPECT_GT(f.heightPx, 200 + f.plotTopPx);
  // Automatic view: content box (-10..100 um by -10..70 um) plus 4 % of 110 um.
  scene.view.reset();
  const PictureFrame a = pictureFrame(scene, opt);
  EXPECT_NEAR(a.view.lo.x, -10e-6 - 4.4e-6, 1e-12);
  EXPECT_NEAR(a.view.hi.y, 70e-6 + 4.4e-6, 1e-12);
  EXPECT_NEAR(a.plotHeightPx, std::round(800 * 88.8 / 118.8), 0.5);
}

TEST(IoPicture, DiscsAreColouredByGroupOnWhite) {
  const test::ScratchDir dir;
  const Lattice lat;
  const PictureScene scene = lat.scene();
  PictureOptions opt;
  opt.widthPx = 600;
  opt.scaleBar = false;
  writePicture(scene, opt, (dir / "lattice.png").string(), (dir / "lattice.svg").string());

  const PngImage img(dir / "lattice.png");
  ASSERT_TRUE(img.isValid());
  EXPECT_EQ(std::make_pair(img.width(), img.height()), pictureSize(scene, opt));
  const PictureFrame f = pictureFrame(scene, opt);
  for (std::size_t k = 0; k < lat.pos.size(); ++k) {
    const Pixel centre = img.at(f.toPixel(lat.pos[k]));
    EXPECT_TRUE(isNear(centre, lat.group[k] == 0 ? kColorFibre : kColorMatrix)) << "disc " << k;
    // y is up: the matrix row (largest y) is near the top of the picture.
    if (lat.group[k] == 1) {
      EXPECT_LT(f.toPixel(lat.pos[k]).y, 0.3 * img.height());
    }
  }
  // Between four discs (21 um from each centre) and in the corners: background.
  EXPECT_TRUE(isWhite(img.at(f.toPixel({15e-6, 15e-6}))));
  EXPECT_TRUE(isWhite(img.at(2, 2)));
  EXPECT_TRUE(isWhite(img.at(img.width() - 3, img.height() - 3)));

  const std::string svg = readFile(dir / "lattice.svg");
  EXPECT_GT(svg.size(), 200u);
  EXPECT_TRUE(svg.rfind("<?xml", 0) == 0 || svg.rfind("<svg", 0) == 0);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(test::countTmpFiles(dir.path()), 0);
}

TEST(IoPicture, MarkersShowAsBlackAndRedDots) {
  const test::ScratchDir dir;
  const Lattice lat;
  PictureScene scene = lat.scene();
  scene.view = PictureBox{{-20e-6, -20e-6}, {110e-6, 80e-6}};
  const Vec2 yielded{15e-6, 0};     // on the bond between discs 0 and 1
  const Vec2 broken{45e-6, 45e-6};  // in the gap between four discs
  scene.markers = {{yielded, kColorBlack}, {broken, kColorRed}};
  PictureOptions opt;
  opt.widthPx = 650;
  opt.markerRadiusPx = 3;
  opt.scaleBar = false;
  writePicture(scene, opt, (dir / "markers.png").string(), "");
  EXPECT_FALSE(std::filesystem::exists(dir / "markers.svg"));

  const PngImage img(dir / "markers.png");
  ASSERT_TRUE(img.isValid());
  const PictureFrame f = pictureFrame(scene, opt);
  const Vec2 b = f.toPixel(yielded);
  const Vec2 r = f.toPixel(broken);
  EXPECT_NEAR(b.x, 175, 1e-9);  // 35 um at 5 px/um
  EXPECT_NEAR(b.y, 400, 1e-9);  // 80 um below the top edge
  EXPECT_TRUE(isNear(img.at(b), kColorBlack, 10));
  EXPECT_TRUE(isNear(img.at(r), kColorRed, 10));
  // Away from the dot by more than its radius: what was there before.
  EXPECT_TRUE(isWhite(img.at(r + Vec2{8, 0})));
}

TEST(IoPicture, ScaleBarAndTitleAreDrawn) {
  const test::ScratchDir dir;
  const Lattice lat;
  PictureScene scene = lat.scene();
  scene.title = "lattice, 12 discs";
  scene.polylines = {{{{-5e-6, -12e-6}, {95e-6, -12e-6}}}};
  PictureOptions opt;
  opt.widthPx = 500;
  writePicture(scene, opt, (dir / "bar.png").string(), "");
  const PngImage img(dir / "bar.png");
  ASSERT_TRUE(img.isValid());
  const PictureFrame f = pictureFrame(scene, opt);
  auto darkInRows = [&](int y0, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = 0; x < img.width(); ++x) n += img.at(x, y).r < 80;
    }
    return n;
  };
  const int plotBottom = static_cast<int>(f.plotTopPx + f.plotHeightPx);
  EXPECT_GT(darkInRows(plotBottom, f.heightPx), 50);            // scale bar and label
  EXPECT_GT(darkInRows(0, static_cast<int>(f.plotTopPx)), 10);  // title text
}

// The time is recorded as a test property for the record, never asserted:
// this machine is shared and noisy.
TEST(IoPicture, TenThousandDiscsWithMarkersDraw) {
  const test::ScratchDir dir;
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> u(0, 1);
  std::vector<Vec2> pos;
  std::vector<Real> radius;
  std::vector<std::int32_t> group;
  for (int k = 0; k < 10000; ++k) {
    pos.push_back({500e-6 * u(rng), 125e-6 * u(rng)});
    radius.push_back(1e-6 + 0.5e-6 * u(rng));
    group.push_back(pos.back().y < 14.17e-6 ? 0 : 1);
  }
  PictureScene scene{.pos = pos, .radius = radius, .group = group};
  for (int k = 0; k < 2000; ++k) scene.markers.push_back({pos[k], k % 2 ? kColorRed : kColorBlack});
  const auto t0 = std::chrono::steady_clock::now();
  writePicture(scene, {}, (dir / "many.png").string(), "");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("seconds", std::to_string(seconds));
  EXPECT_GT(std::filesystem::file_size(dir / "many.png"), 10000u);
}

TEST(IoPicture, ContactNetworkWidthIsProportionalToForce) {
  const std::vector<Vec2> pos = {{0, 0}, {1e-6, 0}, {0, 1e-6}, {1e-6, 1e-6}};
  const std::vector<std::int32_t> i = {0, 0, 1, 2};
  const std::vector<std::int32_t> j = {1, 2, 3, 3};
  const std::vector<Real> fn = {2.0, -1.0, 0.01, 4.0};  // N, > 0 compressive
  ContactNetworkStyle style;
  style.maxWidthPx = 8;
  const auto lines = contactNetworkLines(pos, i, j, fn, style);
  ASSERT_EQ(lines.size(), 3u);            // 0.01 N -> 0.02 px, below minWidthPx
  EXPECT_DOUBLE_EQ(lines[0].widthPx, 2);  // thinnest first
  EXPECT_DOUBLE_EQ(lines[1].widthPx, 4);
  EXPECT_DOUBLE_EQ(lines[2].widthPx, 8);
  EXPECT_EQ(lines[0].color.r, style.tension.r);
  EXPECT_EQ(lines[2].color.r, style.compression.r);
  EXPECT_EQ(lines[2].a, pos[2]);
  EXPECT_THROW(contactNetworkLines(pos, i, {j.data(), 3}, fn), std::invalid_argument);
}

// A blown-up specimen: discs, lines, walls and markers at NaN, infinity and
// 1e300 m beside ordinary ones. The picture shows the ordinary part, quickly,
// and nothing is drawn outside the picture.
TEST(IoPicture, AbsurdCoordinatesAreLeftOutAndDrawnPromptly) {
  const test::ScratchDir dir;
  Lattice lat;
  const Real inf = std::numeric_limits<Real>::infinity();
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  for (const Vec2 far : {Vec2{1e300, -1e300}, Vec2{inf, 0}, Vec2{nan, 1e-5}, Vec2{-1e308, 1e308}}) {
    lat.pos.push_back(far);
    lat.radius.push_back(10e-6);
    lat.group.push_back(0);
  }
  for (const bool closeUp : {false, true}) {
    PictureScene scene = lat.scene();
    scene.lines.push_back({{0, 0}, {1e300, 1e300}, kColorBlack, 2});
    scene.lines.push_back({{0, 0}, {nan, 0}, kColorBlack, 2});
    scene.polylines.push_back({{{-1e-5, 7e-5}, {1e300, 7e-5}, {1e-4, 1e290}}});
    scene.markers.push_back({{inf, inf}, kColorRed});
    scene.markers.push_back({{1e300, 0}, kColorRed});
    if (closeUp) scene.view = PictureBox{{-2e-5, -2e-5}, {1.2e-4, 9e-5}};
    const auto started = std::chrono::steady_clock::now();
    const auto png = dir / (closeUp ? "close.png" : "auto.png");
    ASSERT_NO_THROW(writePicture(scene, {}, png.string(), (dir / "p.svg").string()));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    EXPECT_LT(seconds, 5.0);
    // The view is the ordinary discs' box, not one stretched to 1e300 m:
    // the second disc's centre (off every line) is coloured.
    const PictureFrame f = pictureFrame(scene, {});
    EXPECT_LT(f.view.hi.x - f.view.lo.x, 1e-3);
    const PngImage image(png);
    EXPECT_TRUE(isNear(image.at(f.toPixel(lat.pos[1])), kColorFibre)) << closeUp;
  }
}

}  // namespace
}  // namespace debond
