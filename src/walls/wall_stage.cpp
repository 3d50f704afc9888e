// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
#include "walls/wall_stage.h"

#include <algorithm>

#include "core/parallel.h"
#include "forces/force_target.h"
#include "laws/linear_slip.h"
#include "walls/motion.h"

namespace debond {

void rebuildWallContacts(WallContactStore& contacts, const CellGrid& grid, const ParticleStore& P,
                         std::span<const Wall> walls, std::span<const SegmentRef> segments,
                         Real thickness, Real skin) {
  WallContactStore next;
  const WallContactStore& old = contacts;
  std::size_t o = 0;
  auto key = [](std::uint32_t s, std::uint32_t p) { return (std::uint64_t(s) << 32) | p; };
  // Candidates from the cell grid the pair search just built: the particles
  // near each segment's box grown by the largest reach.
  std::vector<std::uint32_t> near;
  const Real grow = grid.maxRadius() + skin;
  for (std::uint32_t s = 0; s < segments.size(); ++s) {
    const SegmentRef& seg = segments[s];
    const Wall& wall = walls[seg.wall];
    const Vec2 a = wall.vertex(seg.first), b = wall.vertex(seg.first + 1);
    grid.particlesNear({std::min(a.x, b.x) - grow, std::min(a.y, b.y) - grow},
                       {std::max(a.x, b.x) + grow, std::max(a.y, b.y) + grow}, near);
    for (const std::uint32_t p : near) {
      Real t;
      const Vec2 c = closestOnSegment(a, b, P.pos[p], t);
      const Real reach = P.radius[p] + skin;
      if (lengthSq(P.pos[p] - c) >= reach * reach) continue;
      const auto k = key(s, p);
      while (o < old.size() && key(old.segment[o], old.particle[o]) < k) ++o;
      const bool carried = o < old.size() && key(old.segment[o], old.particle[o]) == k;
      next.segment.push_back(s);
      next.particle.push_back(p);
      next.shear.push_back(carried ? old.shear[o] : 0);
      const Real kn = contactNormalStiffness(wall.contact, P.radius[p], P.radius[p], thickness);
      next.kn.push_back(kn);
      next.ks.push_back(kn / wall.contact.stiffnessRatio);
      next.mu.push_back(wall.contact.friction);
    }
  }
  contacts = std::move(next);
}

bool wallContactPoint(std::span<const Wall> walls, std::span<const SegmentRef> segments,
                      const WallContactStore& contacts, std::span<const Vec2> pos, std::size_t c,
                      Vec2& xw) {
  const SegmentRef& seg = segments[contacts.segment[c]];
  const Wall& wall = walls[seg.wall];
  const Vec2 x = pos[contacts.particle[c]];
  Real t;
  xw = closestOnSegment(wall.vertex(seg.first), wall.vertex(seg.first + 1), x, t);
  if (t >= 1 && seg.hasNext) return false;
  if (t <= 0 && seg.hasPrev) {
    Real tPrev;
    closestOnSegment(wall.vertex(seg.first - 1), wall.vertex(seg.first), x, tPrev);
    return tPrev >= 1;
  }
  return true;
}

Real evaluateWallContacts(WallContactStore& C, ParticleStore& P, std::span<Wall> wallList,
                          std::span<const SegmentRef> segments, Real dt, ForceRecord* records,
                          bool scatter, std::vector<Real>& scratch) {
  const std::size_t walls = wallList.size();
  const std::size_t stride = 3 * walls + 1;  // per block: force x, y, moment of each wall; friction
  const std::size_t blocks = blockCount(C.size(), kStageBlock);
  scratch.assign(stride * std::max<std::size_t>(blocks, 1), 0);
  Real* partial = scratch.data();
  parallelForBlocks(
      C.size(), kStageBlock, [&](std::size_t begin, std::size_t end, std::size_t blk) {
        Real* sums = partial + stride * blk;
        for (std::size_t c = begin; c < end; ++c) {
          const std::size_t k = segments[C.segment[c]].wall;
          const Wall& wall = wallList[k];
          const std::uint32_t p = C.particle[c];
          Vec2 xw;
          if (!wallContactPoint(wallList, segments, C, P.pos, c, xw)) {
            C.shear[c] = 0;
            if (!scatter) records[c] = {};
            continue;
          }
          const ContactFrame f =
              makeWallFrame(xw, wall.velocity, P.pos[p], P.radius[p], P.vel[p], P.spin[p], dt);
          const LinearSlipResult r = linearSlip(C.kn[c], C.ks[c], C.mu[c], f, C.shear[c]);
          sums[3 * walls] += r.frictionWork;
          const Vec2 fj = forceOnJ(f, r.force);
          const Spin mj = momentOnJ(f, r.force);
          if (scatter) {
            P.force[p] += fj;
            P.moment[p] += mj;
          } else {
            records[c] = {fj, 0, mj};
          }
          sums[3 * k] -= fj.x;
          sums[3 * k + 1] -= fj.y;
          sums[3 * k + 2] += cross(xw - (wall.reference + wall.displacement), -fj);
        }
      });
  Real friction = 0;
  for (std::size_t k = 0; k < walls; ++k) {
    wallList[k].force = {};
    wallList[k].moment = 0;
  }
  for (std::size_t blk = 0; blk < blocks; ++blk) {
    const Real* sums = partial + stride * blk;
    for (std::size_t k = 0; k < walls; ++k) {
      wallList[k].force += Vec2{sums[3 * k], sums[3 * k + 1]};
      wallList[k].moment += sums[3 * k + 2];
    }
    friction += sums[3 * walls];
  }
  return friction;
}

Vec2 wallMove(const Wall& wall, Real t, Real dt) {
  if (!wall.servo.enabled) return tableDisplacement(wall.velocityTable, t, t + dt);
  const WallServo& s = wall.servo;
  const Real pressing = -dot(wall.force, s.direction);  // what the wall exerts along its direction
  const Real speed = std::clamp(s.gain * (s.target - pressing), -s.maxSpeed, s.maxSpeed);
  return (speed * dt) * s.direction;
}

}  // namespace debond
