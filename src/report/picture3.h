// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Pictures of the sphere world (World3), drawn through the 2D picture writer
// (io/picture.h) with the colours of the disc pictures: spheres by group,
// yielded bonds black dots, broken bonds red dots at their contact points.
// Two views through one plane (origin o, unit normal n, in-plane "up"):
//   - a section: each sphere the plane cuts is the disc of radius
//     sqrt(R^2 - d^2) at its centre's projection, d = (x - o) . n its centre's
//     signed distance from the plane; the dots are the yielded and broken
//     bonds whose contact point lies within half a mean sphere diameter of
//     the plane, projected onto it;
//   - a projection: every sphere as a disc of radius R, drawn far to near
//     (painter's order: increasing d; the viewer is on the +n side), and the
//     dots of every yielded and broken bond.
// The geometry is computed apart from the drawing (sectionGeometry,
// projectionGeometry), so that it can be checked without reading pixels.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/vec3.h"
#include "io/picture.h"
#include "laws/bond_common.h"
#include "world/world3.h"

namespace debond {

/// The plane a sphere picture is seen through. The picture's axes are
/// e_y = the part of `up` normal to n, normalised, and e_x = e_y x n, so that
/// (e_x, e_y, n) is right-handed: x to the right, y up, n towards the
/// viewer. The default is the plane z = 0 seen from +z, x right, y up.
struct SectionView3 {
  Vec3 origin{};           ///< a point of the plane (unit: m); it maps to (0, 0)
  Vec3 normal{0, 0, 1};    ///< normal of the plane, non-zero (normalised here)
  Vec3 up{0, 1, 0};        ///< the picture's up direction, not parallel to `normal`
  bool damageDots = true;  ///< draw the yielded (black) and broken (red) bonds
};

/// Which picture writeWorldPicture3 draws.
enum class Picture3Mode { Section, Projection };

/// The orthonormal frame of a SectionView3.
struct PlaneFrame3 {
  Vec3 origin{};
  Vec3 ex{1, 0, 0};  ///< picture x (unit vector)
  Vec3 ey{0, 1, 0};  ///< picture y (unit vector)
  Vec3 n{0, 0, 1};   ///< unit normal, towards the viewer

  /// Coordinates of x in the plane (unit: m).
  Vec2 project(Vec3 x) const { return {dot(x - origin, ex), dot(x - origin, ey)}; }
  /// Signed distance of x from the plane, > 0 on the viewer's side (unit: m).
  Real depth(Vec3 x) const { return dot(x - origin, n); }
};

/// The frame of `view`. Throws std::invalid_argument when the normal is zero
/// or not finite, or `up` is (nearly) parallel to it.
PlaneFrame3 planeFrame(const SectionView3& view);

/// A sphere as drawn: a disc in the plane's coordinates.
struct ViewDisc3 {
  std::uint32_t particle = 0;  ///< index into World3::particles
  Vec2 centre{};               ///< projection of the sphere's centre (unit: m)
  Real radius = 0;             ///< disc radius (unit: m)
  Real depth = 0;              ///< signed distance of the centre from the plane (unit: m)
  std::int32_t group = 0;
};

/// A yielded or broken bond as drawn: a dot at its contact point.
struct ViewDot3 {
  Vec2 at{};       ///< projection of the contact point (unit: m)
  Real depth = 0;  ///< signed distance of the contact point from the plane (unit: m)
  BondStatus status = BondStatus::Yielded;
  std::uint32_t i = 0, j = 0;  ///< particle indices of the bond's ends
};

/// What a picture shows: discs in drawing order (later ones over earlier
/// ones) and dots.
struct ViewGeometry3 {
  std::vector<ViewDisc3> discs;
  std::vector<ViewDot3> dots;
};

/// Mean sphere diameter 2 R over all spheres (unit: m); 0 for none.
Real meanSphereDiameter(const World3& w);

/// The contact point of spheres i and j: x_i + (R_i - Un/2) n, as the 3D
/// contact frame defines it (contact_frame3.h).
Vec3 bondContactPoint(const ParticleStore3& P, std::uint32_t i, std::uint32_t j);

/// Section: the spheres with |d| < R, in particle order, each a disc of radius
/// sqrt(R^2 - d^2); with view.damageDots, the yielded and broken bonds whose
/// contact point has |d| <= meanSphereDiameter(w) / 2, in bond-store order.
ViewGeometry3 sectionGeometry(const World3& w, const SectionView3& view);

/// Projection: every sphere, a disc of radius R, sorted by increasing depth
/// (far first; ties and non-finite depths keep particle order, NaN first);
/// with view.damageDots, every yielded and broken bond.
ViewGeometry3 projectionGeometry(const World3& w, const SectionView3& view);

/// Picture of the sphere world seen through `view`, as PNG (`pngPath`) and,
/// when `svgPath` is not empty, SVG. Both are written atomically, replacing
/// an existing file the way writeWorldPicture does. `box` is a window in the
/// plane's coordinates (unit: m); without it, everything drawn plus a margin.
/// Colours by group name as writeWorldPicture (fibre green, matrix blue).
/// A projection outlines each disc so that the spheres stay apart. Throws
/// std::invalid_argument on a bad view or box, std::runtime_error on I/O.
void writeWorldPicture3(const World3& w, const std::filesystem::path& pngPath,
                        const std::filesystem::path& svgPath, const std::string& title,
                        const SectionView3& view = {}, Picture3Mode mode = Picture3Mode::Section,
                        std::optional<PictureBox> box = {});

}  // namespace debond
