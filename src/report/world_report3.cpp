// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// World3 -> history rows.
#include "report/world_report3.h"

#include <fmt/format.h>

#include <cmath>

#include "report/world_report.h"

namespace debond {

namespace {

constexpr const char* kStatusName[3] = {"intact", "yielded", "broken"};

}  // namespace

std::vector<std::string> historyColumns(const World3& w) {
  std::vector<std::string> c = {"time_s",   "step",     "disp_m",    "force_N",   "disp_x_m",
                                "disp_y_m", "disp_z_m", "force_x_N", "force_y_N", "force_z_N"};
  for (const auto& e : energyColumns()) c.push_back(e);
  c.push_back("kinetic_over_strain");
  for (const auto& kind : w.bondKindNames)
    for (const char* s : kStatusName) c.push_back(fmt::format("{}_{}", kind, s));
  c.push_back("contacts");
  c.push_back("wall_contacts");
  for (const Wall3& wall : w.walls)
    for (const char* q : {"fx_N", "fy_N", "fz_N", "disp_m"})
      c.push_back(fmt::format("wall_{}_{}", wall.name, q));
  return c;
}

Real wallDisplacement(const Wall3& wall) {
  const Real speed = length(wall.velocity);
  return speed > 0 ? dot(wall.displacement, (1 / speed) * wall.velocity) : 0;
}

bool drivenDirection3(const World3& w, std::uint32_t tag, Vec3& along) {
  const Vec3 v = w.particles.fixedVel[w.particles.indexOf(tag)];
  const Real speed = length(v);
  if (!(speed > 0)) return false;
  along = (1 / speed) * v;
  return true;
}

Real loadingDisplacement(const World3& w, const Loading& load, const std::vector<Vec3>& start) {
  if (load.wall >= 0) return wallDisplacement(w.walls[std::size_t(load.wall)]);
  if (load.driven.empty()) return 0;
  const ParticleStore3& P = w.particles;
  Real sum = 0;
  for (std::uint32_t tag : load.driven) {
    Vec3 along;
    if (drivenDirection3(w, tag, along)) sum += dot(P.pos[P.indexOf(tag)] - start[tag], along);
  }
  return sum / Real(load.driven.size());
}

Vec3 loadingDisplacementVector(const World3& w, const Loading& load,
                               const std::vector<Vec3>& start) {
  if (load.wall >= 0) return w.walls[std::size_t(load.wall)].displacement;
  if (load.driven.empty()) return {};
  const ParticleStore3& P = w.particles;
  Vec3 sum;
  for (std::uint32_t tag : load.driven) sum += P.pos[P.indexOf(tag)] - start[tag];
  return (1 / Real(load.driven.size())) * sum;
}

LoadingForce3 loadingForce(const World3& w, const Loading& load) {
  LoadingForce3 f;
  if (load.wall >= 0) {
    // What the wall exerts on the specimen: minus what the spheres push on it.
    const Wall3& wall = w.walls[std::size_t(load.wall)];
    f.vector = -1 * wall.load.force;
    const Real speed = length(wall.velocity);
    if (speed > 0) f.along = dot(f.vector, (1 / speed) * wall.velocity);
    return f;
  }
  // The reaction that keeps each driven sphere at its velocity: minus the
  // force the rest of the specimen puts on it.
  const ParticleStore3& P = w.particles;
  for (std::uint32_t tag : load.driven) {
    Vec3 along;
    if (!drivenDirection3(w, tag, along)) continue;
    const Vec3 reaction = -1 * P.force[P.indexOf(tag)];
    f.along += dot(reaction, along);
    f.vector += reaction;
  }
  return f;
}

TouchingContacts3 touchingContacts(const World3& w) {
  TouchingContacts3 n;
  const ParticleStore3& P = w.particles;
  for (std::size_t c = 0; c < w.contacts.size(); ++c) {
    const auto [i, j] = w.contacts.pair[c];
    const Real reach = P.radius[i] + P.radius[j];
    const Vec3 d = P.pos[j] - P.pos[i];
    if (dot(d, d) < reach * reach) ++n.spheres;
  }
  for (std::size_t c = 0; c < w.wallContacts.size(); ++c) {
    const WallCandidate3& k = w.wallContacts.candidate[c];
    WallPoint3 q;
    if (wallContactPoint3(w.walls[k.wall], k.facet, P.pos[k.sphere], q) &&
        q.distance < P.radius[k.sphere])
      ++n.walls;
  }
  return n;
}

std::vector<double> historyRow(World3& w, const Loading& load, const std::vector<Vec3>& start) {
  updateStrainEnergy(w);
  const EnergyLedger& e = w.energy;
  const LoadingForce3 f = loadingForce(w, load);
  const Vec3 d = loadingDisplacementVector(w, load, start);
  std::vector<double> row = {w.time,
                             double(w.stepCount),
                             loadingDisplacement(w, load, start),
                             f.along,
                             d.x,
                             d.y,
                             d.z,
                             f.vector.x,
                             f.vector.y,
                             f.vector.z};
  for (double v : energyValues(e)) row.push_back(v);
  row.push_back(e.strain > 0 ? e.kinetic / e.strain : 0);
  for (std::size_t k = 0; k < w.bondKindNames.size(); ++k)
    for (int s = 0; s < 3; ++s)
      row.push_back(k < w.bondCounts.byKind.size() ? double(w.bondCounts.byKind[k][s]) : 0);
  const TouchingContacts3 touching = touchingContacts(w);
  row.push_back(double(touching.spheres));
  row.push_back(double(touching.walls));
  for (const Wall3& wall : w.walls) {
    row.push_back(wall.load.force.x);
    row.push_back(wall.load.force.y);
    row.push_back(wall.load.force.z);
    row.push_back(wallDisplacement(wall));
  }
  return row;
}

}  // namespace debond
