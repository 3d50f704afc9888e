// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// 3D ScenarioDef -> World3, in the 2D set-up's order: specimen, groups,
// materials and contact laws, bonds, boundary conditions, walls (whose
// default stiffness depends on the sphere contacts), the loading source.
#include "setup/build_world3.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "setup/microbond3.h"
#include "specimen/lattice3.h"
#include "world/world_file.h"

namespace debond {

Region3 toRegion3(const Region3Def& d) {
  using S = Region3Def::Shape;
  switch (d.shape) {
    case S::Box:
      return Region3::box(d.min, d.max);
    case S::Cylinder:
      return Region3::cylinder(d.start, d.end, d.radius);
    case S::Ellipsoid:
      return Region3::ellipsoid(d.center, d.semiAxes);
    case S::HalfSpace:
      return Region3::halfSpace(d.point, d.normal);
    case S::Intersection:
    case S::Union:
    case S::Difference: {
      Region3 r = toRegion3(d.parts.at(0));
      for (std::size_t k = 1; k < d.parts.size(); ++k) {
        const Region3 part = toRegion3(d.parts[k]);
        r = d.shape == S::Union          ? r.unite(part)
            : d.shape == S::Intersection ? r.intersect(part)
                                         : r.subtract(part);
      }
      return r;
    }
  }
  return Region3::box({}, {});
}

namespace {

const auto at = describeAt;

SourcePos whole(const ScenarioDef& def) {
  SourcePos p;
  p.file = def.file;
  return p;
}

/// Most spheres a specimen may have (as 2D: far below what exhausts memory).
constexpr double kMaxParticles = 20e6;

/// A bond rule with the world's group ids and its model's index in BondModels3.
struct BondRule3 {
  static constexpr std::int32_t kAnyGroup = -1;
  std::int32_t groupA = kAnyGroup, groupB = kAnyGroup;
  std::string kind;
  BondParams params;
  std::optional<Region3> region;  ///< only pairs whose contact point lies inside
  bool matches(std::int32_t a, std::int32_t b) const {
    const auto ok = [](std::int32_t want, std::int32_t g) {
      return want == kAnyGroup || want == g;
    };
    return (ok(groupA, a) && ok(groupB, b)) || (ok(groupA, b) && ok(groupB, a));
  }
};

/// Whether the rule's model name is the 3D law its parameters are for.
bool modelMatchesParams3(const BondDef& b) {
  bool same = false;
  std::size_t k = 0;
  BondModels3::forEach([&](auto tag) {
    using M = typename decltype(tag)::Model;
    if (k++ == b.params.index()) same = M::kName == b.model;
  });
  return same;
}

/// Install one bond of the rule's model (BondModels3 by the variant's index:
/// model k of BondModels3 takes the Params of model k of BondModels).
void addBond3(World3& w, std::uint32_t i, std::uint32_t j, const BondRule3& r) {
  const BondKindId kind = w.bondKind(r.kind);
  std::size_t k = 0;
  BondModels3::forEach([&](auto tag) {
    using M = typename decltype(tag)::Model;
    if (k++ != r.params.index()) return;
    w.addBond<M>(w.particles.tag[i], w.particles.tag[j], std::get<typename M::Params>(r.params),
                 kind);
  });
}

Real stiffestContact(const World3& w) {
  Real k = 0;
  for (Real kn : w.contacts.kn) k = std::max(k, kn);
  forEachStore(w.bonds, [&](const auto& store) {
    for (const auto& c : store.coeffs) k = std::max(k, c.kn);
  });
  return k;
}

std::size_t bondTotal(const World3& w) {
  std::size_t n = 0;
  forEachStore(w.bonds, [&](const auto& store) { n += store.size(); });
  return n;
}

/// The settings a scenario gives every sphere world, a saved one's included.
void applyRunSettings3(const ScenarioDef& def, World3Settings& s) {
  s.gravity = def.gravity3;
  s.localDamping = def.localDamping;
  s.viscousDamping = def.viscousDamping;
  s.timeStepSafety = def.timeStepSafety;
  s.fixedTimeStep = def.fixedTimeStep;
}

/// Settings the 2D world has and the sphere world does not: refused by key.
void refuseTwoDimensional(const ScenarioDef& def, BuildResult3& out) {
  auto fail = [&](const SourcePos& p, std::string_view m) { out.errors.push_back(at(p, m)); };
  if (def.blade.enabled && !def.microbond.enabled)
    fail(def.blade.at, "[blade] is not available with world.dimension = 3 (use a [[wall]])");
  if (!def.walls.empty())
    fail(whole(def),
         "[[wall]] with 'points' (a 2D polyline) is not available with world.dimension = 3: give "
         "the wall's 'plane', 'rectangle' or 'polygons'");
  if (def.sortInterval != 0)
    fail(whole(def), "world.sort_interval is not available with world.dimension = 3");
  for (const auto& b : def.bonds)
    if (b.region) fail(b.at, "bonds.rule region: a 2D region in a 3D scenario (give a 3D shape)");
  for (const auto& bc : def.boundaries) {
    if (!bc.velocityTable.empty())
      fail(bc.at, fmt::format("boundary '{}': velocity_table is not available with "
                              "world.dimension = 3 (a constant velocity only)",
                              bc.name));
    if (bc.rampTime > 0)
      fail(bc.at, fmt::format("boundary '{}': ramp_time is not available with "
                              "world.dimension = 3 (a constant velocity only)",
                              bc.name));
    if (bc.select.region)
      fail(bc.at, fmt::format("boundary '{}': select.region is a 2D region; with "
                              "world.dimension = 3 give a 3D shape",
                              bc.name));
  }
  for (const auto& g : def.groups)
    if (g.region)
      fail(g.regionAt, fmt::format("group '{}': region is a 2D region; with world.dimension = 3 "
                                   "give a 3D shape",
                                   g.name));
}

/// World settings, groups, their materials and the contact laws between them.
std::vector<const MaterialDef*> setUpGroups3(const ScenarioDef& def, BuildResult3& out) {
  World3& w = out.world;
  applyRunSettings3(def, w.settings);
  if (def.groups.empty()) out.errors.push_back(at(whole(def), "the scenario defines no [[group]]"));
  std::vector<const MaterialDef*> material;
  for (const auto& g : def.groups) {
    w.group(g.name);
    const MaterialDef* m = nullptr;
    for (const auto& candidate : def.materials)
      if (candidate.name == g.material) m = &candidate;
    if (!m)
      out.errors.push_back(
          at(g.at, fmt::format("group '{}' names unknown material '{}'", g.name, g.material)));
    material.push_back(m);
  }
  if (!out.errors.empty()) return material;
  for (std::int32_t a = 0; a < w.groupCount(); ++a)
    for (std::int32_t b = 0; b < w.groupCount(); ++b)
      w.setContactLaw(a, b, combineMaterials(*material[std::size_t(a)], *material[std::size_t(b)]));
  return material;
}

std::vector<BondRule3> bondRulesOf3(const ScenarioDef& def, BuildResult3& out) {
  const World3& w = out.world;
  std::vector<BondRule3> rules;
  for (const auto& b : def.bonds) {
    BondRule3 r;
    auto groupId = [&](const std::string& name) {
      if (name == "*") return BondRule3::kAnyGroup;
      for (std::int32_t g = 0; g < w.groupCount(); ++g)
        if (w.groupNames[std::size_t(g)] == name) return g;
      out.errors.push_back(at(b.at, fmt::format("bond rule names unknown group '{}'", name)));
      return BondRule3::kAnyGroup;
    };
    r.groupA = groupId(b.groupA);
    r.groupB = groupId(b.groupB);
    r.kind = b.kind.empty() ? b.groupA + "-" + b.groupB : b.kind;
    if (!modelMatchesParams3(b)) {
      out.errors.push_back(
          at(b.at, fmt::format("bond rule '{}': unknown bond model '{}'", r.kind, b.model)));
      continue;
    }
    r.params = b.params;
    if (b.region3) r.region = toRegion3(*b.region3);
    for (auto& e : std::visit([](const auto& q) { return q.validate(); }, r.params))
      out.errors.push_back(at(b.at, fmt::format("bond rule '{}': {}", r.kind, e)));
    rules.push_back(r);
  }
  return rules;
}

/// Bonds between the sphere pairs closer than the gap tolerance, each by the
/// first rule whose groups it matches.
void installByGap3(const ScenarioDef& def, const std::vector<BondRule3>& rules, BuildResult3& out) {
  if (rules.empty()) return;
  World3& w = out.world;
  const ParticleStore3& P = w.particles;
  std::vector<IndexPair> pairs;
  CellGrid3 grid;
  // A microbond's fibre-matrix pairs may bond across a wider gap: the seam
  // where the fibre and the droplet were packed apart (setup/microbond3.h).
  const Real interfaceGap = def.microbond.enabled ? def.microbond.interfaceGapTolerance : 0;
  std::int32_t fibre = -1, matrix = -1;
  for (std::int32_t g = 0; g < w.groupCount(); ++g) {
    if (w.groupNames[std::size_t(g)] == "fibre") fibre = g;
    if (w.groupNames[std::size_t(g)] == "matrix") matrix = g;
  }
  grid.findPairs(P.pos, P.radius, std::max(def.bondGapTolerance, interfaceGap), {}, pairs);
  std::vector<std::size_t> perRule(rules.size(), 0);
  std::size_t unmatched = 0;
  for (const IndexPair p : pairs) {
    if (interfaceGap > def.bondGapTolerance &&
        length(P.pos[p.j] - P.pos[p.i]) - P.radius[p.i] - P.radius[p.j] > def.bondGapTolerance &&
        std::minmax(P.group[p.i], P.group[p.j]) != std::minmax(fibre, matrix))
      continue;
    // The contact point of the pair (docs/models.md section 1): x_i + R_i n
    // for touching spheres, on the line of centres.
    const Vec3 d = P.pos[p.j] - P.pos[p.i];
    const Real L = length(d);
    const Vec3 xc = L > 0 ? P.pos[p.i] + (P.radius[p.i] / L) * d : P.pos[p.i];
    const auto rule = std::find_if(rules.begin(), rules.end(), [&](const BondRule3& r) {
      return r.matches(P.group[p.i], P.group[p.j]) && (!r.region || r.region->contains(xc));
    });
    if (rule == rules.end()) {
      ++unmatched;
      continue;
    }
    addBond3(w, std::min(p.i, p.j), std::max(p.i, p.j), *rule);
    ++perRule[std::size_t(rule - rules.begin())];
  }
  for (std::size_t k = 0; k < rules.size(); ++k)
    out.notes.push_back(fmt::format("bonds {}: {}", rules[k].kind, perRule[k]));
  if (unmatched > 0)
    out.notes.push_back(fmt::format("bonds: {} touching pairs no rule covers", unmatched));
}

std::vector<std::uint32_t> select3(const World3& w, const SelectionDef& s) {
  std::vector<std::int32_t> groups;
  for (const auto& name : s.groups)
    for (std::int32_t g = 0; g < w.groupCount(); ++g)
      if (w.groupNames[std::size_t(g)] == name) groups.push_back(g);
  const ParticleStore3& P = w.particles;
  std::optional<Region3> region;
  if (s.region3) region = toRegion3(*s.region3);
  std::vector<std::uint32_t> out;
  for (std::uint32_t p = 0; p < P.size(); ++p) {
    if (!s.groups.empty() && std::find(groups.begin(), groups.end(), P.group[p]) == groups.end())
      continue;
    if (region && !region->contains(P.pos[p])) continue;
    out.push_back(p);
  }
  return out;
}

/// The wall of a [[wall]] entry of a 3D scenario, without its stiffness.
Wall3 wallOf(const Wall3Def& d, std::vector<std::string>& problems) {
  Wall3 wall;
  wall.name = d.name;
  switch (d.kind) {
    case Wall3Def::Kind::Plane:
      if (!(length(d.normal) > 0)) {
        problems.push_back("the plane's normal is zero");
        return wall;
      }
      addPlane3(wall, d.point, d.normal);
      wall.reference = d.point;
      break;
    case Wall3Def::Kind::Rectangle:
      if (!(length(d.normal) > 0) || !(length(d.halfA) > 0) || !(length(d.halfB) > 0) ||
          std::abs(dot(d.halfA, d.halfB)) > 1e-9 * length(d.halfA) * length(d.halfB)) {
        problems.push_back(
            "the rectangle needs a non-zero normal and two non-zero, perpendicular half edges");
        return wall;
      }
      addRectangle3(wall, d.point, d.normal, d.halfA, d.halfB);
      wall.reference = d.point;
      break;
    case Wall3Def::Kind::Polygons:
      for (const auto& f : d.facets) addFacet3(wall, f);
      wall.reference = d.facets.empty() || d.facets[0].empty() ? Vec3{} : d.facets[0][0];
      break;
  }
  for (auto& e : finalizeWall3(wall)) problems.push_back(e);
  wall.velocity = d.velocity;
  wall.contact.stiffnessRatio = d.stiffnessRatio;
  wall.contact.friction = d.friction;
  return wall;
}

/// Boundary conditions, density scaling, walls and the loading source.
void applyLoading3(const ScenarioDef& def, BuildResult3& out) {
  World3& w = out.world;
  auto fail = [&](std::string msg) { out.errors.push_back(std::move(msg)); };
  std::vector<std::uint32_t> sourceDriven;
  for (const auto& bc : def.boundaries) {
    const auto chosen = select3(w, bc.select);
    if (chosen.empty()) {
      fail(at(bc.at, fmt::format("boundary '{}' selects no particles", bc.name)));
      continue;
    }
    ParticleStore3& P = w.particles;
    const Vec3 v = bc.velocity3, s = bc.spin3;
    const bool fixV[3] = {bc.fixVx, bc.fixVy, bc.fixVz};
    const bool fixW[3] = {bc.fixWx, bc.fixWy, bc.fixSpin};
    const Real vc[3] = {v.x, v.y, v.z}, sc[3] = {s.x, s.y, s.z};
    bool moving = false;
    for (int c = 0; c < 3; ++c) moving = moving || (fixV[c] && vc[c] != 0);
    for (std::uint32_t p : chosen) {
      Real* fv[3] = {&P.fixedVel[p].x, &P.fixedVel[p].y, &P.fixedVel[p].z};
      Real* pv[3] = {&P.vel[p].x, &P.vel[p].y, &P.vel[p].z};
      Real* fw[3] = {&P.fixedSpin[p].x, &P.fixedSpin[p].y, &P.fixedSpin[p].z};
      Real* pw[3] = {&P.spin[p].x, &P.spin[p].y, &P.spin[p].z};
      for (int c = 0; c < 3; ++c) {
        if (fixV[c]) P.fixity[p] |= fixVelBit(c), *fv[c] = vc[c], *pv[c] = vc[c];
        if (fixW[c]) P.fixity[p] |= fixSpinBit<Dim3>(c), *fw[c] = sc[c], *pw[c] = sc[c];
      }
      (moving ? out.loading.driven : out.loading.held).push_back(P.tag[p]);
      if (moving && def.loading.source == "boundary:" + bc.name) sourceDriven.push_back(P.tag[p]);
    }
    out.notes.push_back(fmt::format("boundary {}: {} particles", bc.name, chosen.size()));
  }
  for (auto* list : {&out.loading.driven, &out.loading.held}) {
    std::sort(list->begin(), list->end());
    list->erase(std::unique(list->begin(), list->end()), list->end());
  }
  if (!out.errors.empty()) return;

  if (def.densityScale != 1) w.particles.scaleMass(def.densityScale);

  // The walls' default stiffness needs the contacts: a first neighbour list.
  for (auto& e : initialize(w)) fail(at(whole(def), e));
  if (!out.errors.empty()) return;
  const Real kRef = stiffestContact(w);
  for (const auto& wd : def.walls3) {
    std::vector<std::string> problems;
    Wall3 wall = wallOf(wd, problems);
    for (const auto& e : problems) fail(at(wd.at, fmt::format("wall '{}': {}", wd.name, e)));
    const Real kn = wd.stiffness > 0 ? wd.stiffness : wd.stiffnessFactor * kRef;
    if (!(kn > 0))
      fail(at(wd.at, fmt::format("wall '{}': stiffness 0 takes stiffness_factor x the stiffest "
                                 "contact, but the specimen has no contact or bond; give "
                                 "'stiffness'",
                                 wd.name)));
    wall.contact.normalStiffness = kn;
    w.walls.push_back(std::move(wall));
  }
  if (!out.errors.empty()) return;

  const std::string& source = def.loading.source;
  if (source == "blade" && def.microbond.enabled) {
    // The blades are placed after the walls (setup/microbond3.h).
  } else if (source == "blade") {
    fail(at(whole(def), "[loading] source = \"blade\": a 3D scenario has no blade"));
  } else if (source.rfind("wall:", 0) == 0) {
    const std::string name = source.substr(5);
    for (std::size_t k = 0; k < w.walls.size(); ++k)
      if (w.walls[k].name == name) out.loading.wall = static_cast<int>(k);
    if (out.loading.wall < 0) {
      fail(at(whole(def), fmt::format("[loading] source names unknown wall '{}'", name)));
    } else {
      const Wall3& wall = w.walls[std::size_t(out.loading.wall)];
      if (!(length(wall.velocity) > 0))
        fail(at(whole(def), fmt::format("[loading] source: wall '{}' does not move; the loading "
                                        "wall needs a velocity",
                                        name)));
      out.loading.speed = length(wall.velocity);
      out.notes.push_back(fmt::format("loading: wall {}", name));
    }
  } else if (source.rfind("boundary:", 0) == 0) {
    if (sourceDriven.empty()) {
      fail(at(whole(def), fmt::format("[loading] source: boundary '{}' prescribes no velocity; "
                                      "the loading boundary must move",
                                      source.substr(9))));
    } else {
      std::sort(sourceDriven.begin(), sourceDriven.end());
      sourceDriven.erase(std::unique(sourceDriven.begin(), sourceDriven.end()), sourceDriven.end());
      out.loading.driven = std::move(sourceDriven);
      out.notes.push_back(fmt::format("loading: boundary {}", source.substr(9)));
    }
  }
  if (out.loading.wall < 0 && !out.loading.driven.empty()) {
    const ParticleStore3& P = w.particles;
    Real speed = 0;
    for (std::uint32_t tag : out.loading.driven)
      speed = std::max(speed, length(P.fixedVel[P.indexOf(tag)]));
    out.loading.speed = speed;
  }
  if (!out.errors.empty()) return;
  if (!def.walls3.empty())
    for (auto& e : initialize(w)) fail(at(whole(def), e));
}

/// A saved sphere world (kind = "file"): particles, groups, contact laws and
/// bonds come from the file; the scenario adds its loading.
BuildResult3 buildFromFile3(const ScenarioDef& def, BuildResult3 out) {
  if (const std::string err = loadWorld(def.specimen.file, out.world); !err.empty()) {
    out.errors.push_back(at(def.specimen.fileAt, err));
    return out;
  }
  restoreDerived(out.world);
  World3& w = out.world;
  const ParticleStore3& P = w.particles;
  // The file keeps the spheres, not their region: measure over their box.
  if (P.size() > 0) {
    constexpr Real kHuge = std::numeric_limits<Real>::max();
    Vec3 lo{kHuge, kHuge, kHuge}, hi{-kHuge, -kHuge, -kHuge};
    Real rMin = kHuge, rMax = 0;
    for (std::size_t p = 0; p < P.size(); ++p) {
      const Real r = P.radius[p];
      lo = {std::min(lo.x, P.pos[p].x - r), std::min(lo.y, P.pos[p].y - r),
            std::min(lo.z, P.pos[p].z - r)};
      hi = {std::max(hi.x, P.pos[p].x + r), std::max(hi.y, P.pos[p].y + r),
            std::max(hi.z, P.pos[p].z + r)};
      rMin = std::min(rMin, r);
      rMax = std::max(rMax, r);
    }
    SpherePackParams pp;
    pp.sizes = SizeDistribution::uniform(rMin, rMax);
    out.packing.stats = measureSpherePack(Region3::box(lo, hi), pp, P.pos, P.radius);
    out.packing.overBoundingBox = true;
    out.packing.bondCoordination = 2 * Real(bondTotal(w)) / Real(P.size());
  }
  out.groups.resize(std::size_t(w.groupCount()));
  std::vector<Real> mass(out.groups.size(), 0), volume(out.groups.size(), 0);
  for (std::size_t p = 0; p < P.size(); ++p) {
    const auto g = std::size_t(P.group[p]);
    ++out.groups[g].particles;
    mass[g] += P.mass[p];
    volume[g] += 4 * kPi / 3 * P.radius[p] * P.radius[p] * P.radius[p];
  }
  const Real unknown = std::numeric_limits<Real>::quiet_NaN();
  for (std::size_t g = 0; g < out.groups.size(); ++g) {
    GroupDensity& d = out.groups[g];
    d.name = w.groupNames[g];
    d.discDensity = volume[g] > 0 ? mass[g] / volume[g] : 0;
    d.solidFraction = out.groups.size() == 1 ? 1 - out.packing.stats.porosity : unknown;
    d.bulkDensity = d.discDensity * d.solidFraction;
  }
  out.specimen = encodeWorld(w);
  const std::vector<std::string>& names = w.groupNames;
  for (const auto& bc : def.boundaries)
    for (const auto& g : bc.select.groups)
      if (std::find(names.begin(), names.end(), g) == names.end())
        out.errors.push_back(
            at(bc.at, fmt::format("group '{}' is not a group of the saved specimen", g)));
  if (!out.errors.empty()) return out;
  applyRunSettings3(def, w.settings);
  out.notes.push_back(fmt::format("specimen from {}: {} spheres", def.specimen.file, P.size()));
  applyLoading3(def, out);
  return out;
}

/// Volume of each group's part of the specimen region (unit: m^3), shared
/// out as the groups are (first region wins, the default group the rest).
std::vector<Real> groupVolumes(const ScenarioDef& def, const Region3& specimen,
                               std::int32_t defaultGroup) {
  std::vector<Real> volume(def.groups.size(), 0);
  std::optional<Region3> taken;
  for (std::size_t g = 0; g < def.groups.size(); ++g) {
    if (!def.groups[g].region3) continue;
    const Region3 r = toRegion3(*def.groups[g].region3);
    Region3 part = specimen & r;
    if (taken) part = part - *taken;
    volume[g] = part.volume(128);
    taken = taken ? *taken | r : r;
  }
  volume[std::size_t(defaultGroup)] += taken ? (specimen - *taken).volume(128) : specimen.volume();
  return volume;
}

}  // namespace

BuildResult3 buildWorld3(const ScenarioDef& given) {
  // A microbond's [microbond] stands for its region, groups, held end and
  // symmetry walls; its blades follow the packing.
  const ScenarioDef def = given.microbond.enabled ? expandMicrobond3(given) : given;
  BuildResult3 out;
  refuseTwoDimensional(def, out);
  if (!out.errors.empty()) return out;
  using K = SpecimenDef::Kind;
  const SpecimenDef& sp = def.specimen;
  if (sp.kind == K::File) return buildFromFile3(def, std::move(out));
  if (sp.kind != K::Random && sp.kind != K::SimpleCubic && sp.kind != K::Fcc && sp.kind != K::Hcp) {
    out.errors.push_back(at(sp.at,
                            "specimen.kind: with world.dimension = 3 the kind is \"random\", "
                            "\"simple_cubic\", \"fcc\", \"hcp\" or \"file\""));
    return out;
  }
  World3& w = out.world;
  const std::vector<const MaterialDef*> material = setUpGroups3(def, out);
  if (!out.errors.empty()) return out;

  // Specimen.
  const Region3 region = toRegion3(sp.region3);
  const Box3 box = region.bounds();
  if (!box.isFinite() || box.isEmpty()) {
    out.errors.push_back(at(sp.regionAt, "the specimen region is unbounded or empty"));
    return out;
  }
  const Real volume = region.volume();
  const Real rMin = sp.kind == K::Random ? sp.radiusMin : sp.radius;
  if (!(rMin > 0)) {
    out.errors.push_back(at(sp.at, sp.kind == K::Random ? "specimen.radius_min must be > 0"
                                                        : "specimen.radius must be > 0"));
    return out;
  }
  if (const double count = volume / (4 * kPi / 3 * rMin * rMin * rMin); count > kMaxParticles) {
    out.errors.push_back(at(
        sp.at, fmt::format("the specimen would hold about {:.2g} spheres, more than the limit of "
                           "{:g} million; use larger spheres or a smaller region",
                           count, kMaxParticles / 1e6)));
    return out;
  }
  SpherePackParams pp;
  std::vector<Vec3> pos;
  std::vector<Real> radius;
  try {
    if (sp.kind == K::Random) {
      pp.sizes = SizeDistribution::uniform(sp.radiusMin, sp.radiusMax);
      pp.porosity = sp.porosity;
      pp.seed = sp.seed;
      for (auto& e : pp.validate()) out.errors.push_back(at(sp.at, e));
      if (!out.errors.empty()) return out;
      SpherePack pack = def.microbond.enabled ? packMicrobond3(def, pp) : packSpheres(region, pp);
      pos = std::move(pack.centre);
      radius = std::move(pack.radius);
      out.packing.stats = pack.stats;
    } else if (def.microbond.fibreSphereRadiusMin > 0) {
      out.errors.push_back(at(
          def.microbond.at, "microbond.fibre_sphere_radius_min needs specimen.kind = \"random\""));
      return out;
    } else {
      Lattice3Params lp;
      lp.kind = sp.kind == K::SimpleCubic ? Lattice3Kind::SimpleCubic
                : sp.kind == K::Fcc       ? Lattice3Kind::Fcc
                                          : Lattice3Kind::Hcp;
      lp.radius = sp.radius;
      SphereLattice lattice = fillLattice3(region, lp);
      pos = std::move(lattice.centre);
      radius = std::move(lattice.radius);
      pp.sizes = SizeDistribution::uniform(sp.radius, sp.radius);
      if (!pos.empty()) out.packing.stats = measureSpherePack(region, pp, pos, radius);
    }
  } catch (const std::exception& e) {
    out.errors.push_back(at(sp.at, e.what()));
    return out;
  }
  if (pos.empty()) {
    out.errors.push_back(at(sp.regionAt, "the specimen region holds no particles"));
    return out;
  }

  // Groups: the first group whose region holds the centre; one without a
  // region takes the rest.
  std::int32_t defaultGroup = 0;
  std::vector<std::pair<std::int32_t, Region3>> rules;
  for (std::int32_t g = 0; g < w.groupCount(); ++g) {
    const GroupDef& gd = def.groups[std::size_t(g)];
    if (gd.region3)
      rules.emplace_back(g, toRegion3(*gd.region3));
    else
      defaultGroup = g;
  }
  std::vector<std::int32_t> groupOf(pos.size(), defaultGroup);
  for (std::size_t p = 0; p < pos.size(); ++p)
    for (const auto& [g, r] : rules)
      if (r.contains(pos[p])) {
        groupOf[p] = g;
        break;
      }
  const std::vector<Real> groupVolume = groupVolumes(def, region, defaultGroup);
  out.groups.resize(def.groups.size());
  std::vector<Real> solid(def.groups.size(), 0);
  for (std::size_t p = 0; p < pos.size(); ++p) {
    solid[std::size_t(groupOf[p])] += 4 * kPi / 3 * radius[p] * radius[p] * radius[p];
    ++out.groups[std::size_t(groupOf[p])].particles;
  }
  for (std::size_t g = 0; g < def.groups.size(); ++g) {
    GroupDensity& d = out.groups[g];
    const MaterialDef& m = *material[g];
    d.name = def.groups[g].name;
    d.solidFraction = groupVolume[g] > 0 ? solid[g] / groupVolume[g] : 0;
    d.fromBulk = m.bulkDensity > 0;
    d.discDensity = d.fromBulk ? m.bulkDensity / d.solidFraction : m.density;
    d.bulkDensity = d.discDensity * d.solidFraction;
    if (d.particles == 0) {
      out.errors.push_back(
          at(def.groups[g].regionAt,
             fmt::format("group '{}' holds no particles{}", d.name,
                         def.groups[g].region3 ? ": no sphere centre lies in its region"
                                               : ": the other groups' regions take them all")));
    } else if (d.fromBulk && !(d.solidFraction > 0 && d.solidFraction <= 1)) {
      out.errors.push_back(
          at(def.groups[g].at,
             fmt::format("group '{}': material '{}' gives bulk_density, but the group's solid "
                         "fraction {} is not in (0, 1]",
                         d.name, m.name, d.solidFraction)));
    } else {
      out.notes.push_back(fmt::format(
          "group {}: {} spheres, solid fraction {:.4f}, sphere density {:.6g} kg/m^3, bulk "
          "density {:.6g} kg/m^3 ({})",
          d.name, d.particles, d.solidFraction, d.discDensity, d.bulkDensity,
          d.fromBulk ? "bulk_density given" : "density is the spheres'"));
    }
  }
  if (!out.errors.empty()) return out;
  for (std::size_t p = 0; p < pos.size(); ++p)
    w.particles.add(pos[p], radius[p], out.groups[std::size_t(groupOf[p])].discDensity, 1,
                    groupOf[p]);

  const std::vector<BondRule3> bondRules = bondRulesOf3(def, out);
  if (!out.errors.empty()) return out;
  installByGap3(def, bondRules, out);
  out.packing.bondCoordination = 2 * Real(bondTotal(w)) / Real(w.particles.size());

  out.specimen = encodeWorld(w);
  applyLoading3(def, out);
  if (def.microbond.enabled && out.errors.empty()) {
    for (auto& e : addMicrobondBlades3(w, def, out.loading, out.notes))
      out.errors.push_back(at(def.blade.at, e));
    if (out.errors.empty())
      for (auto& e : initialize(w)) out.errors.push_back(at(whole(def), e));
  }
  return out;
}

}  // namespace debond
