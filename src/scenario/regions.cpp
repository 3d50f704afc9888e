// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Regions in scenario files: inline tables with a `shape` and that shape's
// keys, nested through `parts` for unions and differences. Keys of another
// shape are reported as not applying ("key 'center' does not apply to shape
// 'rectangle'"), so that a mistyped shape is not silently a rectangle. A 3D
// scenario (world.dimension = 3) has shapes of its own (Region3Def); a shape
// of the other dimension is an error naming the shapes this one takes.
#include <fmt/format.h>

#include <cmath>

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

const std::vector<std::pair<std::string, Region3Def::Shape>> kShapes3 = {
    {"box", Region3Def::Shape::Box},
    {"cylinder", Region3Def::Shape::Cylinder},
    {"ellipsoid", Region3Def::Shape::Ellipsoid},
    {"half_space", Region3Def::Shape::HalfSpace},
    {"intersection", Region3Def::Shape::Intersection},
    {"union", Region3Def::Shape::Union},
    {"difference", Region3Def::Shape::Difference}};

template <class Shapes>
std::string shapeList(const Shapes& shapes) {
  std::string out;
  for (std::size_t i = 0; i < shapes.size(); ++i)
    out += fmt::format("{}'{}'",
                       i == 0                   ? ""
                       : i + 1 == shapes.size() ? " or "
                                                : ", ",
                       shapes[i].first);
  return out;
}

// False (with the error) when `shape` names a shape of the other dimension only.
bool shapeOfThisDimension(TableReader& q, int dimension) {
  const toml::node* n = q.table().get("shape");
  const auto name = n ? n->value_exact<std::string>() : std::nullopt;
  if (!name) return true;
  const auto in = [&](const auto& shapes) {
    for (const auto& e : shapes)
      if (e.first == *name) return true;
    return false;
  };
  const bool here = dimension == 3 ? in(kShapes3) : in(kShapes);
  const bool there = dimension == 3 ? in(kShapes) : in(kShapes3);
  if (here || !there) return true;
  q.node("shape");
  q.error("shape", dimension == 3
                       ? fmt::format("shape '{}' is a 2D shape; a 3D scenario (world.dimension = "
                                     "3) takes {}",
                                     *name, shapeList(kShapes3))
                       : fmt::format("shape '{}' is a 3D shape (world.dimension = 3); a 2D "
                                     "scenario takes {}",
                                     *name, shapeList(kShapes)));
  return false;
}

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

/// The `parts` of a union, difference or intersection: at least two region
/// tables, each read by `readPart` one level deeper (2D or 3D alike).
template <class Def, class ReadPart>
bool readParts(DiagnosticSink& sink, TableReader& q, const std::string& shapeName, int depth,
               std::vector<Def>& out, ReadPart readPart) {
  const toml::array* parts = q.array("parts", Need::Required);
  if (!parts) return false;
  bool ok = true;
  if (parts->size() < 2) {
    q.error("parts", fmt::format("a {} needs at least 2 parts, got {}", shapeName, parts->size()));
    ok = false;
  }
  if (depth >= kMaxRegionDepth) {
    q.error("parts", fmt::format("regions nest deeper than {} levels", kMaxRegionDepth));
    return false;
  }
  for (std::size_t i = 0; i < parts->size(); ++i) {
    const toml::node& p = *parts->get(i);
    const std::string partPath = indexPath(q.keyPath("parts"), i);
    if (const auto* pt = p.as_table()) {
      Def part;
      ok &= readPart(sink, *pt, partPath, part, depth + 1);
      out.push_back(std::move(part));
    } else {
      sink.add(p.source(), partPath,
               fmt::format("expected a region table {{ shape = ... }}, got {}", typeName(p)));
      ok = false;
    }
  }
  return ok;
}

bool readRegionTable(DiagnosticSink& sink, const toml::table& t, const std::string& path,
                     RegionDef& out, int depth) {
  TableReader q(sink, t, path);
  RegionDef d;
  std::string shapeName;
  if (!shapeOfThisDimension(q, 2) || !q.choice("shape", d.shape, kShapes, Need::Required)) {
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
      ok &= readParts(sink, q, shapeName, depth, d.parts, readRegionTable);
      break;
    }
  }
  q.finish();
  if (ok) out = std::move(d);
  return ok;
}

// The keys of each 3D shape, for "does not apply" messages.
std::vector<std::string_view> keysOf(Region3Def::Shape s) {
  switch (s) {
    case Region3Def::Shape::Box:
      return {"min", "max"};
    case Region3Def::Shape::Cylinder:
      return {"start", "end", "axis", "center", "length", "radius"};
    case Region3Def::Shape::Ellipsoid:
      return {"center", "semi_axes"};
    case Region3Def::Shape::HalfSpace:
      return {"point", "normal"};
    case Region3Def::Shape::Intersection:
    case Region3Def::Shape::Union:
    case Region3Def::Shape::Difference:
      return {"parts"};
  }
  return {};
}

std::string vecText(Vec3 v) { return fmt::format("[{}, {}, {}]", v.x, v.y, v.z); }

// The cylinder by its axis: start and end, or axis = "x" | "y" | "z" with
// center and length (turned into start and end).
bool readCylinder(TableReader& q, Region3Def& d) {
  bool ok = true;
  const bool byEnds = q.has("start") || q.has("end");
  const bool byAxis = q.has("axis") || q.has("center") || q.has("length");
  if (byEnds && byAxis) {
    q.error(q.has("axis")     ? "axis"
            : q.has("center") ? "center"
                              : "length",
            "give the cylinder's axis as start and end, or as axis, center and length, not both");
    for (const char* k : {"start", "end", "axis", "center", "length"}) q.node(k);
    ok = false;
  } else if (byAxis) {
    int axis = 0;
    Vec3 center;
    Real length = 0;
    ok &= q.choice("axis", axis, {{"x", 0}, {"y", 1}, {"z", 2}}, Need::Required);
    ok &= q.vec3("center", center, quantity::kLength, Need::Required);
    ok &= q.real("length", length, quantity::kLength, Bounds::positive(), Need::Required);
    if (ok) {
      const Vec3 e = axis == 0 ? Vec3{1, 0, 0} : axis == 1 ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
      d.start = center - (length / 2) * e;
      d.end = center + (length / 2) * e;
    }
  } else {
    const bool ends = q.vec3("start", d.start, quantity::kLength, Need::Required) &
                      q.vec3("end", d.end, quantity::kLength, Need::Required);
    if (ends && d.start == d.end) {
      q.error("end", fmt::format("end {} is start: the cylinder has no axis", vecText(d.end)));
      ok = false;
    }
    ok &= ends;
  }
  ok &= q.real("radius", d.radius, quantity::kLength, Bounds::positive(), Need::Required);
  return ok;
}

bool readRegion3Table(DiagnosticSink& sink, const toml::table& t, const std::string& path,
                      Region3Def& out, int depth) {
  TableReader q(sink, t, path);
  Region3Def d;
  std::string shapeName;
  if (!shapeOfThisDimension(q, 3) || !q.choice("shape", d.shape, kShapes3, Need::Required)) {
    for (const auto& [name, shape] : kShapes3)
      for (std::string_view k : keysOf(shape)) q.node(k);
    for (const auto& [name, shape] : kShapes)
      for (std::string_view k : keysOf(shape)) q.node(k);
    q.finish();
    return false;
  }
  for (const auto& [name, shape] : kShapes3)
    if (shape == d.shape) shapeName = name;
  for (const auto& [name, shape] : kShapes3)
    for (std::string_view k : keysOf(shape)) q.notHere(k, fmt::format("to shape '{}'", shapeName));
  q.notHere("half", fmt::format("to shape '{}' (it is a key of the 2D 'half_ellipse')", shapeName));

  bool ok = true;
  switch (d.shape) {
    case Region3Def::Shape::Box: {
      const bool corners = q.vec3("min", d.min, quantity::kLength, Need::Required) &
                           q.vec3("max", d.max, quantity::kLength, Need::Required);
      if (corners && !(d.max.x > d.min.x && d.max.y > d.min.y && d.max.z > d.min.z)) {
        q.error("max", fmt::format("max {} must be above min {} in x, y and z", vecText(d.max),
                                   vecText(d.min)));
        ok = false;
      }
      ok &= corners;
      break;
    }
    case Region3Def::Shape::Cylinder:
      ok &= readCylinder(q, d);
      break;
    case Region3Def::Shape::Ellipsoid: {
      ok &= q.vec3("center", d.center, quantity::kLength, Need::Required);
      if (q.vec3("semi_axes", d.semiAxes, quantity::kLength, Need::Required)) {
        if (!(d.semiAxes.x > 0 && d.semiAxes.y > 0 && d.semiAxes.z > 0)) {
          q.error("semi_axes",
                  fmt::format("semi_axes must all be > 0, got {}", vecText(d.semiAxes)));
          ok = false;
        }
      } else {
        ok = false;
      }
      break;
    }
    case Region3Def::Shape::HalfSpace:
      ok &= q.vec3("point", d.point, quantity::kLength, Need::Required);
      ok &= readUnitNormal(q, "normal", d.normal);
      break;
    case Region3Def::Shape::Intersection:
    case Region3Def::Shape::Union:
    case Region3Def::Shape::Difference: {
      ok &= readParts(sink, q, shapeName, depth, d.parts, readRegion3Table);
      break;
    }
  }
  q.finish();
  if (ok) out = std::move(d);
  return ok;
}

}  // namespace

bool readUnitNormal(TableReader& r, std::string_view key, Vec3& out) {
  Vec3 n;
  if (!r.vec3(key, n, quantity::kNumber, Need::Required)) return false;
  const Real l = length(n);
  if (!(l > 0) || !std::isfinite(l)) {
    r.error(key, fmt::format("{} {} has no direction", r.keyPath(key), vecText(n)));
    return false;
  }
  // A normal already of unit length (as formatScenario writes it) is kept as
  // written, so that the resolved scenario reads back to the same bits.
  out = std::abs(l - 1) <= 1e-15 ? n : (1 / l) * n;
  return true;
}

bool readRegion3(TableReader& r, std::string_view key, Region3Def& out, Need need) {
  const toml::table* t = r.subtable(key, need);
  if (!t) return false;
  return readRegion3Table(r.sink(), *t, r.keyPath(key), out, 0);
}

bool readRegion(TableReader& r, std::string_view key, RegionDef& out, Need need) {
  const toml::table* t = r.subtable(key, need);
  if (!t) return false;
  return readRegionTable(r.sink(), *t, r.keyPath(key), out, 0);
}

}  // namespace debond
