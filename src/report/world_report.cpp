// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// World -> history rows, pictures and ParaView frames.
#include "report/world_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace debond {

namespace {

constexpr const char* kStatusName[3] = {"intact", "yielded", "broken"};

/// Calls fn(i, j, state, kind) for every bond of every model.
template <class Fn>
void forEachBond(const World& w, Fn&& fn) {
  forEachStore(w.bonds, [&](const auto& store) {
    for (std::size_t b = 0; b < store.size(); ++b)
      fn(store.i[b], store.j[b], store.state[b], store.kind[b]);
  });
}

/// Contact point of a bond (docs/models.md section 1) from the current positions.
Vec2 bondPoint(const ParticleStore& P, std::uint32_t i, std::uint32_t j) {
  const Vec2 d = P.pos[j] - P.pos[i];
  const Real L = length(d);
  const Real overlap = P.radius[i] + P.radius[j] - L;
  return P.pos[i] + (P.radius[i] - 0.5 * overlap) * (L > 0 ? (1 / L) * d : Vec2{});
}

/// Direction of motion of a driven particle: the fastest point of its
/// boundary's velocity table (the direction stays put while the table ramps
/// or pauses), else its prescribed velocity. False when it does not move.
bool drivenDirection(const World& w, std::uint32_t tag, Vec2& along) {
  for (const BoundaryMotion& m : w.boundaryMotions)
    if (std::binary_search(m.tags.begin(), m.tags.end(), tag)) {
      along = tableDirection(m.table);
      return along != Vec2{};
    }
  const Vec2 v = w.particles.fixedVel[w.particles.indexOf(tag)];
  const Real speed = length(v);
  if (!(speed > 0)) return false;
  along = (1 / speed) * v;
  return true;
}

}  // namespace

std::vector<std::string> energyColumns() {
  return {"kinetic_J", "strain_J",   "wall_work_J", "fixity_work_J",       "body_work_J",
          "damping_J", "friction_J", "softening_J", "contact_formation_J", "imbalance_J"};
}

std::vector<double> energyValues(const EnergyLedger& e) {
  return {e.kinetic, e.strain,   e.wallWork,  e.fixityWork,       e.bodyWork,
          e.damping, e.friction, e.softening, e.contactFormation, e.imbalance()};
}

std::vector<std::string> historyColumns(const World& w) {
  std::vector<std::string> c = {"time_s",        "step",
                                "disp_m",        "force_x_N",
                                "force_y_N",     "kinetic_J",
                                "strain_J",      "wall_work_J",
                                "fixity_work_J", "body_work_J",
                                "damping_J",     "friction_J",
                                "softening_J",   "contact_formation_J",
                                "imbalance_J",   "kinetic_over_strain"};
  for (const auto& kind : w.bondKindNames)
    for (const char* s : kStatusName) c.push_back(fmt::format("{}_{}", kind, s));
  c.push_back("debonded_length_m");
  c.push_back("contacts");
  c.push_back("wall_contacts");
  for (const Wall& wall : w.walls)
    for (const char* q : {"fx_N", "fy_N", "disp_m"})
      c.push_back(fmt::format("wall_{}_{}", wall.name, q));
  return c;
}

Real wallDisplacement(const Wall& wall) { return dot(wall.displacement, wall.direction()); }

Real loadingDisplacement(const World& w, const Loading& load, const std::vector<Vec2>& start) {
  if (load.wall >= 0) return wallDisplacement(w.walls[std::size_t(load.wall)]);
  if (load.bladeWall >= 0) return w.walls[std::size_t(load.bladeWall)].displacement.x;
  if (load.driven.empty()) return 0;
  Real sum = 0;
  const ParticleStore& P = w.particles;
  for (std::uint32_t tag : load.driven) {
    const std::uint32_t p = P.indexOf(tag);
    Vec2 along;
    if (drivenDirection(w, tag, along)) sum += dot(P.pos[p] - start[tag], along);
  }
  return sum / Real(load.driven.size());
}

Vec2 loadingForce(const World& w, const Loading& load) {
  // The cutting force is what the blade exerts on the specimen: minus what
  // the specimen pushes on the blade, so pushing the droplet along +x reads
  // as a positive force.
  if (load.wall >= 0) {
    // A loading wall: what it exerts on the specimen along and across its
    // direction of motion (a platen pressing in reads positive).
    const Wall& wall = w.walls[std::size_t(load.wall)];
    const Vec2 along = wall.direction();
    return {-dot(wall.force, along), -dot(wall.force, perp(along))};
  }
  if (load.bladeWall >= 0) return -w.walls[std::size_t(load.bladeWall)].force;
  // Driven particles: the reaction that keeps each at its velocity (minus the
  // force the rest of the specimen puts on it), resolved along its own
  // direction of motion (x) and across it (y), and summed. Along the drive
  // this is the force conjugate to loadingDisplacement (their product's rate
  // is the power put in), so grips pulled apart add up instead of cancelling.
  Vec2 f;
  const ParticleStore& P = w.particles;
  for (std::uint32_t tag : load.driven) {
    const std::uint32_t p = P.indexOf(tag);
    Vec2 along;
    if (!drivenDirection(w, tag, along)) continue;
    f.x -= dot(P.force[p], along);
    f.y -= dot(P.force[p], perp(along));
  }
  return f;
}

Real debondedLength(const World& w) {
  BondKindId interface = 255;
  for (std::size_t k = 0; k < w.bondKindNames.size(); ++k)
    if (w.bondKindNames[k] == "interface") interface = static_cast<BondKindId>(k);
  if (interface == 255) return 0;
  // Each bond is placed by its fibre end where there is a "fibre" group: a
  // broken bond's matrix end may be a fragment thrown far from the interface.
  std::int32_t fibre = -1;
  for (std::size_t g = 0; g < w.groupNames.size(); ++g)
    if (w.groupNames[g] == "fibre") fibre = static_cast<std::int32_t>(g);
  const ParticleStore& P = w.particles;
  std::vector<std::pair<Real, bool>> xs;  // x of the bond, broken?
  forEachBond(w, [&](std::uint32_t i, std::uint32_t j, const BondState& s, BondKindId kind) {
    if (kind != interface) return;
    const Real x = P.group[i] == fibre   ? P.pos[i].x
                   : P.group[j] == fibre ? P.pos[j].x
                                         : bondPoint(P, i, j).x;
    xs.push_back({x, s.status == BondStatus::Broken});
  });
  if (xs.size() < 2) return 0;
  std::sort(xs.begin(), xs.end());
  // Each bond stands for the interface halfway to its neighbours.
  Real length = 0;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    if (!xs[k].second) continue;
    const Real lo = k > 0 ? 0.5 * (xs[k].first + xs[k - 1].first) : xs[k].first;
    const Real hi = k + 1 < xs.size() ? 0.5 * (xs[k].first + xs[k + 1].first) : xs[k].first;
    length += hi - lo;
  }
  return length;
}

TouchingContacts touchingContacts(const World& w) {
  TouchingContacts n;
  const ParticleStore& P = w.particles;
  for (std::size_t c = 0; c < w.contacts.size(); ++c) {
    const auto [i, j] = w.contacts.pair[c];
    const Real reach = P.radius[i] + P.radius[j];
    if (lengthSq(P.pos[j] - P.pos[i]) < reach * reach) ++n.discs;
  }
  for (std::size_t c = 0; c < w.wallContacts.size(); ++c) {
    const std::uint32_t p = w.wallContacts.particle[c];
    Vec2 xw;
    if (wallContactPoint(w, c, xw) && lengthSq(P.pos[p] - xw) < P.radius[p] * P.radius[p])
      ++n.walls;
  }
  return n;
}

std::vector<double> historyRow(World& w, const Loading& load, const std::vector<Vec2>& start) {
  updateStrainEnergy(w);
  const EnergyLedger& e = w.energy;
  const Vec2 f = loadingForce(w, load);
  std::vector<double> row = {w.time,
                             double(w.stepCount),
                             loadingDisplacement(w, load, start),
                             f.x,
                             f.y,
                             e.kinetic,
                             e.strain,
                             e.wallWork,
                             e.fixityWork,
                             e.bodyWork,
                             e.damping,
                             e.friction,
                             e.softening,
                             e.contactFormation,
                             e.imbalance(),
                             e.strain > 0 ? e.kinetic / e.strain : 0};
  for (std::size_t k = 0; k < w.bondKindNames.size(); ++k)
    for (int s = 0; s < 3; ++s)
      row.push_back(k < w.bondCounts.byKind.size() ? double(w.bondCounts.byKind[k][s]) : 0);
  row.push_back(debondedLength(w));
  const TouchingContacts touching = touchingContacts(w);
  row.push_back(double(touching.discs));
  row.push_back(double(touching.walls));
  for (const Wall& wall : w.walls) {
    row.push_back(wall.force.x);
    row.push_back(wall.force.y);
    row.push_back(wallDisplacement(wall));
  }
  return row;
}

void writeWorldPicture(const World& w, const std::filesystem::path& pngPath,
                       const std::filesystem::path& svgPath, const std::string& title,
                       std::optional<PictureBox> view, bool network) {
  const ParticleStore& P = w.particles;
  PictureScene scene;
  scene.pos = P.pos;
  scene.radius = P.radius;
  scene.group = P.group;
  scene.title = title;
  scene.view = view;
  // Colours by group name, so a matrix is blue whatever its group index.
  for (std::int32_t g = 0; g < w.groupCount(); ++g) {
    const std::string& name = w.groupNames[std::size_t(g)];
    scene.groupColors.push_back(name == "fibre"    ? kColorFibre
                                : name == "matrix" ? kColorMatrix
                                                   : defaultGroupColor(g));
  }
  forEachBond(w, [&](std::uint32_t i, std::uint32_t j, const BondState& s, BondKindId) {
    if (s.status == BondStatus::Intact) return;
    scene.markers.push_back(
        {bondPoint(P, i, j), s.status == BondStatus::Broken ? kColorRed : kColorBlack});
  });
  for (const Wall& wall : w.walls) {
    PicturePolyline line;
    for (std::size_t k = 0; k < wall.points.size(); ++k) line.points.push_back(wall.vertex(k));
    line.color = {0.35, 0.35, 0.35};
    line.widthPx = 3;
    scene.polylines.push_back(line);
  }
  if (network) {
    std::vector<std::int32_t> ci, cj;
    std::vector<Real> fn;
    forEachStore(w.bonds, [&](const auto& store) {
      for (std::size_t b = 0; b < store.size(); ++b) {
        if (store.state[b].status == BondStatus::Broken) continue;
        ci.push_back(std::int32_t(store.i[b]));
        cj.push_back(std::int32_t(store.j[b]));
        fn.push_back(store.state[b].normal);
      }
    });
    for (std::size_t c = 0; c < w.contacts.size(); ++c) {
      const auto [i, j] = w.contacts.pair[c];
      const Real overlap = P.radius[i] + P.radius[j] - length(P.pos[j] - P.pos[i]);
      if (overlap <= 0) continue;
      ci.push_back(std::int32_t(i));
      cj.push_back(std::int32_t(j));
      fn.push_back(w.contacts.kn[c] * overlap);
    }
    scene.lines = contactNetworkLines(P.pos, ci, cj, fn);
  }
  PictureOptions opt;
  if (view) opt.discAlpha = network ? 0.35 : 1.0;
  writePicture(scene, opt, pngPath.string(), svgPath.string());
}

void writeWorldVtu(const World& w, const std::filesystem::path& dir, int frame, PvdIndex& index) {
  const ParticleStore& P = w.particles;
  const std::string pname = fmt::format("particles_{:05d}.vtu", frame);
  const std::string bname = fmt::format("bonds_{:05d}.vtu", frame);
  ParticlesVtuView pv;
  pv.pos = P.pos;
  pv.radius = P.radius;
  pv.velocity = P.vel;
  pv.group = P.group;
  // Average stress of each disc (tension positive): sigma = (1/V) sum over
  // its contacts and bonds of f (x) r, with f the force the disc receives,
  // r = x_c - x_p the branch vector, V = pi R^2 t. Wall contacts are left out.
  std::vector<Stress2D> stress(P.size());
  auto addPair = [&](std::uint32_t i, std::uint32_t j, Real normal, Real shear) {
    const ContactFrame f = makeFrame(P.pos[i], P.pos[j], P.radius[i], P.radius[j], {}, {}, 0, 0, 0);
    const Vec2 fj = normal * f.n + shear * f.s;
    for (const auto& [p, force] : {std::pair{j, fj}, std::pair{i, -fj}}) {
      const Vec2 r = f.xc - P.pos[p];
      stress[p].xx += force.x * r.x;
      stress[p].yy += force.y * r.y;
      stress[p].xy += 0.5 * (force.x * r.y + force.y * r.x);
    }
  };
  for (std::size_t c = 0; c < w.contacts.size(); ++c) {
    const auto [i, j] = w.contacts.pair[c];
    const Real overlap = P.radius[i] + P.radius[j] - length(P.pos[j] - P.pos[i]);
    if (overlap > 0) addPair(i, j, w.contacts.kn[c] * overlap, w.contacts.shear[c]);
  }
  forEachBond(w, [&](std::uint32_t i, std::uint32_t j, const BondState& s, BondKindId) {
    if (s.status != BondStatus::Broken) addPair(i, j, s.normal, s.shear);
  });
  for (std::size_t p = 0; p < P.size(); ++p) {
    const Real volume = kPi * P.radius[p] * P.radius[p] * w.settings.thickness;
    stress[p].xx /= volume;
    stress[p].yy /= volume;
    stress[p].xy /= volume;
  }
  pv.stress = stress;
  pv.time = w.time;
  writeParticlesVtu(dir / pname, pv);
  std::vector<std::int32_t> bi, bj, kind, state;
  std::vector<Real> force;
  forEachBond(w, [&](std::uint32_t i, std::uint32_t j, const BondState& s, BondKindId k) {
    bi.push_back(std::int32_t(i));
    bj.push_back(std::int32_t(j));
    kind.push_back(k);
    state.push_back(static_cast<std::int32_t>(s.status));
    force.push_back(s.normal);
  });
  BondsVtuView bv;
  bv.points = P.pos;
  bv.i = bi;
  bv.j = bj;
  bv.kind = kind;
  bv.state = state;
  bv.force = force;
  bv.time = w.time;
  writeBondsVtu(dir / bname, bv);
  index.add(w.time, pname, 0);
  index.add(w.time, bname, 1);
}

void writeWorldVtu(const World3& w, const std::filesystem::path& dir, int frame, PvdIndex& index) {
  const ParticleStore3& P = w.particles;
  const std::string pname = fmt::format("particles_{:05d}.vtu", frame);
  const std::string bname = fmt::format("bonds_{:05d}.vtu", frame);
  // Average stress of each sphere (tension positive): sigma = (1/V) sum over
  // its contacts and bonds of the symmetric part of f (x) r, f the force the
  // sphere receives at the contact point, r = x_c - x_p, V = 4/3 pi R^3.
  std::vector<Stress3D> stress(P.size());
  auto addPair = [&](std::uint32_t i, std::uint32_t j, Real normal, Vec3 shear) {
    const ContactFrame3 f =
        sphereFrame(P.pos[i], P.pos[j], P.radius[i], P.radius[j], {}, {}, {}, {}, 0, {});
    const Vec3 fj = normal * f.n + shear;
    for (const auto& [p, force] : {std::pair{j, fj}, std::pair{i, -fj}}) {
      const Vec3 r = f.xc - P.pos[p];
      Stress3D& s = stress[p];
      s.xx += force.x * r.x;
      s.yy += force.y * r.y;
      s.zz += force.z * r.z;
      s.xy += 0.5 * (force.x * r.y + force.y * r.x);
      s.yz += 0.5 * (force.y * r.z + force.z * r.y);
      s.xz += 0.5 * (force.x * r.z + force.z * r.x);
    }
  };
  for (std::size_t c = 0; c < w.contacts.size(); ++c) {
    const auto [i, j] = w.contacts.pair[c];
    const Real overlap = P.radius[i] + P.radius[j] - length(P.pos[j] - P.pos[i]);
    if (overlap > 0) addPair(i, j, w.contacts.kn[c] * overlap, w.contacts.shear[c]);
  }
  std::vector<std::int32_t> bi, bj, kind, state;
  std::vector<Real> force;
  forEachStore(w.bonds, [&](const auto& store) {
    for (std::size_t b = 0; b < store.size(); ++b) {
      const BondState3& s = store.state[b];
      if (s.status != BondStatus::Broken) addPair(store.i[b], store.j[b], s.normal, s.shear);
      bi.push_back(std::int32_t(store.i[b]));
      bj.push_back(std::int32_t(store.j[b]));
      kind.push_back(store.kind[b]);
      state.push_back(static_cast<std::int32_t>(s.status));
      force.push_back(s.normal);
    }
  });
  for (std::size_t p = 0; p < P.size(); ++p) {
    const Real volume = (4.0 / 3.0) * kPi * P.radius[p] * P.radius[p] * P.radius[p];
    Stress3D& s = stress[p];
    for (Real* c : {&s.xx, &s.yy, &s.zz, &s.xy, &s.yz, &s.xz}) *c /= volume;
  }
  ParticlesVtuView pv;
  pv.pos3 = P.pos;
  pv.radius = P.radius;
  pv.velocity3 = P.vel;
  pv.spin3 = P.spin;
  pv.group = P.group;
  pv.stress3 = stress;
  pv.time = w.time;
  writeParticlesVtu(dir / pname, pv);
  BondsVtuView bv;
  bv.points3 = P.pos;
  bv.i = bi;
  bv.j = bj;
  bv.kind = kind;
  bv.state = state;
  bv.force = force;
  bv.time = w.time;
  writeBondsVtu(dir / bname, bv);
  index.add(w.time, pname, 0);
  index.add(w.time, bname, 1);
}

}  // namespace debond
