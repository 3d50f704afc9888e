// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The loading sections of a scenario: [[boundary]] (fixity and prescribed
// velocities on a selection of particles), [[wall]] (rigid polylines) and
// [blade] (the microbond vise, SCENARIOS.md section 6). A prescribed value
// for a component that is not fixed is an error, not silently ignored.
#include <algorithm>

#include <fmt/format.h>

#include "scenario/sections.h"

namespace debond {

namespace {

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
    if (r.vec2("velocity", b.velocity, quantity::kVelocity)) {
      if ((b.velocity.x != 0 && !b.fixVx) || (b.velocity.y != 0 && !b.fixVy))
        r.error("velocity", fmt::format("velocity [{}, {}] prescribes a component that is not "
                                        "fixed; add it to 'fix' or set it to 0",
                                        b.velocity.x, b.velocity.y));
    }
    if (r.real("spin", b.spin, quantity::kAngularVelocity) && b.spin != 0 && !b.fixSpin)
      r.error("spin", "spin is prescribed but not fixed; add \"spin\" to 'fix'");
  } else {
    r.node("velocity");
    r.node("spin");
  }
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
      r.sink().add(p.source(), path, fmt::format("expected a point [x, y], got {}",
                                                 xy ? fmt::format("{} elements", xy->size())
                                                    : typeName(p)));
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
    q.error("name", fmt::format("{} '{}' is already defined at {}", what, name,
                                positionOf(*prev->second)));
  else
    seen.emplace_back(name, q.table().get("name"));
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
    w.name = fmt::format("wall{}", s.walls.size());
    q.text("name", w.name);
    if (q.has("name")) uniqueName(q, seen, w.name, "wall");
    readPoints(q, "points", w.points);
    q.vec2("velocity", w.velocity, quantity::kVelocity);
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
  q.real("face_angle_deg", b.faceAngle, quantity::kAngleDeg, Bounds::range(0, kPi / 2, false, true));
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

}  // namespace debond
