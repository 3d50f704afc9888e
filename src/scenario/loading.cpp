// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The loading sections of a scenario: [[boundary]] (fixity and prescribed
// velocities on a selection of particles), [[wall]] (rigid polylines; in 3D
// planes, rectangles and convex polygons) and [blade] (the microbond vise,
// docs/virtual-tests.md section 6). A prescribed value for a component that
// is not fixed is an error, not silently ignored.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "scenario/sections.h"

namespace debond {

namespace {

void readVelocity(TableReader& r, Vec2& velocity, std::vector<VelocityPoint>& table,
                  Real& rampTime);

void readSelection(TableReader& r, const std::vector<std::string>& groups, SelectionDef& sel,
                   int dimension) {
  const toml::table* t = r.subtable("select", Need::Required);
  if (!t) return;
  TableReader q(r.sink(), *t, r.keyPath("select"));
  std::vector<std::string> names;
  if (q.stringList("groups", names) && checkNames(q, "groups", names, groups, "group", false))
    sel.groups = std::move(names);
  RegionDef region;
  Region3Def region3;
  if (dimension == 3 && readRegion3(q, "region", region3, Need::Optional))
    sel.region3 = std::move(region3);
  else if (dimension == 2 && readRegion(q, "region", region, Need::Optional))
    sel.region = std::move(region);
  q.finish();
}

// `fix`: a non-empty list of distinct components, each one of `components`;
// a component of the other dimension is named as such.
bool readFix(TableReader& r, std::vector<std::string>& fix, int dimension) {
  if (!r.stringList("fix", fix, Need::Required)) return false;
  const std::vector<std::string> components =
      dimension == 3 ? std::vector<std::string>{"vx", "vy", "vz", "wx", "wy", "wz"}
                     : std::vector<std::string>{"vx", "vy", "spin"};
  const std::vector<std::string> others = dimension == 3
                                              ? std::vector<std::string>{"spin"}
                                              : std::vector<std::string>{"vz", "wx", "wy", "wz"};
  if (fix.empty())
    r.error("fix",
            fmt::format("fix is empty: name at least one of '{}'", fmt::join(components, "', '")));
  for (std::size_t i = 0; i < fix.size(); ++i) {
    const toml::node& element = *r.table().get("fix")->as_array()->get(i);
    const std::string& c = fix[i];
    if (std::find(components.begin(), components.end(), c) == components.end())
      r.sink().add(
          element.source(), indexPath(r.keyPath("fix"), i),
          TableReader::badChoiceMessage(c, components) +
              (std::find(others.begin(), others.end(), c) == others.end() ? ""
               : dimension == 3 ? " (in 3D the spin has three components: 'wx', 'wy', 'wz')"
                                : fmt::format(" ('{}' is a component of a 3D scenario, "
                                              "world.dimension = 3)",
                                              c)));
    else if (std::find(fix.begin(), fix.begin() + static_cast<std::ptrdiff_t>(i), c) !=
             fix.begin() + static_cast<std::ptrdiff_t>(i))
      r.sink().add(element.source(), indexPath(r.keyPath("fix"), i),
                   fmt::format("'{}' is listed twice", c));
  }
  return true;
}

bool fixes(const std::vector<std::string>& fix, std::string_view c) {
  return std::find(fix.begin(), fix.end(), c) != fix.end();
}

std::string vecText(Vec3 v) { return fmt::format("[{}, {}, {}]", v.x, v.y, v.z); }

// A boundary of a 3D scenario: three velocity and three spin components.
void readBoundary3(TableReader& r, const std::vector<std::string>& groups, BoundaryDef& b) {
  r.text("name", b.name);
  b.at = r.position("select");
  readSelection(r, groups, b.select, 3);
  r.notHere("velocity_table",
            "in a 3D scenario (world.dimension = 3) yet: give velocity, "
            "and ramp_time to start from rest");
  std::vector<std::string> fix;
  if (!readFix(r, fix, 3)) {
    for (const char* key : {"velocity", "spin", "ramp_time"}) r.node(key);
    return;
  }
  b.fixVx = fixes(fix, "vx");
  b.fixVy = fixes(fix, "vy");
  b.fixVz = fixes(fix, "vz");
  b.fixWx = fixes(fix, "wx");
  b.fixWy = fixes(fix, "wy");
  b.fixSpin = fixes(fix, "wz");
  if (r.vec3("velocity", b.velocity3, quantity::kVelocity) &&
      ((b.velocity3.x != 0 && !b.fixVx) || (b.velocity3.y != 0 && !b.fixVy) ||
       (b.velocity3.z != 0 && !b.fixVz)))
    r.error("velocity", fmt::format("velocity {} prescribes a component that is not fixed; add it "
                                    "to 'fix' ('vx', 'vy', 'vz') or set it to 0",
                                    vecText(b.velocity3)));
  r.real("ramp_time", b.rampTime, quantity::kTime, Bounds::positive());
  if (r.vec3("spin", b.spin3, quantity::kAngularVelocity) &&
      ((b.spin3.x != 0 && !b.fixWx) || (b.spin3.y != 0 && !b.fixWy) ||
       (b.spin3.z != 0 && !b.fixSpin)))
    r.error("spin", fmt::format("spin {} prescribes a component that is not fixed; add it to "
                                "'fix' ('wx', 'wy', 'wz') or set it to 0",
                                vecText(b.spin3)));
}

void readBoundary(TableReader& r, const std::vector<std::string>& groups, BoundaryDef& b) {
  r.text("name", b.name);
  b.at = r.position("select");
  readSelection(r, groups, b.select, 2);
  std::vector<std::string> fix;
  if (readFix(r, fix, 2)) {
    b.fixVx = fixes(fix, "vx");
    b.fixVy = fixes(fix, "vy");
    b.fixSpin = fixes(fix, "spin");
    readVelocity(r, b.velocity, b.velocityTable, b.rampTime);
    if ((b.velocity.x != 0 && !b.fixVx) || (b.velocity.y != 0 && !b.fixVy))
      r.error("velocity", fmt::format("velocity [{}, {}] prescribes a component that is not "
                                      "fixed; add it to 'fix' or set it to 0",
                                      b.velocity.x, b.velocity.y));
    for (const VelocityPoint& p : b.velocityTable)
      if ((p.v.x != 0 && !b.fixVx) || (p.v.y != 0 && !b.fixVy)) {
        r.error("velocity_table", fmt::format("velocity_table prescribes [{}, {}] at t = {} s, a "
                                              "component that is not fixed; add it to 'fix'",
                                              p.v.x, p.v.y, p.t));
        break;
      }
    if (r.real("spin", b.spin, quantity::kAngularVelocity) && b.spin != 0 && !b.fixSpin)
      r.error("spin", "spin is prescribed but not fixed; add \"spin\" to 'fix'");
  } else {
    for (const char* key : {"velocity", "spin", "velocity_table", "ramp_time"}) r.node(key);
  }
}

// velocity_table: an array of [t, vx, vy] (time, velocities), times >= 0 and
// increasing.
bool readVelocityTable(TableReader& r, std::vector<VelocityPoint>& out) {
  const toml::array* a = r.array("velocity_table");
  if (!a) return false;
  std::vector<VelocityPoint> table;
  bool ok = true;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& p = *a->get(i);
    const std::string path = indexPath(r.keyPath("velocity_table"), i);
    const auto* row = p.as_array();
    if (!row || row->size() != 3) {
      r.sink().add(p.source(), path,
                   fmt::format("expected a point [t, vx, vy], got {}",
                               row ? fmt::format("{} elements", row->size()) : typeName(p)));
      ok = false;
      continue;
    }
    VelocityPoint v;
    std::string message;
    if (!toReal(*row->get(0), quantity::kTime, v.t, message) ||
        !toReal(*row->get(1), quantity::kVelocity, v.v.x, message) ||
        !toReal(*row->get(2), quantity::kVelocity, v.v.y, message)) {
      r.sink().add(p.source(), path, message);
      ok = false;
      continue;
    }
    if (v.t < 0 || (!table.empty() && !(v.t > table.back().t))) {
      r.sink().add(p.source(), path,
                   v.t < 0 ? fmt::format("time {} s is negative", v.t)
                           : fmt::format("time {} s does not follow the time before it ({} s)", v.t,
                                         table.back().t));
      ok = false;
    }
    table.push_back(v);
  }
  if (ok && table.empty()) {
    r.error("velocity_table", "velocity_table is empty: give at least one [t, vx, vy]");
    ok = false;
  }
  if (ok) out = std::move(table);
  return ok;
}

// velocity, velocity_table and ramp_time of a boundary or a wall: a table
// replaces the constant velocity, a ramp reaches it from rest.
void readVelocity(TableReader& r, Vec2& velocity, std::vector<VelocityPoint>& table,
                  Real& rampTime) {
  const bool constant = r.vec2("velocity", velocity, quantity::kVelocity);
  if (readVelocityTable(r, table) && constant)
    r.error("velocity_table", "give either velocity or velocity_table, not both");
  if (r.real("ramp_time", rampTime, quantity::kTime, Bounds::positive()) && !table.empty())
    r.error("ramp_time",
            "ramp_time ramps up the constant velocity; a velocity_table sets its "
            "own start (begin it at [0, 0, 0])");
}

// servo = { force | stress, direction, gain, max_speed }.
void readServo(TableReader& r, WallDef& w) {
  const toml::table* t = r.subtable("servo");
  if (!t) return;
  TableReader q(r.sink(), *t, r.keyPath("servo"));
  ServoDef& s = w.servo;
  s.enabled = true;
  const bool force = q.real("force", s.force, quantity::kForce, Bounds::positive());
  const bool stress = q.real("stress", s.stress, quantity::kPressure, Bounds::positive());
  if (force && stress) q.error("stress", "give the servo's target as force or stress, not both");
  if (!q.has("force") && !q.has("stress"))
    r.error("servo", "the servo needs a target: force (N) or stress (Pa)");
  if (q.vec2("direction", s.direction, quantity::kNumber, Need::Required)) {
    const Real n = length(s.direction);
    if (n > 0)
      s.direction = (1 / n) * s.direction;
    else
      q.error("direction", "direction [0, 0] has no direction");
  }
  q.real("gain", s.gain, quantity::kNumber, Bounds::positive(), Need::Required);
  q.real("max_speed", s.maxSpeed, quantity::kVelocity, Bounds::positive(), Need::Required);
  q.finish();
  if (w.velocity != Vec2{} || !w.velocityTable.empty() || w.rampTime > 0)
    r.error("servo",
            "a servo wall moves by its force: drop velocity, velocity_table and ramp_time");
}

// A polyline: an array of [x, y] points (lengths), at least two, no repeats in a row.
bool readPoints(TableReader& r, std::string_view key, std::vector<Vec2>& out) {
  const toml::array* a = r.array(key, Need::Required);
  if (!a) return false;
  std::vector<Vec2> points;
  bool ok = true;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& p = *a->get(i);
    const std::string path = indexPath(r.keyPath(key), i);
    const auto* xy = p.as_array();
    if (!xy || xy->size() != 2) {
      r.sink().add(p.source(), path,
                   fmt::format("expected a point [x, y], got {}",
                               xy ? fmt::format("{} elements", xy->size()) : typeName(p)));
      ok = false;
      continue;
    }
    Vec2 v;
    std::string message;
    if (!toReal(*xy->get(0), quantity::kLength, v.x, message) ||
        !toReal(*xy->get(1), quantity::kLength, v.y, message)) {
      r.sink().add(p.source(), path, message);
      ok = false;
      continue;
    }
    if (!points.empty() && points.back() == v) {
      r.sink().add(p.source(), path, fmt::format("point {} repeats the point before it", i));
      ok = false;
    }
    points.push_back(v);
  }
  if (ok && points.size() < 2) {
    r.error(key, fmt::format("a wall polyline needs at least 2 points, got {}", points.size()));
    ok = false;
  }
  if (ok) out = std::move(points);
  return ok;
}

void uniqueName(TableReader& q, std::vector<std::pair<std::string, const toml::node*>>& seen,
                const std::string& name, std::string_view what) {
  const auto prev =
      std::find_if(seen.begin(), seen.end(), [&](const auto& e) { return e.first == name; });
  if (prev != seen.end())
    q.error("name",
            fmt::format("{} '{}' is already defined at {}", what, name, positionOf(*prev->second)));
  else
    seen.emplace_back(name, q.table().get("name"));
}

// A wall's name becomes part of history.csv column names and of a loading
// source: letters, digits, '_' and '-' only; "blade" is the blade's own.
void checkWallName(TableReader& q, const std::string& name) {
  const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
  if (!plain)
    q.error("name", fmt::format("wall name '{}' must be letters, digits, '_' or '-' (it names "
                                "history.csv columns)",
                                name));
  else if (name == "blade")
    q.error("name", "wall name 'blade' is reserved for the [blade]");
}

// A convex polygon's vertices: an array of [x, y, z] points (lengths), at least three.
bool readFacets(TableReader& r, std::vector<std::vector<Vec3>>& out) {
  const toml::array* a = r.array("facets", Need::Required);
  if (!a) return false;
  std::vector<std::vector<Vec3>> facets;
  bool ok = true;
  for (std::size_t f = 0; f < a->size(); ++f) {
    const toml::node& fn = *a->get(f);
    const std::string path = indexPath(r.keyPath("facets"), f);
    const auto* pts = fn.as_array();
    if (!pts || pts->size() < 3) {
      r.sink().add(fn.source(), path,
                   fmt::format("expected a polygon [[x, y, z], ...] of at least 3 points, got {}",
                               pts ? fmt::format("{} points", pts->size()) : typeName(fn)));
      ok = false;
      continue;
    }
    std::vector<Vec3> facet;
    for (std::size_t i = 0; i < pts->size(); ++i) {
      const toml::node& p = *pts->get(i);
      const auto* xyz = p.as_array();
      if (!xyz || xyz->size() != 3) {
        r.sink().add(p.source(), indexPath(path, i),
                     fmt::format("expected a point [x, y, z] (3 components), got {}",
                                 xyz ? fmt::format("{} elements", xyz->size()) : typeName(p)));
        ok = false;
        continue;
      }
      Vec3 v;
      std::string message;
      if (!toReal(*xyz->get(0), quantity::kLength, v.x, message) ||
          !toReal(*xyz->get(1), quantity::kLength, v.y, message) ||
          !toReal(*xyz->get(2), quantity::kLength, v.z, message)) {
        r.sink().add(p.source(), indexPath(path, i), message);
        ok = false;
        continue;
      }
      facet.push_back(v);
    }
    facets.push_back(std::move(facet));
  }
  if (ok && facets.empty()) {
    r.error("facets", "facets is empty: give at least one polygon");
    ok = false;
  }
  if (ok) out = std::move(facets);
  return ok;
}

// A wall of a 3D scenario: a plane, a rectangle or convex polygons.
void readWall3(TableReader& q, Wall3Def& w) {
  using Kind = Wall3Def::Kind;
  const std::vector<std::pair<std::string, Kind>> kinds = {
      {"plane", Kind::Plane}, {"rectangle", Kind::Rectangle}, {"polygons", Kind::Polygons}};
  q.notHere("points",
            "in a 3D scenario (world.dimension = 3): a 2D polyline; give kind = \"plane\", "
            "\"rectangle\" or \"polygons\"");
  for (const char* k : {"velocity_table", "servo"})
    q.notHere(k, "in a 3D scenario (world.dimension = 3) yet");
  q.notHere("ramp_time", "in a 3D scenario (world.dimension = 3) yet");
  const bool hasKind = q.choice("kind", w.kind, kinds, Need::Required);
  std::string kindName;
  for (const auto& [name, k] : kinds)
    if (k == w.kind) kindName = name;
  const std::string notHere = fmt::format("to wall kind '{}'", kindName);
  if (!hasKind) {
    for (const char* k : {"point", "center", "normal", "half_a", "half_b", "facets"}) q.node(k);
  } else if (w.kind == Kind::Plane) {
    q.vec3("point", w.point, quantity::kLength, Need::Required);
    readUnitNormal(q, "normal", w.normal);
    for (const char* k : {"center", "half_a", "half_b"})
      q.notHere(k, notHere + " (it is a key of kind 'rectangle')");
    q.notHere("facets", notHere + " (it is a key of kind 'polygons')");
  } else if (w.kind == Kind::Rectangle) {
    const bool centre = q.vec3("center", w.point, quantity::kLength, Need::Required);
    const bool normal = readUnitNormal(q, "normal", w.normal);
    const bool a = q.vec3("half_a", w.halfA, quantity::kLength, Need::Required);
    const bool b = q.vec3("half_b", w.halfB, quantity::kLength, Need::Required);
    (void)centre;
    // In its plane and at right angles: relative to the edges' lengths, a
    // rounding error of the given numbers passes, a tilt does not.
    constexpr Real kTolerance = 1e-9;
    for (const auto& [key, v, ok] :
         {std::tuple{"half_a", w.halfA, a}, std::tuple{"half_b", w.halfB, b}}) {
      if (!ok) continue;
      if (!(length(v) > 0))
        q.error(key, fmt::format("{} {} is zero: the rectangle has no extent", key, vecText(v)));
      else if (normal && std::abs(dot(v, w.normal)) > kTolerance * length(v))
        q.error(key, fmt::format("{} {} is not perpendicular to the normal {}: half_a and half_b "
                                 "lie in the rectangle's plane",
                                 key, vecText(v), vecText(w.normal)));
    }
    if (a && b && length(w.halfA) > 0 && length(w.halfB) > 0 &&
        std::abs(dot(w.halfA, w.halfB)) > kTolerance * length(w.halfA) * length(w.halfB))
      q.error("half_b", fmt::format("half_b {} is not perpendicular to half_a {}: a rectangle's "
                                    "edges meet at right angles",
                                    vecText(w.halfB), vecText(w.halfA)));
    q.notHere("point", notHere + " (it is a key of kind 'plane'; a rectangle has a center)");
    q.notHere("facets", notHere + " (it is a key of kind 'polygons')");
  } else {
    readFacets(q, w.facets);
    q.notHere("point", notHere + " (it is a key of kind 'plane')");
    q.notHere("normal", notHere + " (each polygon's winding gives its normal)");
    for (const char* k : {"center", "half_a", "half_b"})
      q.notHere(k, notHere + " (it is a key of kind 'rectangle')");
  }
  q.vec3("velocity", w.velocity, quantity::kVelocity);
}

}  // namespace

void readBoundaries(TableReader& r, const std::vector<std::string>& groups, ScenarioDef& s) {
  std::vector<std::pair<std::string, const toml::node*>> seen;
  forEachEntry(r, "boundary", [&](const toml::table& t, const std::string& path) {
    TableReader q(r.sink(), t, path);
    BoundaryDef b;
    b.name = fmt::format("boundary{}", s.boundaries.size());
    if (s.dimension == 3)
      readBoundary3(q, groups, b);
    else
      readBoundary(q, groups, b);
    if (q.has("name")) uniqueName(q, seen, b.name, "boundary");
    q.finish();
    s.boundaries.push_back(std::move(b));
  });
}

void readWalls(TableReader& r, ScenarioDef& s) {
  std::vector<std::pair<std::string, const toml::node*>> seen;
  forEachEntry(r, "wall", [&](const toml::table& t, const std::string& path) {
    TableReader q(r.sink(), t, path);
    if (s.dimension == 3) {
      Wall3Def w;
      w.at = q.position();
      w.name = fmt::format("wall{}", s.walls3.size() + 1);
      if (q.text("name", w.name)) checkWallName(q, w.name);
      if (q.has("name")) uniqueName(q, seen, w.name, "wall");
      readWall3(q, w);
      q.real("stiffness", w.stiffness, quantity::kStiffness, Bounds::nonNegative());
      q.real("stiffness_factor", w.stiffnessFactor, quantity::kNumber, Bounds::positive());
      q.real("stiffness_ratio", w.stiffnessRatio, quantity::kNumber, Bounds::positive());
      q.real("friction", w.friction, quantity::kNumber, Bounds::range(0, 10, false, false));
      q.finish();
      s.walls3.push_back(std::move(w));
      return;
    }
    WallDef w;
    w.name = fmt::format("wall{}", s.walls.size() + 1);
    if (q.text("name", w.name)) checkWallName(q, w.name);
    if (q.has("name")) uniqueName(q, seen, w.name, "wall");
    readPoints(q, "points", w.points);
    readVelocity(q, w.velocity, w.velocityTable, w.rampTime);
    readServo(q, w);
    q.real("stiffness", w.stiffness, quantity::kStiffness, Bounds::nonNegative());
    q.real("stiffness_factor", w.stiffnessFactor, quantity::kNumber, Bounds::positive());
    q.real("stiffness_ratio", w.stiffnessRatio, quantity::kNumber, Bounds::positive());
    q.real("friction", w.friction, quantity::kNumber, Bounds::range(0, 10, false, false));
    q.finish();
    s.walls.push_back(std::move(w));
  });
}

void readBlade(TableReader& r, BladeDef& b) {
  const toml::table* t = r.subtable("blade");
  if (!t) return;
  TableReader q(r.sink(), *t, r.keyPath("blade"));
  b.at = q.position();
  b.enabled = true;
  q.boolean("enabled", b.enabled);
  q.choice("style", b.style, {{"vertical", "vertical"}, {"inclined", "inclined"}});
  q.real("face_angle_deg", b.faceAngle, quantity::kAngleDeg,
         Bounds::range(0, kPi / 2, false, true));
  q.real("wedge_angle_deg", b.wedgeAngle, quantity::kAngleDeg, Bounds::range(0, kPi, true, true));
  q.real("tip_gap", b.tipGap, quantity::kLength, Bounds::nonNegative());
  q.real("height", b.height, quantity::kLength, Bounds::nonNegative());
  q.real("clearance", b.clearance, quantity::kLength, Bounds::nonNegative());
  q.real("velocity", b.velocity, quantity::kVelocity, Bounds::positive());
  q.real("travel", b.travel, quantity::kLength, Bounds::positive());
  q.real("stiffness_factor", b.stiffnessFactor, quantity::kNumber, Bounds::positive());
  q.real("friction", b.friction, quantity::kNumber, Bounds::range(0, 10, false, false));
  q.finish();
}

void readLoading(TableReader& r, ScenarioDef& s) {
  const toml::table* t = r.subtable("loading");
  if (!t) return;
  TableReader q(r.sink(), *t, r.keyPath("loading"));
  std::string source;
  if (q.text("source", source)) {
    auto names = [](const auto& list) {
      std::vector<std::string> out;
      for (const auto& e : list) out.push_back(e.name);
      return out;
    };
    const auto colon = source.find(':');
    const std::string kind = source.substr(0, colon);
    const std::string name = colon == std::string::npos ? "" : source.substr(colon + 1);
    std::vector<std::string> defined;
    if (source == "blade") {
      if (!s.blade.enabled) q.error("source", "source = \"blade\" but the scenario has no [blade]");
    } else if (colon != std::string::npos && (kind == "wall" || kind == "boundary")) {
      defined = kind == "boundary" ? names(s.boundaries)
                : s.dimension == 3 ? names(s.walls3)
                                   : names(s.walls);
      if (std::find(defined.begin(), defined.end(), name) == defined.end())
        q.error(
            "source",
            fmt::format("source '{}' names unknown {} '{}'{}", source, kind, name,
                        defined.empty() ? fmt::format(" (the scenario has no [[{}]])", kind)
                                        : fmt::format(" (defined: {})", fmt::join(defined, ", "))));
    } else {
      q.error("source", fmt::format("source '{}' must be \"blade\", \"wall:<name>\" or "
                                    "\"boundary:<name>\"",
                                    source));
    }
    s.loading.source = source;
  }
  q.finish();
}

}  // namespace debond
