// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The loading sections of a scenario: [[boundary]] (fixity and prescribed
// velocities on a selection of particles), [[wall]] (rigid polylines) and
// [blade] (the microbond vise, docs/virtual-tests.md section 6). A prescribed value
// for a component that is not fixed is an error, not silently ignored.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "scenario/sections.h"

namespace debond {

namespace {

void readVelocity(TableReader& r, Vec2& velocity, std::vector<VelocityPoint>& table,
                  Real& rampTime);

void readSelection(TableReader& r, const std::vector<std::string>& groups, SelectionDef& sel) {
  const toml::table* t = r.subtable("select", Need::Required);
  if (!t) return;
  TableReader q(r.sink(), *t, r.keyPath("select"));
  std::vector<std::string> names;
  if (q.stringList("groups", names) && checkNames(q, "groups", names, groups, "group", false))
    sel.groups = std::move(names);
  RegionDef region;
  if (readRegion(q, "region", region, Need::Optional)) sel.region = std::move(region);
  q.finish();
}

void readBoundary(TableReader& r, const std::vector<std::string>& groups, BoundaryDef& b) {
  r.text("name", b.name);
  b.at = r.position("select");
  readSelection(r, groups, b.select);
  std::vector<std::string> fix;
  if (r.stringList("fix", fix, Need::Required)) {
    const std::vector<std::string> components = {"vx", "vy", "spin"};
    if (fix.empty()) r.error("fix", "fix is empty: name at least one of 'vx', 'vy', 'spin'");
    for (std::size_t i = 0; i < fix.size(); ++i) {
      const toml::node& element = *r.table().get("fix")->as_array()->get(i);
      const std::string& c = fix[i];
      if (std::find(components.begin(), components.end(), c) == components.end())
        r.sink().add(element.source(), indexPath(r.keyPath("fix"), i),
                     TableReader::badChoiceMessage(c, components));
      else if (std::find(fix.begin(), fix.begin() + static_cast<std::ptrdiff_t>(i), c) !=
               fix.begin() + static_cast<std::ptrdiff_t>(i))
        r.sink().add(element.source(), indexPath(r.keyPath("fix"), i),
                     fmt::format("'{}' is listed twice", c));
    }
    b.fixVx = std::find(fix.begin(), fix.end(), "vx") != fix.end();
    b.fixVy = std::find(fix.begin(), fix.end(), "vy") != fix.end();
    b.fixSpin = std::find(fix.begin(), fix.end(), "spin") != fix.end();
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

}  // namespace

void readBoundaries(TableReader& r, const std::vector<std::string>& groups, ScenarioDef& s) {
  std::vector<std::pair<std::string, const toml::node*>> seen;
  forEachEntry(r, "boundary", [&](const toml::table& t, const std::string& path) {
    TableReader q(r.sink(), t, path);
    BoundaryDef b;
    b.name = fmt::format("boundary{}", s.boundaries.size());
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
      defined = kind == "wall" ? names(s.walls) : names(s.boundaries);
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
