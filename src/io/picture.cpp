// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Cairo drawing of a PictureScene. One function draws onto any cairo_t, and
// is run twice: onto an image surface (PNG) and onto an SVG surface, each
// streamed into a string and written with writeFileAtomic. Coordinates are
// converted to pixels here (PictureFrame::toPixel) rather than through a
// Cairo matrix, so that line widths and dot radii stay in pixels.
#include "io/picture.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "io/atomic_file.h"

namespace debond {
namespace {

constexpr double kTwoPi = 2 * kPi;
constexpr int kMaxPixels = 32767;  // Cairo's image surface limit per side

cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void checkStatus(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("cairo: ") + what + ": " + cairo_status_to_string(status));
  }
}

void setColor(cairo_t* cr, Rgb c, double alpha = 1) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

bool sameColor(Rgb a, Rgb b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

// Coordinates beyond this (unit: m) are a blow-up, not a specimen: they are
// left out of the automatic view, and nothing is handed to Cairo outside the
// picture (Cairo's fixed-point coordinates overflow and its rasteriser can
// spend minutes on a path a light year long).
constexpr Real kAbsurdMetres = 1e30;

bool drawable(Vec2 p) { return std::abs(p.x) < kAbsurdMetres && std::abs(p.y) < kAbsurdMetres; }

// The part of segment [a, b] (pixels) inside the box [lo, hi] (Liang-Barsky);
// false when none of it is, or a coordinate is not finite.
bool clipSegment(Vec2& a, Vec2& b, Vec2 lo, Vec2 hi) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
    return false;
  double t0 = 0, t1 = 1;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - lo.x, hi.x - a.x, a.y - lo.y, hi.y - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const Vec2 a0 = a;
  a = {a0.x + t0 * dx, a0.y + t0 * dy};
  b = {a0.x + t1 * dx, a0.y + t1 * dy};
  return true;
}

// The pixel box that strokes are clipped to: the picture and a margin wider
// than any line width.
struct PixelBox {
  Vec2 lo, hi;
};
PixelBox strokeBox(const PictureFrame& f) {
  const double m = 64;
  return {{-m, -m}, {f.widthPx + m, f.heightPx + m}};
}

// The box of everything in the scene, or nothing if the scene is empty.
std::optional<PictureBox> contentBox(const PictureScene& scene) {
  constexpr Real kInf = std::numeric_limits<Real>::infinity();
  PictureBox b{{kInf, kInf}, {-kInf, -kInf}};
  auto grow = [&b](Vec2 p, Real r) {
    if (!drawable(p) || !(std::abs(r) < kAbsurdMetres)) return;
    b.lo.x = std::min(b.lo.x, p.x - r);
    b.lo.y = std::min(b.lo.y, p.y - r);
    b.hi.x = std::max(b.hi.x, p.x + r);
    b.hi.y = std::max(b.hi.y, p.y + r);
  };
  for (std::size_t k = 0; k < scene.pos.size(); ++k) grow(scene.pos[k], scene.radius[k]);
  for (const PictureMarker& m : scene.markers) grow(m.at, 0);
  for (const PictureLine& l : scene.lines) {
    grow(l.a, 0);
    grow(l.b, 0);
  }
  for (const PicturePolyline& p : scene.polylines) {
    for (const Vec2 q : p.points) grow(q, 0);
  }
  if (!(b.lo.x <= b.hi.x)) return std::nullopt;
  return b;
}

// Text at a baseline position, in the frame's font size.
void drawText(cairo_t* cr, const PictureFrame& f, double x, double baseline,
              const std::string& text) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, f.fontPx);
  setColor(cr, kColorBlack);
  cairo_move_to(cr, x, baseline);
  cairo_show_text(cr, text.c_str());
  cairo_new_path(cr);
}

// The largest 1, 2 or 5 x 10^k micrometres that is at most `maxUm`.
double niceLengthUm(double maxUm) {
  const double decade = std::pow(10.0, std::floor(std::log10(maxUm)));
  for (const double m : {5.0, 2.0, 1.0}) {
    if (m * decade <= maxUm * (1 + 1e-12)) return m * decade;
  }
  return decade;
}

std::string scaleLabel(double um) {
  char buf[48];
  if (um >= 1000)
    std::snprintf(buf, sizeof buf, "%g mm", um / 1000);
  else
    std::snprintf(buf, sizeof buf, "%g \u00b5m", um);
  return buf;
}

void drawScaleBar(cairo_t* cr, const PictureFrame& f) {
  const double viewUm = (f.view.hi.x - f.view.lo.x) * 1e6;
  const double um = niceLengthUm(0.25 * viewUm);
  const double lengthPx = um * 1e-6 * f.pxPerMetre;
  const double x0 = std::round(f.fontPx);
  const double yMid =
      f.plotTopPx + f.plotHeightPx + 0.5 * (f.heightPx - f.plotTopPx - f.plotHeightPx);
  const double bar = std::max(2.0, std::round(0.35 * f.fontPx));
  setColor(cr, kColorBlack);
  cairo_rectangle(cr, x0, yMid - 0.5 * bar, lengthPx, bar);
  cairo_fill(cr);
  drawText(cr, f, x0 + lengthPx + 0.6 * f.fontPx, yMid + 0.35 * f.fontPx, scaleLabel(um));
}

void drawDiscs(cairo_t* cr, const PictureScene& scene, const PictureOptions& opt,
               const PictureFrame& f) {
  const std::size_t n = scene.pos.size();
  if (n == 0) return;
  auto groupOf = [&](std::size_t k) { return scene.group.empty() ? 0 : scene.group[k]; };
  auto colorOf = [&](std::int32_t g) {
    return (g >= 0 && static_cast<std::size_t>(g) < scene.groupColors.size())
               ? scene.groupColors[g]
               : defaultGroupColor(g);
  };
  // One path per group, so Cairo rasterises thousands of discs in one fill.
  // In the given order: one path per run of equal groups, or per disc when
  // outlined (an outline must not show through the discs drawn over it).
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (!opt.keepDiscOrder) {
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return groupOf(a) < groupOf(b); });
  }
  const bool onePerPath = opt.keepDiscOrder && opt.outlines;
  const PictureBox& v = f.view;
  cairo_set_line_width(cr, opt.outlineWidthPx);
  for (std::size_t begin = 0; begin < n;) {
    const std::int32_t g = groupOf(order[begin]);
    std::size_t end = begin;
    cairo_new_path(cr);
    for (; end < n && groupOf(order[end]) == g && !(onePerPath && end > begin); ++end) {
      const std::size_t k = order[end];
      const Vec2 p = scene.pos[k];
      const Real r = scene.radius[k];
      // Written so that NaN coordinates fail it too: only discs that overlap the view.
      if (!(p.x + r >= v.lo.x && p.x - r <= v.hi.x && p.y + r >= v.lo.y && p.y - r <= v.hi.y))
        continue;
      if (!(r * f.pxPerMetre < 4.0 * kMaxPixels)) continue;  // a disc larger than any picture
      const Vec2 c = f.toPixel(p);
      cairo_new_sub_path(cr);
      cairo_arc(cr, c.x, c.y, r * f.pxPerMetre, 0, kTwoPi);
    }
    setColor(cr, colorOf(g), opt.discAlpha);
    if (opt.outlines) {
      cairo_fill_preserve(cr);
      setColor(cr, opt.outlineColor);
      cairo_stroke(cr);
    } else {
      cairo_fill(cr);
    }
    begin = end;
  }
}

// Lines in runs of equal colour and width, one stroke per run.
void drawLines(cairo_t* cr, const std::vector<PictureLine>& lines, const PictureFrame& f) {
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  const PixelBox box = strokeBox(f);
  for (std::size_t begin = 0; begin < lines.size();) {
    const PictureLine& first = lines[begin];
    std::size_t end = begin;
    cairo_new_path(cr);
    for (; end < lines.size() && sameColor(lines[end].color, first.color) &&
           lines[end].widthPx == first.widthPx;
         ++end) {
      Vec2 a = f.toPixel(lines[end].a);
      Vec2 b = f.toPixel(lines[end].b);
      if (!clipSegment(a, b, box.lo, box.hi)) continue;
      cairo_move_to(cr, a.x, a.y);
      cairo_line_to(cr, b.x, b.y);
    }
    setColor(cr, first.color);
    cairo_set_line_width(cr, first.widthPx);
    cairo_stroke(cr);
    begin = end;
  }
}

void drawPolylines(cairo_t* cr, const std::vector<PicturePolyline>& polylines,
                   const PictureFrame& f) {
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const PicturePolyline& pl : polylines) {
    if (pl.points.empty()) continue;
    cairo_new_path(cr);
    const PixelBox box = strokeBox(f);
    const bool inside = std::all_of(pl.points.begin(), pl.points.end(), [&](Vec2 q) {
      const Vec2 p = f.toPixel(q);
      return p.x >= box.lo.x && p.x <= box.hi.x && p.y >= box.lo.y && p.y <= box.hi.y;
    });
    if (inside) {
      for (const Vec2 q : pl.points) {
        const Vec2 p = f.toPixel(q);
        cairo_line_to(cr, p.x, p.y);
      }
      if (pl.isClosed) cairo_close_path(cr);
    } else {
      // Segment by segment, each clipped to the picture.
      const std::size_t segments = pl.points.size() - (pl.isClosed ? 0 : 1);
      for (std::size_t k = 0; k < segments; ++k) {
        Vec2 a = f.toPixel(pl.points[k]);
        Vec2 b = f.toPixel(pl.points[(k + 1) % pl.points.size()]);
        if (!clipSegment(a, b, box.lo, box.hi)) continue;
        cairo_move_to(cr, a.x, a.y);
        cairo_line_to(cr, b.x, b.y);
      }
    }
    setColor(cr, pl.color);
    cairo_set_line_width(cr, pl.widthPx);
    cairo_stroke(cr);
  }
}

void drawMarkers(cairo_t* cr, const std::vector<PictureMarker>& markers, double radiusPx,
                 const PictureFrame& f) {
  for (std::size_t begin = 0; begin < markers.size();) {
    std::size_t end = begin;
    cairo_new_path(cr);
    const PixelBox box = strokeBox(f);
    for (; end < markers.size() && sameColor(markers[end].color, markers[begin].color); ++end) {
      const Vec2 c = f.toPixel(markers[end].at);
      if (!(c.x >= box.lo.x && c.x <= box.hi.x && c.y >= box.lo.y && c.y <= box.hi.y)) continue;
      cairo_new_sub_path(cr);
      cairo_arc(cr, c.x, c.y, radiusPx, 0, kTwoPi);
    }
    setColor(cr, markers[begin].color);
    cairo_fill(cr);
    begin = end;
  }
}

void drawScene(cairo_t* cr, const PictureScene& scene, const PictureOptions& opt,
               const PictureFrame& f) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  if (!scene.title.empty())
    drawText(cr, f, std::round(f.fontPx), std::round(1.3 * f.fontPx), scene.title);

  cairo_save(cr);
  cairo_rectangle(cr, 0, f.plotTopPx, f.widthPx, f.plotHeightPx);
  cairo_clip(cr);
  drawDiscs(cr, scene, opt, f);
  drawLines(cr, scene.lines, f);
  drawPolylines(cr, scene.polylines, f);
  drawMarkers(cr, scene.markers, opt.markerRadiusPx, f);
  cairo_restore(cr);

  if (opt.scaleBar) drawScaleBar(cr, f);
}

}  // namespace

Rgb defaultGroupColor(std::int32_t group) {
  static constexpr Rgb kPalette[] = {
      kColorFibre,        kColorMatrix,       {0.95, 0.60, 0.15}, {0.60, 0.40, 0.75},
      {0.65, 0.45, 0.30}, {0.55, 0.55, 0.55}, {0.90, 0.50, 0.70}, {0.20, 0.70, 0.75},
  };
  constexpr auto kCount = static_cast<std::int32_t>(std::size(kPalette));
  if (group < 0) return {0.7, 0.7, 0.7};
  return kPalette[group % kCount];
}

PictureFrame pictureFrame(const PictureScene& scene, const PictureOptions& opt) {
  if (scene.radius.size() != scene.pos.size()) {
    throw std::invalid_argument("picture: radius and pos differ in size");
  }
  if (!scene.group.empty() && scene.group.size() != scene.pos.size()) {
    throw std::invalid_argument("picture: group and pos differ in size");
  }
  if (opt.widthPx < 16 || opt.widthPx > kMaxPixels) {
    throw std::invalid_argument("picture: widthPx must be in 16..32767");
  }
  PictureFrame f;
  f.widthPx = opt.widthPx;
  if (scene.view) {
    f.view = *scene.view;
    if (!(f.view.lo.x < f.view.hi.x && f.view.lo.y < f.view.hi.y)) {
      throw std::invalid_argument("picture: view must have lo < hi on both axes");
    }
  } else {
    // An empty scene gets a 1 mm window; a degenerate one is padded to a square.
    PictureBox b = contentBox(scene).value_or(PictureBox{{0, 0}, {1e-3, 1e-3}});
    const Real side = std::max(b.hi.x - b.lo.x, b.hi.y - b.lo.y);
    const Real margin = side > 0 ? opt.marginFraction * side : 1e-6;
    const Real minHalf = 0.5 * (side > 0 ? 0.01 * side : 1e-6);
    for (Real* lo : {&b.lo.x, &b.lo.y}) *lo -= margin;
    for (Real* hi : {&b.hi.x, &b.hi.y}) *hi += margin;
    // Keep at least a sliver on each axis (a line of discs, a single wall).
    if (b.hi.y - b.lo.y < 2 * minHalf) {
      b.lo.y -= minHalf;
      b.hi.y += minHalf;
    }
    if (b.hi.x - b.lo.x < 2 * minHalf) {
      b.lo.x -= minHalf;
      b.hi.x += minHalf;
    }
    f.view = b;
  }
  f.pxPerMetre = opt.widthPx / (f.view.hi.x - f.view.lo.x);
  f.fontPx = opt.fontPx > 0 ? opt.fontPx : std::max(12.0, std::round(opt.widthPx / 70.0));
  f.plotTopPx = scene.title.empty() ? 0 : std::round(1.8 * f.fontPx);
  f.plotHeightPx = std::max(1.0, std::round((f.view.hi.y - f.view.lo.y) * f.pxPerMetre));
  const double footer = opt.scaleBar ? std::round(2.4 * f.fontPx) : 0;
  const double height = f.plotTopPx + f.plotHeightPx + footer;
  if (height > kMaxPixels) throw std::invalid_argument("picture: height exceeds 32767 pixels");
  f.heightPx = static_cast<int>(height);
  return f;
}

std::pair<int, int> pictureSize(const PictureScene& scene, const PictureOptions& options) {
  const PictureFrame f = pictureFrame(scene, options);
  return {f.widthPx, f.heightPx};
}

void writePicture(const PictureScene& scene, const PictureOptions& options,
                  const std::string& pngPath, const std::string& svgPath) {
  const PictureFrame f = pictureFrame(scene, options);

  cairo_surface_t* image = cairo_image_surface_create(CAIRO_FORMAT_RGB24, f.widthPx, f.heightPx);
  cairo_t* cr = cairo_create(image);
  drawScene(cr, scene, options, f);
  const cairo_status_t drawStatus = cairo_status(cr);
  cairo_destroy(cr);
  std::string png;
  const cairo_status_t pngStatus =
      drawStatus != CAIRO_STATUS_SUCCESS
          ? drawStatus
          : cairo_surface_write_to_png_stream(image, appendToString, &png);
  cairo_surface_destroy(image);
  checkStatus(pngStatus, pngPath.c_str());
  writeFileAtomic(pngPath, png);

  if (svgPath.empty()) return;
  std::string svg;
  cairo_surface_t* vector =
      cairo_svg_surface_create_for_stream(appendToString, &svg, f.widthPx, f.heightPx);
  cairo_svg_surface_set_document_unit(vector, CAIRO_SVG_UNIT_PX);
  cr = cairo_create(vector);
  drawScene(cr, scene, options, f);
  const cairo_status_t svgDraw = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(vector);  // the SVG is streamed out here
  const cairo_status_t svgStatus =
      svgDraw != CAIRO_STATUS_SUCCESS ? svgDraw : cairo_surface_status(vector);
  cairo_surface_destroy(vector);
  checkStatus(svgStatus, svgPath.c_str());
  writeFileAtomic(svgPath, svg);
}

std::vector<PictureLine> contactNetworkLines(std::span<const Vec2> pos,
                                             std::span<const std::int32_t> i,
                                             std::span<const std::int32_t> j,
                                             std::span<const Real> normalForce,
                                             const ContactNetworkStyle& style) {
  if (i.size() != j.size() || i.size() != normalForce.size()) {
    throw std::invalid_argument("contactNetworkLines: i, j and normalForce differ in size");
  }
  Real fMax = style.forceForMaxWidth;
  if (fMax <= 0) {
    for (const Real fn : normalForce) fMax = std::max(fMax, std::abs(fn));
  }
  std::vector<PictureLine> lines;
  if (fMax <= 0) return lines;
  const auto n = static_cast<std::int64_t>(pos.size());
  lines.reserve(i.size());
  for (std::size_t k = 0; k < i.size(); ++k) {
    if (i[k] < 0 || i[k] >= n || j[k] < 0 || j[k] >= n) {
      throw std::invalid_argument("contactNetworkLines: index outside pos");
    }
    const double width = style.maxWidthPx * std::abs(normalForce[k]) / fMax;
    if (width < style.minWidthPx) continue;
    lines.push_back(
        {pos[i[k]], pos[j[k]], normalForce[k] > 0 ? style.compression : style.tension, width});
  }
  // Thin first, so that the few thick chains are drawn on top.
  std::stable_sort(lines.begin(), lines.end(), [&](const PictureLine& a, const PictureLine& b) {
    return a.widthPx < b.widthPx;
  });
  return lines;
}

}  // namespace debond
