// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Regions in scenario files: inline tables with a `shape` and that shape's
// keys, nested through `parts` for unions and differences. Keys of another
// shape are reported as not applying ("key 'center' does not apply to shape
// 'rectangle'"), so that a mistyped shape is not silently a rectangle.
#include <fmt/format.h>

#include "scenario/sections.h"

namespace debond {

namespace {

// Deep enough for any sensible region; guards the recursion against a hostile file.
constexpr int kMaxRegionDepth = 32;

const std::vector<std::pair<std::string, RegionDef::Shape>> kShapes = {
    {"rectangle", RegionDef::Shape::Rectangle},
    {"ellipse", RegionDef::Shape::Ellipse},
    {"half_ellipse", RegionDef::Shape::HalfEllipse},
    {"union", RegionDef::Shape::Union},
    {"difference", RegionDef::Shape::Difference}};

// The keys of each shape, for "does not apply" messages.
std::vector<std::string_view> keysOf(RegionDef::Shape s) {
  switch (s) {
    case RegionDef::Shape::Rectangle:
      return {"min", "max"};
    case RegionDef::Shape::Ellipse:
      return {"center", "semi_axes"};
    case RegionDef::Shape::HalfEllipse:
      return {"center", "semi_axes", "half"};
    case RegionDef::Shape::Union:
    case RegionDef::Shape::Difference:
      return {"parts"};
  }
  return {};
}

bool readRegionTable(DiagnosticSink& sink, const toml::table& t, const std::string& path,
                     RegionDef& out, int depth) {
  TableReader q(sink, t, path);
  RegionDef d;
  std::string shapeName;
  if (!q.choice("shape", d.shape, kShapes, Need::Required)) {
    // Without a valid shape the other keys cannot be judged; accept them quietly.
    for (const auto& [name, shape] : kShapes)
      for (std::string_view k : keysOf(shape)) q.node(k);
    q.finish();
    return false;
  }
  for (const auto& [name, shape] : kShapes)
    if (shape == d.shape) shapeName = name;
  for (const auto& [name, shape] : kShapes)
    for (std::string_view k : keysOf(shape)) q.notHere(k, fmt::format("to shape '{}'", shapeName));

  bool ok = true;
  switch (d.shape) {
    case RegionDef::Shape::Rectangle: {
      const bool corners = q.vec2("min", d.min, quantity::kLength, Need::Required) &
                           q.vec2("max", d.max, quantity::kLength, Need::Required);
      if (corners && !(d.max.x > d.min.x && d.max.y > d.min.y)) {
        q.error("max", fmt::format("max [{}, {}] must be above and to the right of min [{}, {}]",
                                   d.max.x, d.max.y, d.min.x, d.min.y));
        ok = false;
      }
      ok &= corners;
      break;
    }
    case RegionDef::Shape::Ellipse:
    case RegionDef::Shape::HalfEllipse: {
      ok &= q.vec2("center", d.center, quantity::kLength, Need::Required);
      if (q.vec2("semi_axes", d.semiAxes, quantity::kLength, Need::Required)) {
        if (!(d.semiAxes.x > 0 && d.semiAxes.y > 0)) {
          q.error("semi_axes", fmt::format("semi_axes must both be > 0, got [{}, {}]", d.semiAxes.x,
                                           d.semiAxes.y));
          ok = false;
        }
      } else {
        ok = false;
      }
      if (d.shape == RegionDef::Shape::HalfEllipse) {
        if (q.has("half"))
          ok &= q.choice("half", d.upperHalf, {{"upper", true}, {"lower", false}});
        else
          q.node("half");
      }
      break;
    }
    case RegionDef::Shape::Union:
    case RegionDef::Shape::Difference: {
      const toml::array* parts = q.array("parts", Need::Required);
      if (!parts) {
        ok = false;
        break;
      }
      if (parts->size() < 2) {
        q.error("parts",
                fmt::format("a {} needs at least 2 parts, got {}", shapeName, parts->size()));
        ok = false;
      }
      if (depth >= kMaxRegionDepth) {
        q.error("parts", fmt::format("regions nest deeper than {} levels", kMaxRegionDepth));
        ok = false;
        break;
      }
      for (std::size_t i = 0; i < parts->size(); ++i) {
        const toml::node& p = *parts->get(i);
        const std::string partPath = indexPath(q.keyPath("parts"), i);
        if (const auto* pt = p.as_table()) {
          RegionDef part;
          ok &= readRegionTable(sink, *pt, partPath, part, depth + 1);
          d.parts.push_back(std::move(part));
        } else {
          sink.add(p.source(), partPath,
                   fmt::format("expected a region table {{ shape = ... }}, got {}", typeName(p)));
          ok = false;
        }
      }
      break;
    }
  }
  q.finish();
  if (ok) out = std::move(d);
  return ok;
}

}  // namespace

bool readRegion(TableReader& r, std::string_view key, RegionDef& out, Need need) {
  const toml::table* t = r.subtable(key, need);
  if (!t) return false;
  return readRegionTable(r.sink(), *t, r.keyPath(key), out, 0);
}

}  // namespace debond
