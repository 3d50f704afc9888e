// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// ScenarioDef -> World. The order matters: specimen, groups, materials and
// contact laws, bonds, boundary conditions, walls (whose default stiffness
// depends on the particle contacts), and last the blade, which is placed
// just clear of the specimen it will cut.
#include "setup/build_world.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "setup/blade.h"
#include "setup/bond_columns.h"
#include "specimen/groups.h"
#include "specimen/lattice.h"
#include "specimen/specimen_csv.h"
#include "specimen/specimen_lammps.h"
#include "world/install.h"
#include "world/world_file.h"

namespace debond {

Region toRegion(const RegionDef& d) {
  using S = RegionDef::Shape;
  switch (d.shape) {
    case S::Rectangle:
      return Region::rectangle(d.min, d.max);
    case S::Ellipse:
      return Region::ellipse(d.center, d.semiAxes);
    case S::HalfEllipse:
      return Region::halfEllipse(d.center, d.semiAxes, Axis::Y, d.center.y,
                                 d.upperHalf ? Keep::Above : Keep::Below);
    case S::Union:
    case S::Difference: {
      Region r = toRegion(d.parts.at(0));
      for (std::size_t k = 1; k < d.parts.size(); ++k)
        r = d.shape == S::Union ? r.unite(toRegion(d.parts[k])) : r.subtract(toRegion(d.parts[k]));
      return r;
    }
  }
  return Region::rectangle({}, {});
}

namespace {

/// "file:line:col: key: message", the form of the parser's diagnostics, for a
/// problem set-up finds with a table or key of the scenario; "file: message"
/// when only the file is known.
std::string at(const SourcePos& p, std::string_view message) {
  const std::string key = p.key.empty() ? std::string() : p.key + ": ";
  if (p.file.empty()) return key + std::string(message);
  if (p.line <= 0) return fmt::format("{}: {}{}", p.file, key, message);
  return fmt::format("{}:{}:{}: {}{}", p.file, p.line, p.column, key, message);
}

/// The scenario file itself, for problems that no one table causes.
SourcePos whole(const ScenarioDef& def) {
  SourcePos p;
  p.file = def.file;
  return p;
}

/// Most particles a specimen may have: far above any specimen this code steps
/// (the paper's microbond specimen has 7 600), far below what exhausts memory.
constexpr double kMaxParticles = 20e6;

/// A message when the region would hold more than kMaxParticles discs, from
/// its area (the region's, times 1 - porosity, over the mean disc area; a
/// lattice's over its cell area), before anything is packed. A region in
/// metres with radii in micrometres asks for ~1e16 discs.
std::string tooManyParticles(const SpecimenDef& sp, const Region& region) {
  const double area = region.area();
  double count = 0;
  Real radius = sp.radius;
  if (sp.kind == SpecimenDef::Kind::Random) {
    const Real a = sp.radiusMin, b = sp.radiusMax;
    count = area * (1 - sp.porosity) / (kPi * (a * a + a * b + b * b) / 3);  // E[pi r^2]
    radius = a;
  } else {
    const Real cell = sp.kind == SpecimenDef::Kind::Square
                          ? 4 * radius * radius
                          : 2 * std::sqrt(Real(3)) * radius * radius;
    count = area / cell;
  }
  if (!(count > kMaxParticles)) return {};
  const Box box = region.bounds();
  std::string message = fmt::format(
      "the specimen would hold about {:.2g} particles, more than the limit of {:g} million: the "
      "region is {:g} m x {:g} m and the smallest disc radius {:g} m",
      count, kMaxParticles / 1e6, box.width(), box.height(), radius);
  if (std::max(box.width(), box.height()) >= 0.1 && radius < 1e-3)
    message += "; the region looks written in metres: did you mean um (e.g. \"400 um\")?";
  else
    message += "; use larger discs or a smaller region";
  return message;
}

const MaterialDef* findMaterial(const ScenarioDef& def, const std::string& name) {
  for (const auto& m : def.materials)
    if (m.name == name) return &m;
  return nullptr;
}

/// Linear contact between two materials: moduli combined as two half-contact
/// springs in series (harmonic mean), friction the smaller of the two
/// (docs/models.md section 3, PFC convention), stiffness ratio the mean.
LinearContactParams combine(const MaterialDef& a, const MaterialDef& b) {
  LinearContactParams p;
  auto series = [](Real x, Real y) {
    return x > 0 && y > 0 ? 2 * x * y / (x + y) : std::max(x, y);
  };
  p.modulus = series(a.contactModulus, b.contactModulus);
  p.normalStiffness = p.modulus > 0 ? 0 : series(a.contactStiffness, b.contactStiffness);
  p.stiffnessRatio = 0.5 * (a.stiffnessRatio + b.stiffnessRatio);
  p.friction = std::min(a.friction, b.friction);
  return p;
}

/// Whether a rule's model name is the law its parameters are for (a BondDef
/// made in code can name a model no law has; the parser refuses such names).
bool modelMatchesParams(const BondDef& b) {
  return std::visit(
      [&](const auto& p) {
        bool same = false;
        forEachBondModel([&](auto tag) {
          using M = typename decltype(tag)::Model;
          if constexpr (std::is_same_v<typename M::Params, std::decay_t<decltype(p)>>)
            same = M::kName == b.model;
        });
        return same;
      },
      b.params);
}

std::vector<std::string> validateBondParams(const BondParams& p) {
  return std::visit([](const auto& q) { return q.validate(); }, p);
}

/// Largest normal stiffness among the particle contacts and bonds (unit: N/m).
Real stiffestContact(const World& w) {
  Real k = 0;
  for (Real kn : w.contacts.kn) k = std::max(k, kn);
  forEachStore(w.bonds, [&](const auto& store) {
    for (const auto& c : store.coeffs) k = std::max(k, c.kn);
  });
  return k;
}

std::vector<std::uint32_t> select(const World& w, const SelectionDef& s) {
  std::vector<std::int32_t> groups;
  for (const auto& name : s.groups)
    for (std::int32_t g = 0; g < w.groupCount(); ++g)
      if (w.groupNames[std::size_t(g)] == name) groups.push_back(g);
  const ParticleStore& P = w.particles;
  std::optional<Region> region;
  if (s.region) region = toRegion(*s.region);
  std::vector<std::uint32_t> out;
  for (std::uint32_t p = 0; p < P.size(); ++p) {
    if (!s.groups.empty() && std::find(groups.begin(), groups.end(), P.group[p]) == groups.end())
      continue;
    if (region && !region->contains(P.pos[p])) continue;
    out.push_back(p);
  }
  return out;
}

/// The velocity table of a boundary or wall: the given one, a ramp from rest
/// to `velocity` over `ramp`, or none (constant velocity).
std::vector<VelocityPoint> velocityTableOf(Vec2 velocity, const std::vector<VelocityPoint>& table,
                                           Real ramp) {
  if (!table.empty()) return table;
  if (ramp > 0) return {{0, {}}, {ramp, velocity}};
  return {};
}

/// [loading] source: the wall or boundary whose force and displacement the
/// run measures. Unset leaves the blade, else every driven boundary.
void chooseLoadingSource(const ScenarioDef& def, std::vector<std::uint32_t> sourceDriven,
                         BuildResult& out) {
  const std::string& source = def.loading.source;
  if (source.rfind("wall:", 0) == 0) {
    const std::string name = source.substr(5);
    for (std::size_t k = 0; k < out.world.walls.size(); ++k)
      if (out.world.walls[k].name == name) out.loading.wall = static_cast<int>(k);
    if (out.loading.wall < 0) {
      out.errors.push_back(fmt::format("[loading] source names unknown wall '{}'", name));
      return;
    }
    const Wall& wall = out.world.walls[std::size_t(out.loading.wall)];
    if (wall.direction() == Vec2{}) {
      out.errors.push_back(
          fmt::format("[loading] source: wall '{}' does not move; the loading "
                      "wall needs a velocity, a velocity_table or a servo",
                      name));
      return;
    }
    out.loading.speed = wall.servo.enabled            ? wall.servo.maxSpeed
                        : !wall.velocityTable.empty() ? tableMaxSpeed(wall.velocityTable)
                                                      : length(wall.velocity);
    out.notes.push_back(fmt::format("loading: wall {}", name));
  } else if (source.rfind("boundary:", 0) == 0) {
    if (sourceDriven.empty()) {
      out.errors.push_back(
          fmt::format("[loading] source: boundary '{}' prescribes no velocity; "
                      "the loading boundary must move",
                      source.substr(9)));
      return;
    }
    std::sort(sourceDriven.begin(), sourceDriven.end());
    sourceDriven.erase(std::unique(sourceDriven.begin(), sourceDriven.end()), sourceDriven.end());
    out.loading.driven = std::move(sourceDriven);
    out.notes.push_back(fmt::format("loading: boundary {}", source.substr(9)));
  }
}

/// Boundary conditions, density scaling, walls and the blade: everything of
/// a scenario that acts on an existing specimen.
/// Specimens read from a file keep the file's order, which another code may
/// have left scattered in space: then every interaction loop jumps through
/// memory. Above a few thousand particles (where the arrays leave the
/// caches) a scattered order is re-sorted along a Hilbert curve once, at
/// set-up (specimen.reorder). Tags, and so every output, are unchanged; the
/// order of the force sums changes, as with world.sort_interval.
constexpr std::size_t kReorderMinParticles = 4096;
constexpr Real kReorderScatter = 1.0 / 16;

void reorderIfScattered(const ScenarioDef& def, BuildResult& out) {
  using Reorder = SpecimenDef::Reorder;
  World& w = out.world;
  if (!out.errors.empty() || def.specimen.reorder == Reorder::Never || w.particles.size() < 2)
    return;
  const Real scatter = orderScatter(w);
  if (def.specimen.reorder == Reorder::Auto &&
      (w.particles.size() < kReorderMinParticles || scatter <= kReorderScatter))
    return;
  sortAlongCurve(w);
  w.needsRebuild = true;
  out.notes.push_back(fmt::format(
      "particles re-ordered along a Hilbert curve (median index gap of the neighbour pairs {:.3f} "
      "of the count before, {:.3f} after; specimen.reorder)",
      scatter, orderScatter(w)));
}

void applyLoading(const ScenarioDef& def, BuildResult& out) {
  World& w = out.world;
  auto fail = [&](std::string msg) { out.errors.push_back(std::move(msg)); };
  // Boundary conditions.
  std::vector<std::uint32_t> sourceDriven;  // the driven particles of the loading boundary
  for (const auto& bc : def.boundaries) {
    const auto chosen = select(w, bc.select);
    if (chosen.empty()) {
      fail(at(bc.at, fmt::format("boundary '{}' selects no particles", bc.name)));
      continue;
    }
    ParticleStore& P = w.particles;
    // A table (or a ramp) starts at its value at t = 0 and is followed by the step.
    const std::vector<VelocityPoint> table =
        velocityTableOf(bc.velocity, bc.velocityTable, bc.rampTime);
    const Vec2 v0 = table.empty() ? bc.velocity : tableVelocity(table, 0);
    if (!table.empty()) {
      BoundaryMotion m;
      for (std::uint32_t p : chosen) m.tags.push_back(P.tag[p]);
      std::sort(m.tags.begin(), m.tags.end());
      m.table = table;
      m.fixVx = bc.fixVx;
      m.fixVy = bc.fixVy;
      w.boundaryMotions.push_back(std::move(m));
    }
    for (std::uint32_t p : chosen) {
      if (bc.fixVx) P.fixity[p] |= kFixVx, P.fixedVel[p].x = v0.x, P.vel[p].x = v0.x;
      if (bc.fixVy) P.fixity[p] |= kFixVy, P.fixedVel[p].y = v0.y, P.vel[p].y = v0.y;
      if (bc.fixSpin) P.fixity[p] |= kFixSpin, P.fixedSpin[p] = bc.spin, P.spin[p] = bc.spin;
      const bool moving = bc.velocity.x != 0 || bc.velocity.y != 0 || tableMaxSpeed(table) > 0;
      (moving ? out.loading.driven : out.loading.held).push_back(P.tag[p]);
      if (moving && def.loading.source == "boundary:" + bc.name) sourceDriven.push_back(P.tag[p]);
    }
    out.notes.push_back(fmt::format("boundary {}: {} particles", bc.name, chosen.size()));
  }
  // A particle chosen by two boundaries (a corner) is listed once.
  for (auto* list : {&out.loading.driven, &out.loading.held}) {
    std::sort(list->begin(), list->end());
    list->erase(std::unique(list->begin(), list->end()), list->end());
  }
  if (!out.errors.empty()) return;

  // Density scaling (quasi-static device, docs/models.md section 2).
  if (def.densityScale != 1) w.particles.scaleMass(def.densityScale);

  // Walls need the contact stiffness for their default; a first neighbour
  // list gives it.
  for (auto& e : initialize(w)) fail(at(whole(def), e));
  if (!out.errors.empty()) return;
  const Real kRef = stiffestContact(w);
  for (const auto& wd : def.walls) {
    Wall wall;
    wall.name = wd.name;
    wall.points = wd.points;
    wall.velocityTable = velocityTableOf(wd.velocity, wd.velocityTable, wd.rampTime);
    wall.velocity = wall.velocityTable.empty() ? wd.velocity : tableVelocity(wall.velocityTable, 0);
    if (wd.servo.enabled) {
      Real length = 0;
      for (std::size_t k = 0; k + 1 < wd.points.size(); ++k)
        length += debond::length(wd.points[k + 1] - wd.points[k]);
      wall.servo.enabled = true;
      wall.servo.direction = wd.servo.direction;
      wall.servo.target =
          wd.servo.stress > 0 ? wd.servo.stress * length * w.settings.thickness : wd.servo.force;
      wall.servo.gain = wd.servo.gain;
      wall.servo.maxSpeed = wd.servo.maxSpeed;
    }
    wall.contact.normalStiffness = wd.stiffness > 0 ? wd.stiffness : wd.stiffnessFactor * kRef;
    wall.contact.stiffnessRatio = wd.stiffnessRatio;
    wall.contact.friction = wd.friction;
    wall.reference = wd.points.empty() ? Vec2{} : wd.points.front();
    w.walls.push_back(wall);
  }
  if (def.blade.enabled) {
    const BladeGeometry blade = placeBlade(w, def.blade);
    if (!blade.error.empty()) {
      fail(at(def.blade.at, blade.error));
      return;
    }
    Wall wall;
    wall.name = "blade";
    wall.points = blade.points;
    wall.velocity = {def.blade.velocity, 0};
    // Ten times the stiffest contact or bond among the discs it cuts (the
    // droplet: every group but the fibre). Rigid against what it touches;
    // ten times the fibre's would only divide the time step by about three.
    std::int32_t fibre = -1;
    for (std::int32_t g = 0; g < w.groupCount(); ++g)
      if (w.groupNames[std::size_t(g)] == "fibre") fibre = g;
    const auto cut = [&](std::uint32_t i, std::uint32_t j) {
      return w.particles.group[i] != fibre && w.particles.group[j] != fibre;
    };
    Real kCut = 0;
    for (std::size_t c = 0; c < w.contacts.size(); ++c)
      if (cut(w.contacts.pair[c].i, w.contacts.pair[c].j)) kCut = std::max(kCut, w.contacts.kn[c]);
    forEachStore(w.bonds, [&](const auto& store) {
      for (std::size_t b = 0; b < store.size(); ++b)
        if (cut(store.i[b], store.j[b])) kCut = std::max(kCut, store.coeffs[b].kn);
    });
    wall.contact.normalStiffness = def.blade.stiffnessFactor * (kCut > 0 ? kCut : kRef);
    wall.contact.stiffnessRatio = 1;
    wall.contact.friction = def.blade.friction;
    wall.reference = blade.tip;
    w.walls.push_back(wall);
    out.loading.bladeWall = static_cast<int>(w.walls.size() - 1);
    out.loading.speed = def.blade.velocity;
    out.notes.push_back(fmt::format(
        "blade: {} vise, face angle {:.1f} deg, tip at ({:.2f}, {:.2f}) um", def.blade.style,
        def.blade.faceAngle * 180 / kPi, blade.tip.x * 1e6, blade.tip.y * 1e6));
  }
  chooseLoadingSource(def, std::move(sourceDriven), out);
  if (!out.errors.empty()) return;
  if (!def.walls.empty() || def.blade.enabled)
    for (auto& e : initialize(w)) fail(at(whole(def), e));
}

/// The settings a scenario gives every world, a saved specimen's included
/// (the thickness belongs to the specimen and is set apart).
void applyRunSettings(const ScenarioDef& def, WorldSettings& s) {
  s.gravity = def.gravity;
  s.localDamping = def.localDamping;
  s.viscousDamping = def.viscousDamping;
  s.timeStepSafety = def.timeStepSafety;
  s.fixedTimeStep = def.fixedTimeStep;
  s.sortInterval = def.sortInterval;
}

/// World settings, groups, their materials and the contact laws between
/// them; the material of each group (in the scenario's order).
std::vector<const MaterialDef*> setUpGroups(const ScenarioDef& def, BuildResult& out) {
  World& w = out.world;
  w.settings.thickness = def.thickness;
  applyRunSettings(def, w.settings);
  if (def.groups.empty()) out.errors.push_back(at(whole(def), "the scenario defines no [[group]]"));
  std::vector<const MaterialDef*> material;
  for (const auto& g : def.groups) {
    w.group(g.name);
    const MaterialDef* m = findMaterial(def, g.material);
    if (!m)
      out.errors.push_back(
          at(g.at, fmt::format("group '{}' names unknown material '{}'", g.name, g.material)));
    material.push_back(m);
  }
  if (!out.errors.empty()) return material;
  for (std::int32_t a = 0; a < w.groupCount(); ++a)
    for (std::int32_t b = 0; b < w.groupCount(); ++b)
      w.setContactLaw(a, b, combine(*material[std::size_t(a)], *material[std::size_t(b)]));
  return material;
}

/// The scenario's [bonds] rules with the world's group ids.
std::vector<BondRule> bondRulesOf(const ScenarioDef& def, BuildResult& out) {
  const World& w = out.world;
  std::vector<BondRule> bondRules;
  for (const auto& b : def.bonds) {
    BondRule r;
    auto groupId = [&](const std::string& name) {
      if (name == "*") return BondRule::kAnyGroup;
      for (std::int32_t g = 0; g < w.groupCount(); ++g)
        if (w.groupNames[std::size_t(g)] == name) return g;
      out.errors.push_back(at(b.at, fmt::format("bond rule names unknown group '{}'", name)));
      return BondRule::kAnyGroup;
    };
    r.groupA = groupId(b.groupA);
    r.groupB = groupId(b.groupB);
    r.kind = b.kind.empty() ? b.groupA + "-" + b.groupB : b.kind;
    if (!modelMatchesParams(b)) {
      out.errors.push_back(
          at(b.at, fmt::format("bond rule '{}': unknown bond model '{}'", r.kind, b.model)));
      continue;
    }
    r.params = b.params;
    if (b.region) r.where = [region = toRegion(*b.region)](Vec2 x) { return region.contains(x); };
    for (auto& e : validateBondParams(r.params))
      out.errors.push_back(at(b.at, fmt::format("bond rule '{}': {}", r.kind, e)));
    bondRules.push_back(r);
  }
  return bondRules;
}

/// Bonds between the pairs closer than the gap tolerance, by the rules.
void installByGap(const ScenarioDef& def, const std::vector<BondRule>& bondRules,
                  BuildResult& out) {
  if (bondRules.empty()) return;
  const InstallReport rep = installBonds(out.world, bondRules, def.bondGapTolerance);
  for (std::size_t k = 0; k < bondRules.size(); ++k)
    out.notes.push_back(fmt::format("bonds {}: {}", bondRules[k].kind, rep.perRule[k]));
}

/// Area of each group's part of the specimen region (unit: m^2), as
/// assignGroups shares it out: a group with a region gets what of the
/// specimen it covers and the groups before it did not (first rule wins), the
/// default group the rest.
std::vector<Real> groupAreas(const ScenarioDef& def, const Region& specimen,
                             std::int32_t defaultGroup) {
  std::vector<Real> area(def.groups.size(), 0);
  std::optional<Region> taken;  // union of the group regions so far
  for (std::size_t g = 0; g < def.groups.size(); ++g) {
    if (!def.groups[g].region) continue;
    const Region r = toRegion(*def.groups[g].region);
    Region part = specimen - (specimen - r);  // the intersection
    if (taken) part = part - *taken;
    area[g] = part.area();
    taken = taken ? *taken | r : r;
  }
  area[std::size_t(defaultGroup)] += taken ? (specimen - *taken).area() : specimen.area();
  return area;
}

/// Packing statistics of a loaded specimen. The file keeps the discs, not
/// the region they were packed in: the porosity is measured over the discs'
/// bounding box, contacts with the packer's gap tolerance (1e-3 r_min), and
/// the bonded coordination from the bonds.
PackingReport measureLoadedSpecimen(const World& w) {
  PackingReport rep;
  const ParticleStore& P = w.particles;
  if (P.size() == 0) return rep;
  constexpr Real kHuge = std::numeric_limits<Real>::max();
  Vec2 lo{kHuge, kHuge}, hi{-kHuge, -kHuge};
  Real rMin = kHuge, rMax = 0;
  for (std::size_t p = 0; p < P.size(); ++p) {
    const Real r = P.radius[p];
    lo = {std::min(lo.x, P.pos[p].x - r), std::min(lo.y, P.pos[p].y - r)};
    hi = {std::max(hi.x, P.pos[p].x + r), std::max(hi.y, P.pos[p].y + r)};
    rMin = std::min(rMin, r);
    rMax = std::max(rMax, r);
  }
  PackingParams pp;
  pp.sizes = SizeDistribution::uniform(rMin, rMax);
  rep = measurePacking(Region::rectangle(lo, hi), pp, P.pos, P.radius);
  rep.targetPorosity = 0;
  rep.sizeDeviation = 0;
  rep.problems.clear();
  rep.overBoundingBox = true;
  std::size_t bonds = 0;
  forEachStore(w.bonds, [&](const auto& store) { bonds += store.size(); });
  rep.bondCoordination = 2 * static_cast<Real>(bonds) / static_cast<Real>(P.size());
  return rep;
}

/// A saved specimen (kind = "file"): particles, groups, contact laws and
/// bonds come from the file; the scenario adds its loading.
BuildResult buildFromSpecimenFile(const ScenarioDef& def, BuildResult out) {
  if (const std::string err = loadWorld(def.specimen.file, out.world); !err.empty()) {
    out.errors.push_back(at(def.specimen.fileAt, err));
    return out;
  }
  restoreDerived(out.world);
  out.packing = measureLoadedSpecimen(out.world);
  // Disc densities from the masses; the solid fraction is known (over the
  // bounding box) only where one group fills the specimen.
  const World& w = out.world;
  const ParticleStore& P = w.particles;
  out.groups.resize(std::size_t(w.groupCount()));
  std::vector<Real> mass(out.groups.size(), 0), volume(out.groups.size(), 0);
  for (std::size_t p = 0; p < P.size(); ++p) {
    const auto g = std::size_t(P.group[p]);
    ++out.groups[g].particles;
    mass[g] += P.mass[p];
    volume[g] += kPi * P.radius[p] * P.radius[p] * w.settings.thickness;
  }
  const Real unknown = std::numeric_limits<Real>::quiet_NaN();
  std::size_t used = 0;
  for (const GroupDensity& d : out.groups) used += d.particles > 0;
  for (std::size_t g = 0; g < out.groups.size(); ++g) {
    GroupDensity& d = out.groups[g];
    d.name = w.groupNames[g];
    d.discDensity = volume[g] > 0 ? mass[g] / volume[g] : 0;
    d.solidFraction = used == 1 && d.particles > 0 ? 1 - out.packing.porosity : unknown;
    d.bulkDensity = d.discDensity * d.solidFraction;
    if (d.particles == 0) continue;
    out.notes.push_back(
        std::isnan(d.solidFraction)
            ? fmt::format("group {}: {} particles, disc density {:.6g} kg/m^3, bulk density not "
                          "known (the file keeps no group regions)",
                          d.name, d.particles, d.discDensity)
            : fmt::format("group {}: {} particles, solid fraction {:.4f} (over the bounding "
                          "box), disc density {:.6g} kg/m^3, bulk density {:.6g} kg/m^3",
                          d.name, d.particles, d.solidFraction, d.discDensity, d.bulkDensity));
  }
  out.specimen = encodeWorld(out.world);
  // The parser could not know the file's groups: check the boundaries' here.
  const std::vector<std::string>& names = out.world.groupNames;
  for (const auto& bc : def.boundaries)
    for (const auto& g : bc.select.groups)
      if (std::find(names.begin(), names.end(), g) == names.end()) {
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "'" : ", '") + n + "'";
        out.errors.push_back(at(bc.at, fmt::format("group '{}' is not a group of the saved "
                                                   "specimen (its groups: {})",
                                                   g, list)));
      }
  if (!out.errors.empty()) return out;
  applyRunSettings(def, out.world.settings);
  out.notes.push_back(
      fmt::format("specimen from {}: {} particles", def.specimen.file, out.world.particles.size()));
  applyLoading(def, out);
  reorderIfScattered(def, out);
  return out;
}

/// The bonds of a bond list: each listed pair takes the first rule whose
/// kind label is the pair's kind, whose groups are the pair's and whose
/// region (if any) holds its contact point. Broken bonds are left out;
/// yielded ones start intact (the list carries no plastic history).
void installListed(const ScenarioDef& def, const std::vector<BondRule>& rules,
                   const CsvParticles& particles, const CsvBonds& bonds, BuildResult& out) {
  World& w = out.world;
  const ParticleStore& P = w.particles;
  // Particles were added in the list's tag order: a tag's rank is its index.
  const auto indexOf = [&](std::uint32_t tag) {
    const auto it =
        std::lower_bound(particles.rows.begin(), particles.rows.end(), tag,
                         [](const CsvParticle& p, std::uint32_t t) { return p.tag < t; });
    return static_cast<std::uint32_t>(it - particles.rows.begin());
  };
  std::vector<std::size_t> perRule(rules.size(), 0);
  std::size_t broken = 0, yielded = 0;
  for (const CsvBond& b : bonds.rows) {
    if (out.errors.size() >= 20) break;
    if (b.state == "broken") {
      ++broken;
      continue;
    }
    const std::uint32_t i = indexOf(b.tagI), j = indexOf(b.tagJ);
    const auto rule = std::find_if(rules.begin(), rules.end(), [&](const BondRule& r) {
      return r.kind == b.kind && r.matches(P.group[i], P.group[j]) &&
             (!r.where || r.where(pairContactPoint(P, i, j)));
    });
    const std::string groups = fmt::format("'{}' and '{}'", w.groupNames[std::size_t(P.group[i])],
                                           w.groupNames[std::size_t(P.group[j])]);
    if (rule == rules.end()) {
      std::string known;
      for (const BondRule& r : rules) known += (known.empty() ? "'" : ", '") + r.kind + "'";
      out.errors.push_back(fmt::format(
          "{}:{}: column 'kind': no [[bonds.rule]] of kind '{}' bonds groups {}{} (the rules' "
          "kinds: {})",
          bonds.source, b.line, b.kind, groups,
          std::any_of(rules.begin(), rules.end(),
                      [&](const BondRule& r) { return r.kind == b.kind && r.where; })
              ? " at this pair's contact point"
              : "",
          known.empty() ? "none" : known));
      continue;
    }
    const std::size_t k = std::size_t(rule - rules.begin());
    if (!b.model.empty() && b.model != def.bonds[k].model) {
      out.errors.push_back(fmt::format(
          "{}:{}: column 'model': the list says '{}', but the rule of kind '{}' for groups {} "
          "gives '{}'",
          bonds.source, b.line, b.model, b.kind, groups, def.bonds[k].model));
      continue;
    }
    bool applies = true;
    for (std::size_t c = 0; c < kBondColumnCount; ++c)
      if (b.coeff[c] && !bondColumnApplies(def.bonds[k].model, static_cast<BondColumn>(c))) {
        out.errors.push_back(fmt::format(
            "{}:{}: column '{}': does not apply to the {} of the rule of kind '{}' "
            "for groups {}; leave the field empty",
            bonds.source, b.line, kBondColumnNames[c], def.bonds[k].model, b.kind, groups));
        applies = false;
      }
    if (!applies) continue;
    installBondWithColumns(w, std::min(i, j), std::max(i, j), *rule, b);
    ++perRule[k];
    yielded += b.state == "yielded";
  }
  if (!out.errors.empty()) return;
  for (std::size_t k = 0; k < rules.size(); ++k)
    out.notes.push_back(fmt::format("bonds {}: {} (listed)", rules[k].kind, perRule[k]));
  if (broken > 0) out.notes.push_back(fmt::format("bonds: {} listed as broken left out", broken));
  if (yielded > 0)
    out.notes.push_back(
        fmt::format("bonds: {} listed as yielded start intact (the list carries "
                    "no plastic history)",
                    yielded));
}

/// A file's disc density (LAMMPS) that differs from its material's by more
/// than this fraction is refused.
constexpr Real kFileDensityTolerance = 1e-6;

/// A particle list (kind = "csv", or a LAMMPS data file, kind = "lammps"),
/// with an optional bond list: the scenario
/// gives the materials, contact laws and bond rules; without a bond list the
/// rules bond by the gap tolerance, as for a packed specimen.
BuildResult buildFromCsv(const ScenarioDef& def, BuildResult out) {
  World& w = out.world;
  const std::vector<const MaterialDef*> material = setUpGroups(def, out);
  if (!out.errors.empty()) return out;
  for (std::size_t g = 0; g < def.groups.size(); ++g)
    if (material[g]->bulkDensity > 0)
      out.errors.push_back(
          at(def.groups[g].at,
             fmt::format("group '{}': material '{}' gives bulk_density, which needs the region the "
                         "specimen was packed in; with specimen.kind = \"csv\" give 'density' "
                         "(of the discs)",
                         def.groups[g].name, material[g]->name)));
  if (!out.errors.empty()) return out;
  CsvReadOptions options;
  options.maxRows = static_cast<std::size_t>(kMaxParticles);
  options.overlapTolerance = def.specimen.maxOverlap;
  for (const auto& g : def.groups) options.groups.push_back(g.name);
  // The rows of either format; each message names its file and line.
  CsvParticles rows;
  std::optional<CsvBonds> listed;
  if (def.specimen.kind == SpecimenDef::Kind::Lammps) {
    LammpsData data = readLammpsData(def.specimen.data,
                                     {options, def.specimen.atomTypes, def.specimen.bondTypes});
    rows = std::move(data.particles);
    if (data.hasBonds) listed = std::move(data.bonds);
  } else {
    rows = readParticlesCsv(def.specimen.particles, options);
    if (rows.errors.empty() && !def.specimen.bonds.empty())
      listed = readBondsCsv(def.specimen.bonds, rows);
  }
  if (rows.errors.empty() && listed) rows.errors = listed->errors;
  // A file's disc density must be the group's: the material's governs.
  for (const CsvParticle& row : rows.rows) {
    if (!(row.density > 0) || rows.errors.size() >= 20) continue;
    const MaterialDef& m = *material[std::size_t(w.group(row.group))];
    if (std::abs(row.density - m.density) > kFileDensityTolerance * m.density)
      rows.errors.push_back(fmt::format(
          "{}:{}: density {} kg/m^3 is not the {} kg/m^3 of material '{}' (group '{}'; at most "
          "{:g} relative apart): the material's density gives the discs' mass",
          rows.source, row.line, row.density, m.density, m.name, row.group, kFileDensityTolerance));
  }
  if (!rows.errors.empty()) {
    out.errors = rows.errors;
    return out;
  }
  ParticleStore& P = w.particles;
  out.groups.resize(def.groups.size());
  for (const CsvParticle& row : rows.rows) {
    const std::int32_t g = w.group(row.group);
    P.add(row.pos, row.radius, material[std::size_t(g)]->density, w.settings.thickness, g);
    P.vel.back() = row.vel;
    P.spin.back() = row.spin;
    ++out.groups[std::size_t(g)].particles;
  }
  const Real unknown = std::numeric_limits<Real>::quiet_NaN();
  for (std::size_t g = 0; g < def.groups.size(); ++g) {
    GroupDensity& d = out.groups[g];
    d.name = def.groups[g].name;
    d.discDensity = material[g]->density;
    d.solidFraction = unknown;
    d.bulkDensity = unknown;
    out.notes.push_back(fmt::format("group {}: {} particles, disc density {:.6g} kg/m^3", d.name,
                                    d.particles, d.discDensity));
  }
  const std::vector<BondRule> rules = bondRulesOf(def, out);
  if (!out.errors.empty()) return out;
  if (!listed)
    installByGap(def, rules, out);
  else
    installListed(def, rules, rows, *listed, out);
  if (!out.errors.empty()) return out;
  out.packing = measureLoadedSpecimen(w);
  out.specimen = encodeWorld(w);
  out.notes.push_back(fmt::format("specimen from {}: {} particles", rows.source, P.size()));
  applyLoading(def, out);
  reorderIfScattered(def, out);
  return out;
}

}  // namespace

LinearContactParams combineMaterials(const MaterialDef& a, const MaterialDef& b) {
  return combine(a, b);
}

std::string describeAt(const SourcePos& p, std::string_view message) { return at(p, message); }

BuildResult buildWorld(const ScenarioDef& def) {
  BuildResult out;
  if (def.specimen.kind == SpecimenDef::Kind::File)
    return buildFromSpecimenFile(def, std::move(out));
  if (def.specimen.kind == SpecimenDef::Kind::Csv || def.specimen.kind == SpecimenDef::Kind::Lammps)
    return buildFromCsv(def, std::move(out));
  World& w = out.world;
  auto fail = [&](std::string msg) { out.errors.push_back(std::move(msg)); };

  const WorldSettings& s = w.settings;
  const std::vector<const MaterialDef*> material = setUpGroups(def, out);
  if (!out.errors.empty()) return out;

  // Specimen.
  const SpecimenDef& sp = def.specimen;
  const Region region = toRegion(sp.region);
  std::vector<Vec2> pos;
  std::vector<Real> radius;
  if (const std::string problem = tooManyParticles(sp, region); !problem.empty()) {
    fail(at(sp.at, problem));
    return out;
  }
  if (sp.kind == SpecimenDef::Kind::Random) {
    PackingParams pp;
    pp.sizes = SizeDistribution::uniform(sp.radiusMin, sp.radiusMax);
    pp.porosity = sp.porosity;
    pp.seed = sp.seed;
    for (auto& e : pp.validate()) fail(at(sp.at, e));
    if (!out.errors.empty()) return out;
    Packing packing = packDiscs(region, pp);
    pos = std::move(packing.pos);
    radius = std::move(packing.radius);
    out.packing = packing.report;
  } else {
    LatticePacking lattice = fillLattice(
        region, sp.kind == SpecimenDef::Kind::Square ? LatticeKind::Square : LatticeKind::Hexagonal,
        sp.radius);
    pos = std::move(lattice.pos);
    radius = std::move(lattice.radius);
    out.packing.particleCount = pos.size();
    out.packing.regionArea = region.area();
    Real solid = 0;
    for (Real r : radius) solid += kPi * r * r;
    out.packing.porosity = out.packing.regionArea > 0 ? 1 - solid / out.packing.regionArea : 0;
  }
  if (pos.empty()) {
    fail(at(sp.regionAt, "the specimen region holds no particles"));
    return out;
  }
  std::vector<GroupRule> rules;
  std::int32_t defaultGroup = 0;
  for (std::int32_t g = 0; g < w.groupCount(); ++g) {
    const GroupDef& gd = def.groups[std::size_t(g)];
    if (gd.region)
      rules.push_back({g, toRegion(*gd.region)});
    else
      defaultGroup = g;
  }
  const std::vector<std::int32_t> groupOf = assignGroups(pos, rules, defaultGroup);
  // Densities: a material's `density` is its discs'; its `bulk_density` sets
  // the discs' density from the group's solid fraction, measured here.
  const std::vector<Real> area = groupAreas(def, region, defaultGroup);
  out.groups.resize(def.groups.size());
  std::vector<Real> solid(def.groups.size(), 0);
  for (std::size_t p = 0; p < pos.size(); ++p) {
    solid[std::size_t(groupOf[p])] += kPi * radius[p] * radius[p];
    ++out.groups[std::size_t(groupOf[p])].particles;
  }
  for (std::size_t g = 0; g < def.groups.size(); ++g) {
    GroupDensity& d = out.groups[g];
    const MaterialDef& m = *material[g];
    d.name = def.groups[g].name;
    d.solidFraction = area[g] > 0 ? solid[g] / area[g] : 0;
    d.fromBulk = m.bulkDensity > 0;
    d.discDensity = d.fromBulk ? m.bulkDensity / d.solidFraction : m.density;
    d.bulkDensity = d.discDensity * d.solidFraction;
    if (d.particles == 0) {
      fail(at(def.groups[g].regionAt,
              fmt::format("group '{}' holds no particles{}", d.name,
                          def.groups[g].region ? ": no particle centre lies in its region"
                                               : ": the other groups' regions take them all")));
    } else if (d.fromBulk && !(d.solidFraction > 0 && d.solidFraction <= 1)) {
      fail(at(def.groups[g].at,
              fmt::format("group '{}': material '{}' gives bulk_density, but the group's solid "
                          "fraction {} (disc area / area {} m^2) is not in (0, 1]",
                          d.name, m.name, d.solidFraction, area[g])));
    } else {
      out.notes.push_back(fmt::format(
          "group {}: {} particles, solid fraction {:.4f}, disc density {:.6g} kg/m^3, bulk "
          "density {:.6g} kg/m^3 ({})",
          d.name, d.particles, d.solidFraction, d.discDensity, d.bulkDensity,
          d.fromBulk ? "bulk_density given" : "density is the discs'"));
    }
  }
  if (!out.errors.empty()) return out;
  for (std::size_t p = 0; p < pos.size(); ++p)
    w.particles.add(pos[p], radius[p], out.groups[std::size_t(groupOf[p])].discDensity, s.thickness,
                    groupOf[p]);

  // Bonds by group pair.
  const std::vector<BondRule> bondRules = bondRulesOf(def, out);
  if (!out.errors.empty()) return out;
  installByGap(def, bondRules, out);

  out.specimen = encodeWorld(w);
  applyLoading(def, out);
  return out;
}

}  // namespace debond
