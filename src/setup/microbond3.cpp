// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The 3D microbond set-up: the regions, groups, held end and symmetry walls
// a [microbond] stands for, and the knife-edge blades placed against the
// packed droplet by a scan from -x and a bisection, as the 2D blade is.
#include "setup/microbond3.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <variant>

#include "bonds/bond_area3.h"
#include "setup/build_world3.h"
#include "walls/wall_geometry3.h"
#include "world/world_tables.h"

namespace debond {

Real microbondFibreStart(const MicrobondDef& m) {
  return -0.5 * m.embeddedLength - m.overhangLoaded;
}
Real microbondFibreEnd(const MicrobondDef& m) { return 0.5 * m.embeddedLength + m.overhangFree; }

namespace {

Region3Def boxDef(Vec3 lo, Vec3 hi) {
  Region3Def r;
  r.shape = Region3Def::Shape::Box;
  r.min = lo;
  r.max = hi;
  return r;
}

Region3Def fibreDef(const MicrobondDef& m) {
  Region3Def r;
  r.shape = Region3Def::Shape::Cylinder;
  r.start = {microbondFibreStart(m), 0, 0};
  r.end = {microbondFibreEnd(m), 0, 0};
  r.radius = m.fibreRadius;
  return r;
}

Wall3Def symmetryPlane(const char* name, Vec3 normal, const SourcePos& at) {
  Wall3Def w;
  w.kind = Wall3Def::Kind::Plane;
  w.name = name;
  w.point = {0, 0, 0};
  w.normal = normal;
  // Twice the pair spring: a sphere on the plane meets its mirror image
  // through two springs in series, each half of the pair's length.
  w.stiffnessFactor = 2;
  w.stiffnessRatio = 1;
  w.friction = 0;
  w.at = at;
  return w;
}

Real stiffestPair(const World3& w) {
  Real k = 0;
  for (Real kn : w.contacts.kn) k = std::max(k, kn);
  forEachStore(w.bonds, [&](const auto& store) {
    for (const auto& c : store.coeffs) k = std::max(k, c.kn);
  });
  return k;
}

/// The knife edge of the blade at +y (upper) or -y, its edge at x.
KnifeEdge3 knifeAt(const ScenarioDef& def, bool upper, Real x, Real faceLength) {
  const MicrobondDef& m = def.microbond;
  const BladeDef& b = def.blade;
  // The contact face leans away from the droplet (-x) for a vertical vise
  // and over it (+x) for an inclined one; the back face opens towards -x.
  // Angles turn anticlockwise about +z: the lower blade mirrors the upper.
  const Real lean = b.style == "inclined" ? -1 : 1;
  const Real side = upper ? 1 : -1;
  KnifeEdge3 k;
  k.edgeCentre = {x, side * (m.fibreRadius + b.tipGap), 0};
  k.halfLength = 1.25 * m.dropletHeight;
  k.up = {0, side};
  k.faceAngle = side * lean * b.faceAngle;
  k.wedgeAngle = side * b.wedgeAngle;
  k.faceLength = faceLength;
  return k;
}

}  // namespace

ScenarioDef expandMicrobond3(const ScenarioDef& given) {
  ScenarioDef def = given;
  const MicrobondDef& m = def.microbond;
  const Real x0 = microbondFibreStart(m), x1 = microbondFibreEnd(m);
  const Real a = 0.5 * m.embeddedLength, b = m.dropletHeight;
  const bool quarter = m.symmetry == "quarter";

  Region3Def droplet;
  droplet.shape = Region3Def::Shape::Ellipsoid;
  droplet.center = {0, 0, 0};
  droplet.semiAxes = {a, b, b};
  Region3Def body;
  body.shape = Region3Def::Shape::Union;
  body.parts = {fibreDef(m), droplet};
  if (quarter) {
    Region3Def cut;
    cut.shape = Region3Def::Shape::Intersection;
    const Real far = 2 * b + x1 - x0;
    cut.parts = {body, boxDef({x0 - far, 0, 0}, {x1 + far, far, far})};
    body = cut;
  }
  def.specimen.region3 = body;
  def.specimen.regionAt = m.at;

  GroupDef fibre;
  fibre.name = "fibre";
  fibre.material = m.fibreMaterial;
  fibre.region3 = fibreDef(m);
  fibre.at = fibre.regionAt = m.at;
  GroupDef matrix;
  matrix.name = "matrix";
  matrix.material = m.matrixMaterial;
  matrix.at = matrix.regionAt = m.at;
  def.groups = {fibre, matrix};

  BoundaryDef held;
  held.name = kMicrobondHeldEnd;
  held.select.groups = {"fibre"};
  const Real r = m.fibreRadius + 1e-6;
  held.select.region3 = boxDef({x0 - 1e-6, -r, -r}, {x0 + m.heldLength, r, r});
  held.fixVx = held.fixVy = held.fixVz = true;
  held.at = m.at;
  def.boundaries.insert(def.boundaries.begin(), held);

  // An unbreakable fibre: its bonds' strengths become infinite (their
  // stiffness stays). The packed fibre breaks at a fraction of a real glass
  // fibre's strength (docs/virtual-tests.md), and a broken fibre ends the test.
  if (!m.fibreBreaks)
    for (BondDef& rule : def.bonds)
      if (rule.groupA == fibre.name && rule.groupB == fibre.name)
        std::visit(
            [](auto& p) {
              constexpr Real inf = std::numeric_limits<Real>::infinity();
              if constexpr (requires { p.tensileStrength; }) p.tensileStrength = inf;
              if constexpr (requires { p.shearStrength; }) p.shearStrength = inf;
              if constexpr (requires { p.cohesion; }) p.cohesion = 0;
            },
            rule.params);

  if (quarter) {
    def.walls3.push_back(symmetryPlane(kMicrobondSymmetryY, {0, 1, 0}, m.at));
    def.walls3.push_back(symmetryPlane(kMicrobondSymmetryZ, {0, 0, 1}, m.at));
  }
  return def;
}

SpherePack packMicrobond3(const ScenarioDef& def, const SpherePackParams& droplet) {
  const MicrobondDef& m = def.microbond;
  const Region3 whole = toRegion3(def.specimen.region3);
  if (!(m.fibreSphereRadiusMin > 0)) return packSpheres(whole, droplet);
  Region3 fibre = toRegion3(fibreDef(m));
  if (m.symmetry == "quarter") {
    const Real far = 2 * m.fibreRadius;
    fibre = fibre & toRegion3(boxDef({microbondFibreStart(m) - far, 0, 0},
                                     {microbondFibreEnd(m) + far, far, far}));
  }
  SpherePackParams fp = droplet;
  fp.sizes = SizeDistribution::uniform(m.fibreSphereRadiusMin, m.fibreSphereRadiusMax);
  fp.seed = droplet.seed + 1;
  SpherePack pack = packSpheres(fibre, fp);
  SpherePack rest = packSpheres(whole - fibre, droplet);
  pack.centre.insert(pack.centre.end(), rest.centre.begin(), rest.centre.end());
  pack.radius.insert(pack.radius.end(), rest.radius.begin(), rest.radius.end());
  const SpherePackStats fibreStats = pack.stats;
  pack.stats = measureSpherePack(whole, droplet, pack.centre, pack.radius);
  pack.stats.iterations = fibreStats.iterations + rest.stats.iterations;
  pack.stats.stages = fibreStats.stages + rest.stats.stages;
  pack.stats.removed = fibreStats.removed + rest.stats.removed;
  pack.stats.converged = fibreStats.converged && rest.stats.converged;
  return pack;
}

std::array<std::size_t, 2> holdSymmetryLayers(World3& w, const MicrobondDef& m) {
  std::array<std::size_t, 2> held{0, 0};
  if (m.symmetry != "quarter" || m.symmetryPlane != "roller") return held;
  // A packed sphere that touches a plane sits within 0.2 % of its radius
  // of it; the next layer is more than a radius farther.
  constexpr Real kTouch = 1.05;
  ParticleStore3& P = w.particles;
  // Per plane: its normal component, and the spins about its two in-plane axes.
  struct Plane {
    int normal, spinA, spinB;
    std::uint8_t bits;
  };
  const Plane planes[2] = {{1, 0, 2, kFixVy | kFixWx | kFixWz},
                           {2, 0, 1, kFixVz | kFixWx | kFixWy}};
  auto component = [](auto& v, int c) -> Real& { return c == 0 ? v.x : c == 1 ? v.y : v.z; };
  for (std::size_t p = 0; p < P.size(); ++p)
    for (int k = 0; k < 2; ++k) {
      const Plane& q = planes[k];
      if (!(component(P.pos[p], q.normal) < kTouch * P.radius[p])) continue;
      P.fixity[p] |= q.bits;
      component(P.fixedVel[p], q.normal) = component(P.vel[p], q.normal) = 0;
      for (int c : {q.spinA, q.spinB}) component(P.fixedSpin[p], c) = component(P.spin[p], c) = 0;
      ++held[std::size_t(k)];
    }
  return held;
}

namespace {

/// Visits every fibre-matrix bond as f(model tag, its coefficients, i, j).
template <class W, class F>
void forEachInterfaceBond(W& w, F&& f) {
  const std::int32_t fibre = findGroup(w, "fibre");
  const ParticleStore3& P = w.particles;
  forEachStore(w.bonds, [&](auto& store) {
    using M = typename std::remove_cvref_t<decltype(store)>::Model;
    for (std::size_t b = 0; b < store.size(); ++b) {
      const std::uint32_t i = store.i[b], j = store.j[b];
      if ((P.group[i] == fibre) != (P.group[j] == fibre)) f(M{}, store.coeffs[b], i, j);
    }
  });
}

Real interfaceArea(const MicrobondDef& m) {
  return (m.symmetry == "quarter" ? 0.25 : 1) * kPi * 2 * m.fibreRadius * m.embeddedLength;
}

}  // namespace

InterfaceCoverage interfaceCoverage(const World3& w, const MicrobondDef& m) {
  InterfaceCoverage c;
  Real area = 0;
  const ParticleStore3& P = w.particles;
  forEachInterfaceBond(w, [&](auto model, const auto& k, auto i, auto j) {
    ++c.bonds;
    area += bondArea3<decltype(model)>(k, P.radius[i], P.radius[j]);
  });
  c.fraction = area / interfaceArea(m);
  return c;
}

InterfaceCoverage matchInterfaceArea(World3& w, const MicrobondDef& m, std::string& error) {
  const InterfaceCoverage before = interfaceCoverage(w, m);
  if (before.bonds == 0) return before;
  bool scalable = true;
  forEachInterfaceBond(w, [&](auto model, const auto&, auto, auto) {
    scalable &= std::is_same_v<decltype(model), SofteningBond3>;
  });
  if (!scalable || !(before.fraction > 0)) {
    error =
        "microbond.interface_area = \"matched\" needs the interface's bonds to be "
        "softening bonds (the law with an area of its own)";
    return before;
  }
  const Real s = 1 / before.fraction;
  forEachInterfaceBond(w, [&](auto model, auto& k, auto, auto) {
    if constexpr (std::is_same_v<decltype(model), SofteningBond3>) {
      k.kn *= s;
      k.ks *= s;
      k.fnc *= s;
      k.fsc *= s;
      k.area *= s;
    }
  });
  return before;
}

std::vector<std::size_t> microbondBlades(const World3& w) {
  std::vector<std::size_t> out;
  for (const char* name : {kMicrobondBlade, kMicrobondBladeLower})
    for (std::size_t k = 0; k < w.walls.size(); ++k)
      if (w.walls[k].name == name) out.push_back(k);
  return out;
}

std::vector<std::string> addMicrobondBlades3(World3& w, const ScenarioDef& def, Loading& load,
                                             std::vector<std::string>& notes) {
  const MicrobondDef& m = def.microbond;
  const BladeDef& bd = def.blade;
  const ParticleStore3& P = w.particles;
  std::int32_t fibre = -1;
  for (std::int32_t g = 0; g < w.groupCount(); ++g)
    if (w.groupNames[std::size_t(g)] == "fibre") fibre = g;
  Real left = std::numeric_limits<Real>::infinity(), rMin = left;
  for (std::size_t p = 0; p < P.size(); ++p) {
    rMin = std::min(rMin, P.radius[p]);
    if (P.group[p] != fibre) left = std::min(left, P.pos[p].x - P.radius[p]);
  }
  if (!std::isfinite(left)) return {"the microbond's blades need droplet spheres to push"};
  const Real tipY = m.fibreRadius + bd.tipGap;
  const Real faceLength =
      bd.height > 0 ? bd.height : (m.dropletHeight - tipY) * 1.15 + 2 * bd.tipGap;
  const bool full = m.symmetry == "full";
  std::vector<std::string> problems;
  auto bladesAt = [&](Real x) {
    std::vector<Wall3> out;
    out.push_back(knifeEdgeBlade(knifeAt(def, true, x, faceLength), kMicrobondBlade, &problems));
    if (full)
      out.push_back(
          knifeEdgeBlade(knifeAt(def, false, x, faceLength), kMicrobondBladeLower, &problems));
    return out;
  };
  // Smallest gap between the blades' faces and any sphere surface.
  auto clearanceAt = [&](Real x) {
    const std::vector<Wall3> blades = bladesAt(x);
    Real gap = std::numeric_limits<Real>::infinity();
    for (const Wall3& wall : blades)
      for (std::size_t p = 0; p < P.size(); ++p)
        for (std::uint32_t f = 0; f < 2; ++f)
          gap = std::min(gap, closestOnFacet(wall, f, P.pos[p]).distance - P.radius[p]);
    return gap;
  };
  Real xClear = left - faceLength - 4 * bd.tipGap;
  if (clearanceAt(xClear) < bd.clearance)
    return {"the blades cannot be placed clear of the specimen"};
  if (!problems.empty()) return problems;
  // A step below the smallest radius: the thin blade cannot pass a sphere.
  const Real step = std::min(0.2 * bd.clearance + 0.05e-6, 0.5 * rMin);
  Real xHit = xClear;
  while (clearanceAt(xHit) >= bd.clearance) {
    xClear = xHit;
    xHit += step;
    if (xHit > left + 4 * faceLength) return {"the blades never reach the droplet"};
  }
  for (int it = 0; it < 40; ++it) {
    const Real mid = 0.5 * (xClear + xHit);
    (clearanceAt(mid) >= bd.clearance ? xClear : xHit) = mid;
  }
  // Ten times the stiffest pair among the droplet's spheres, as 2D.
  Real kCut = 0;
  const auto cut = [&](std::uint32_t i, std::uint32_t j) {
    return P.group[i] != fibre && P.group[j] != fibre;
  };
  for (std::size_t c = 0; c < w.contacts.size(); ++c)
    if (cut(w.contacts.pair[c].i, w.contacts.pair[c].j)) kCut = std::max(kCut, w.contacts.kn[c]);
  forEachStore(w.bonds, [&](const auto& store) {
    for (std::size_t b = 0; b < store.size(); ++b)
      if (cut(store.i[b], store.j[b])) kCut = std::max(kCut, store.coeffs[b].kn);
  });
  const Real kn = bd.stiffnessFactor * (kCut > 0 ? kCut : stiffestPair(w));
  for (Wall3& wall : bladesAt(xClear)) {
    wall.velocity = {bd.velocity, 0, 0};
    wall.contact.normalStiffness = kn;
    wall.contact.stiffnessRatio = 1;
    wall.contact.friction = bd.friction;
    w.walls.push_back(std::move(wall));
  }
  if (!problems.empty()) return problems;
  const std::vector<std::size_t> blades = microbondBlades(w);
  load.wall = static_cast<int>(blades.front());
  if (m.interfaceArea == "matched") {
    std::string error;
    const InterfaceCoverage c = matchInterfaceArea(w, m, error);
    if (!error.empty()) return {error};
    notes.push_back(
        fmt::format("microbond: {} interface bonds covered {:.3f} of the interface's area; their "
                    "stiffnesses, strengths and areas x {:.4g} (interface_area = \"matched\")",
                    c.bonds, c.fraction, 1 / c.fraction));
  } else {
    const InterfaceCoverage c = interfaceCoverage(w, m);
    notes.push_back(fmt::format(
        "microbond: {} interface bonds cover {:.3f} of the interface's area", c.bonds, c.fraction));
  }
  if (const auto held = holdSymmetryLayers(w, m); held[0] + held[1] > 0)
    notes.push_back(fmt::format(
        "microbond: symmetry planes as rollers: {} spheres held normal to y = 0, {} to z = 0",
        held[0], held[1]));
  load.speed = bd.velocity;
  notes.push_back(fmt::format(
      "microbond: {} model, {} vise, face angle {:.1f} deg, blade edge at x = {:.2f} um, "
      "y = {}{:.2f} um; forces reported x {}",
      m.symmetry, bd.style, bd.faceAngle * 180 / kPi, xClear * 1e6, full ? "+-" : "", tipY * 1e6,
      m.forceFactor()));
  return {};
}

}  // namespace debond
