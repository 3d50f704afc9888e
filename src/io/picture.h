// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Pictures of a specimen as PNG and SVG, drawn with Cairo (docs/virtual-tests.md
// sections 6-7: fibre green, matrix blue, yielded bonds black dots, broken
// bonds red dots, the contact network near the blade). The input is a plain
// scene (spans of positions, radii and groups, plus markers, lines and wall
// polylines); this file never sees the engine and chooses no physics colours
// except a default group palette. Layout, top to bottom: a title band (when
// there is a title), the plot (the view in metres, y up, aspect ratio kept,
// `widthPx` wide), a footer band with a scale bar (when asked). Discs are
// filled, one Cairo path per group colour, so ~10k discs take a few
// milliseconds; outlines are optional.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/vec2.h"

namespace debond {

/// A colour, each component in [0, 1].
struct Rgb {
  double r = 0;
  double g = 0;
  double b = 0;
};

inline constexpr Rgb kColorBlack{0, 0, 0};
inline constexpr Rgb kColorRed{0.86, 0.08, 0.06};
inline constexpr Rgb kColorFibre{0.30, 0.69, 0.29};   ///< default group 0 (fibre green)
inline constexpr Rgb kColorMatrix{0.36, 0.56, 0.86};  ///< default group 1 (matrix blue)

/// An axis-aligned window of the specimen (unit: m), lo < hi.
struct PictureBox {
  Vec2 lo{};
  Vec2 hi{};
};

/// A filled dot of options.markerRadiusPx, drawn above everything else
/// (bond states: the caller picks the colours, e.g. yielded black, broken red).
struct PictureMarker {
  Vec2 at{};  ///< (unit: m)
  Rgb color{};
};

/// A straight segment (contact network, force chains, bonds).
struct PictureLine {
  Vec2 a{};  ///< (unit: m)
  Vec2 b{};  ///< (unit: m)
  Rgb color{};
  double widthPx = 1;  ///< stroke width in pixels, > 0
};

/// A wall: an open (or closed) polyline through `points`.
struct PicturePolyline {
  std::vector<Vec2> points{};  ///< (unit: m)
  Rgb color{0.25, 0.25, 0.25};
  double widthPx = 2;
  bool isClosed = false;
};

/// What to draw. The spans are views; they must outlive writePicture.
struct PictureScene {
  std::span<const Vec2> pos{};            ///< disc centres (unit: m)
  std::span<const Real> radius{};         ///< disc radii (unit: m), pos.size() entries
  std::span<const std::int32_t> group{};  ///< group per disc; empty = all group 0
  /// Fill colour per group id. Missing or negative ids use the default
  /// palette (defaultGroupColor).
  std::vector<Rgb> groupColors{};
  std::vector<PictureMarker> markers{};
  std::vector<PictureLine> lines{};          ///< drawn above the discs
  std::vector<PicturePolyline> polylines{};  ///< walls, above the lines
  /// Window to show (close-ups; discs outside it are skipped). Without it, the
  /// bounding box of everything plus options.marginFraction.
  std::optional<PictureBox> view{};
  std::string title{};  ///< drawn in a band above the plot when non-empty
};

struct PictureOptions {
  int widthPx = 1600;           ///< picture width in pixels, 16..32767
  bool scaleBar = true;         ///< footer band with a 1/2/5 x 10^k um scale bar
  double markerRadiusPx = 2.5;  ///< radius of the marker dots in pixels
  bool outlines = false;        ///< stroke every disc (slower; useful for close-ups)
  /// Draw the discs in the order given, each over the ones before it (a
  /// painter's order, e.g. spheres far to near), instead of grouped by colour.
  bool keepDiscOrder = false;
  Rgb outlineColor{0.1, 0.1, 0.1};
  double outlineWidthPx = 0.5;
  double discAlpha = 1;  ///< opacity of the disc fill, (0, 1]; lower it under a contact network
  double marginFraction = 0.04;  ///< margin of the automatic view, as a fraction of its larger side
  double fontPx = 0;             ///< text height in pixels; 0 = max(12, widthPx / 70)
};

/// Where the plot lies in the picture and how metres map to pixels.
struct PictureFrame {
  int widthPx = 0;          ///< whole picture
  int heightPx = 0;         ///< whole picture: title band + plot + footer band
  PictureBox view{};        ///< window shown (unit: m)
  double pxPerMetre = 0;    ///< same on both axes
  double plotTopPx = 0;     ///< top edge of the plot (height of the title band)
  double plotHeightPx = 0;  ///< plot height
  double fontPx = 0;        ///< text height

  /// Pixel position (x right, y down, origin at the picture's top-left
  /// corner, pixel centres at +0.5) of a point in metres.
  Vec2 toPixel(Vec2 p) const {
    return {(p.x - view.lo.x) * pxPerMetre, plotTopPx + (view.hi.y - p.y) * pxPerMetre};
  }
};

/// The colour of group `group` in the default palette: 0 fibre green,
/// 1 matrix blue, then orange, purple, brown, grey, ...; negative ids grey.
Rgb defaultGroupColor(std::int32_t group);

/// The layout writePicture will use. Throws std::invalid_argument on a bad
/// view, width or an oversized picture.
PictureFrame pictureFrame(const PictureScene& scene, const PictureOptions& options);

/// {width, height} in pixels of the picture writePicture writes.
std::pair<int, int> pictureSize(const PictureScene& scene, const PictureOptions& options);

/// Draw the scene and write it as PNG to `pngPath` and, if `svgPath` is not
/// empty, as SVG (px units) to `svgPath`. Both files are written atomically.
/// Throws std::runtime_error on a Cairo or I/O failure.
void writePicture(const PictureScene& scene, const PictureOptions& options,
                  const std::string& pngPath, const std::string& svgPath = {});

/// How contactNetworkLines turns forces into lines.
struct ContactNetworkStyle {
  double maxWidthPx = 4;        ///< width of the line carrying `forceForMaxWidth`
  double minWidthPx = 0.25;     ///< thinner lines (small forces) are left out
  double forceForMaxWidth = 0;  ///< (unit: N); 0 = the largest |force| given
  Rgb compression{0.1, 0.1,
                  0.1};  ///< colour for force > 0 (docs/models.md section 1: Fn > 0 is compressive)
  Rgb tension{0.85, 0.1, 0.75};  ///< colour for force < 0
};

/// Lines between the centres of each interacting pair (i[k], j[k]) with a
/// width proportional to |normalForce[k]| (unit: N, > 0 compressive), for
/// the contact network / force chain pictures. Throws std::invalid_argument
/// on mismatched sizes or an index outside `pos`.
std::vector<PictureLine> contactNetworkLines(std::span<const Vec2> pos,
                                             std::span<const std::int32_t> i,
                                             std::span<const std::int32_t> j,
                                             std::span<const Real> normalForce,
                                             const ContactNetworkStyle& style = {});

}  // namespace debond
