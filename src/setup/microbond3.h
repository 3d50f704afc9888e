// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The 3D microbond test (docs/virtual-tests.md, "The microbond test in 3D"):
// from a scenario's [microbond] and [blade], the specimen region (fibre
// cylinder along x and the droplet, an ellipsoid of revolution about it,
// centred at x = 0), the groups "fibre" and "matrix", the held end of the
// fibre (-x), the frictionless symmetry walls of the quarter model, and the
// knife-edge blades (edges parallel to z at y = +-(r_f + g)) that push the
// droplet along +x.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "scenario/scenario_def.h"
#include "setup/build_world.h"
#include "specimen/packing3.h"
#include "world/world3.h"

namespace debond {

/// The names of the walls the microbond set-up adds.
inline constexpr const char* kMicrobondBlade = "blade";           ///< at +y
inline constexpr const char* kMicrobondBladeLower = "blade_low";  ///< at -y (full model)
inline constexpr const char* kMicrobondSymmetryY = "symmetry_y";  ///< the plane y = 0 (quarter)
inline constexpr const char* kMicrobondSymmetryZ = "symmetry_z";  ///< the plane z = 0 (quarter)
inline constexpr const char* kMicrobondHeldEnd = "held_end";      ///< the held fibre spheres

/// The fibre's ends along x (unit: m).
Real microbondFibreStart(const MicrobondDef& m);
Real microbondFibreEnd(const MicrobondDef& m);

/// The scenario with what [microbond] makes filled in: the specimen region,
/// the groups (fibre: the cylinder; matrix: the rest), the boundary
/// "held_end" (fibre spheres within held_length of the -x end, held in x, y
/// and z) and, for the quarter model, the frictionless symmetry planes y = 0
/// and z = 0 with a normal stiffness twice the stiffest pair spring.
ScenarioDef expandMicrobond3(const ScenarioDef& def);

/// The spheres of an expanded microbond scenario (expandMicrobond3) packed
/// with `droplet` (the [specimen] radii, porosity and seed): without
/// fibre_sphere_radius_min one packing of the whole specimen region; with
/// it, first the fibre cylinder (its quarter in the quarter model) with
/// radii uniform in [fibre_sphere_radius_min, fibre_sphere_radius_max], then
/// the rest of the region (the droplet less the cylinder) with the
/// specimen's, both at the same porosity, and the two concatenated (fibre
/// spheres first). The stats are those of the whole packing, measured over
/// the specimen region against the droplet's radii. Throws as packSpheres.
SpherePack packMicrobond3(const ScenarioDef& expanded, const SpherePackParams& droplet);

/// The blades as walls of `w` (after its first initialize): each placed at
/// -x of the droplet, `clearance` clear of the nearest sphere, moving along
/// +x; the first becomes the loading wall. Returns the problems (empty when
/// placed).
std::vector<std::string> addMicrobondBlades3(World3& w, const ScenarioDef& def, Loading& load,
                                             std::vector<std::string>& notes);

/// The quarter model's roller planes (microbond.symmetry_plane = "roller"):
/// every sphere that touches the plane y = 0 (centre y < 1.05 x its radius) gets
/// vy and the spins about x and z fixed at zero, every one that touches
/// z = 0 vz and the spins about x and y: what mirror symmetry imposes on a
/// sphere centred on the plane, so that the plane holds the normal motion
/// both ways. Returns how many spheres each plane holds (y, z); nothing
/// for the full model or "contact".
std::array<std::size_t, 2> holdSymmetryLayers(World3& w, const MicrobondDef& m);

/// The fibre-matrix bonds' areas against the interface's, pi d_f L_e (a
/// quarter of it in the quarter model): `fraction` = sum of the bonds' areas
/// / the interface's (0 when their law has no area), over `bonds` bonds.
struct InterfaceCoverage {
  std::size_t bonds = 0;
  Real fraction = 0;
};
InterfaceCoverage interfaceCoverage(const World3& w, const MicrobondDef& m);

/// microbond.interface_area = "matched": every fibre-matrix bond's
/// stiffnesses, strengths and area multiplied by 1 / fraction (so that the
/// areas cover the interface once; a softening bond's fracture energy per
/// area and its Up_max stay). Returns the coverage before; an error when the
/// interface's law has no area.
InterfaceCoverage matchInterfaceArea(World3& w, const MicrobondDef& m, std::string& error);

/// Indices in `w.walls` of the blades (one for the quarter model, two for
/// the full one), found by name.
std::vector<std::size_t> microbondBlades(const World3& w);

}  // namespace debond
