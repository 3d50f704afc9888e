// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The stages of the disc-wall contacts: the rebuild of the candidates near
// each segment (keeping the shear history), the contact law in a step with
// the force and moment on every wall, and a wall's own move.
#pragma once

#include <span>
#include <vector>

#include "collide/cell_grid.h"
#include "particles/force_record.h"
#include "particles/particle_store.h"
#include "walls/wall.h"
#include "walls/wall_contact_store.h"

namespace debond {

/// Rebuild the candidates from the cell grid the disc-disc rebuild just
/// filled: the particles within `skin` of each segment.
void rebuildWallContacts(WallContactStore& contacts, const CellGrid& grid, const ParticleStore& P,
                         std::span<const Wall> walls, std::span<const SegmentRef> segments,
                         Real thickness, Real skin);

/// The contact point xw on the wall of wall contact c; false when another
/// segment of the same polyline is the one the disc touches (a disc near a
/// shared vertex is pushed once).
bool wallContactPoint(std::span<const Wall> walls, std::span<const SegmentRef> segments,
                      const WallContactStore& contacts, std::span<const Vec2> pos, std::size_t c,
                      Vec2& xw);

/// The wall contacts of one step: onto the particles (`scatter`) or into
/// `records` (one per contact); sets each wall's force and moment and
/// returns the friction work (unit: J). In parallel over fixed blocks of
/// contacts like the other force stages; each block sums the forces on
/// every wall, and the blocks' sums are added in block order.
Real evaluateWallContacts(WallContactStore& contacts, ParticleStore& P, std::span<Wall> walls,
                          std::span<const SegmentRef> segments, Real dt, ForceRecord* records,
                          bool scatter, std::vector<Real>& scratch);

/// A table-driven or servo wall's move over the step [t, t + dt] (unit: m).
Vec2 wallMove(const Wall& wall, Real t, Real dt);

}  // namespace debond
