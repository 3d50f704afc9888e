// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// ScenarioDef: a scenario file after parsing, includes and overrides, as
// plain data in SI units. The parser (scenario/parse.h) fills and validates
// it; the run layer (app/) turns it into a World. No physics here, and no
// TOML types leak out of the parser.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/vec2.h"
#include "core/vec3.h"
#include "laws/law_table.h"
#include "walls/motion.h"

namespace debond {

/// Where a table or key of the scenario was written, so that what set-up
/// finds wrong (a group region that holds no particles) names its file, line
/// and key. Not part of the scenario's meaning: any two compare equal, so
/// that a scenario and its formatted text are still the same ScenarioDef.
struct SourcePos {
  std::string file;  ///< empty when the def was not read from a file
  int line = 0, column = 0;
  std::string key;  ///< key path, e.g. "group[1].region"

  friend bool operator==(const SourcePos&, const SourcePos&) { return true; }
};

/// A region in a scenario: a primitive or a boolean combination.
struct RegionDef {
  enum class Shape { Rectangle, Ellipse, HalfEllipse, Union, Difference };
  Shape shape = Shape::Rectangle;
  Vec2 min, max;                 ///< rectangle corners (unit: m)
  Vec2 center;                   ///< ellipse centre (unit: m)
  Vec2 semiAxes;                 ///< ellipse semi-axes a (x), b (y) (unit: m)
  bool upperHalf = true;         ///< half-ellipse: keep y >= center.y (else y <= center.y)
  std::vector<RegionDef> parts;  ///< union: all parts; difference: parts[0] minus the rest

  friend bool operator==(const RegionDef&, const RegionDef&) = default;
};

/// A contact-and-mass material.
/// A region of a 3D scenario (world.dimension = 3): the shapes of the
/// specimen library's Region3 (specimen/region3.h).
struct Region3Def {
  enum class Shape { Box, Cylinder, Ellipsoid, HalfSpace, Intersection, Union, Difference };
  Shape shape = Shape::Box;
  Vec3 min, max;                  ///< box corners (unit: m)
  Vec3 start, end;                ///< cylinder: the axis from start to end (unit: m)
  Real radius = 0;                ///< cylinder radius (unit: m)
  Vec3 center;                    ///< ellipsoid centre (unit: m)
  Vec3 semiAxes;                  ///< ellipsoid semi-axes along x, y, z (unit: m)
  Vec3 point;                     ///< half-space: a point of its plane (unit: m)
  Vec3 normal;                    ///< half-space: unit normal pointing out of the kept side
  std::vector<Region3Def> parts;  ///< intersection, union: all; difference: parts[0] minus rest

  friend bool operator==(const Region3Def&, const Region3Def&) = default;
};

/// A wall of a 3D scenario: a plane, a rectangle, or convex polygons.
struct Wall3Def {
  enum class Kind { Plane, Rectangle, Polygons };
  Kind kind = Kind::Plane;
  std::string name;
  Vec3 point;                             ///< plane: a point (unit: m); rectangle: its centre
  Vec3 normal;                            ///< outward unit normal (the side spheres are on)
  Vec3 halfA, halfB;                      ///< rectangle: half-edge vectors in its plane (unit: m)
  std::vector<std::vector<Vec3>> facets;  ///< polygons: each convex, wound CCW seen from outside
  Vec3 velocity;                          ///< (unit: m/s)
  Real stiffness = 0;  ///< Kn (unit: N/m); 0 = stiffnessFactor x stiffest contact
  Real stiffnessFactor = 10;
  Real stiffnessRatio = 1;
  Real friction = 0.2;
  SourcePos at;  ///< its [[wall]] entry

  friend bool operator==(const Wall3Def&, const Wall3Def&) = default;
};

struct MaterialDef {
  std::string name;
  /// Density of the discs (unit: kg/m^3). A packed assembly of porosity n is
  /// lighter: its bulk density is density (1 - n).
  Real density = 2500;
  /// Bulk density of the packed assembly (unit: kg/m^3); > 0 replaces
  /// `density`: each group's discs then get bulkDensity / (1 - n_group), n_group
  /// the group's porosity measured after packing. 0 = not given.
  Real bulkDensity = 0;
  Real contactModulus = 0;    ///< Ec of the linear contact (unit: Pa); or contactStiffness
  Real contactStiffness = 0;  ///< Kn (unit: N/m)
  Real stiffnessRatio = 1;    ///< Kn / Ks
  Real friction = 0.5;        ///< mu
  /// Linear thermal expansion coefficient alpha (unit: 1/K): the [thermal]
  /// stage changes each particle's radius by alpha R dT. 0 = none.
  Real thermalExpansion = 0;

  friend bool operator==(const MaterialDef&, const MaterialDef&) = default;
};

struct GroupDef {
  std::string name;
  std::string material;                 ///< a MaterialDef name
  std::optional<RegionDef> region;      ///< particles whose centre lies here; none = the rest
  std::optional<Region3Def> region3{};  ///< the same in 3D
  SourcePos at{}, regionAt{};           ///< the [[group]] entry; its region (the entry when none)

  friend bool operator==(const GroupDef&, const GroupDef&) = default;
};

struct SpecimenDef {
  /// 2D: Random, Hexagonal, Square, File, Csv, Lammps; 3D: Random, SimpleCubic, Fcc, Hcp, File.
  enum class Kind { Random, Hexagonal, Square, File, Csv, Lammps, SimpleCubic, Fcc, Hcp };
  Kind kind = Kind::Random;
  RegionDef region;
  Region3Def region3;       ///< the body packed with spheres (3D)
  Real radiusMin = 1e-6;    ///< (unit: m)
  Real radiusMax = 1.5e-6;  ///< (unit: m)
  Real porosity = 0.16;     ///< target 2D porosity
  std::uint64_t seed = 1;
  Real radius = 0;                     ///< lattice radius (unit: m)
  std::string file;                    ///< saved specimen (kind File)
  std::string particles;               ///< particle list (kind Csv), absolute path
  std::string bonds;                   ///< bond list (kind Csv); empty = bonds by the gap tolerance
  std::string data;                    ///< LAMMPS data file (kind Lammps), absolute path
  std::vector<std::string> atomTypes;  ///< group of LAMMPS atom type k + 1 (no type labels)
  std::vector<std::string> bondTypes;  ///< bond kind of LAMMPS bond type k + 1
  /// Kinds Csv and Lammps: the largest overlap accepted between two listed
  /// particles, as a fraction of the smaller radius.
  Real maxOverlap = 0.01;
  /// Kinds File, Csv and Lammps: re-order the particles along a Hilbert
  /// curve at set-up: when their order is scattered in space (Auto), always,
  /// or never.
  enum class Reorder { Auto, Always, Never };
  Reorder reorder = Reorder::Auto;
  SourcePos at, regionAt, fileAt;  ///< [specimen], its region, its file
  SourcePos particlesAt, bondsAt;  ///< its particle and bond lists
  SourcePos dataAt;                ///< its LAMMPS data file

  friend bool operator==(const SpecimenDef&, const SpecimenDef&) = default;
};

/// One bond rule: which groups, which model, its parameters (SI units): the
/// law's own Params, whose keys the law declares (laws/param_keys.h).
struct BondDef {
  std::string groupA, groupB;  ///< group names ("*" = any)
  std::string kind;            ///< label for counts and pictures (e.g. "interface")
  /// The model's name, a kName of laws/law_table.h; read from the scenario it
  /// is the name of the law `params` holds (set-up refuses a mismatch).
  std::string model;
  BondParams params;  ///< the law's parameters
  /// Bond only the pairs whose contact point lies inside (e.g. the DCB's
  /// initial crack leaves part of the interface unbonded); none = anywhere.
  std::optional<RegionDef> region;
  std::optional<Region3Def> region3;  ///< the same in 3D
  SourcePos at;                       ///< the [[bonds.rule]] entry

  friend bool operator==(const BondDef&, const BondDef&) = default;
};

/// Particles chosen by group and/or region.
struct SelectionDef {
  std::vector<std::string> groups;      ///< empty = all groups
  std::optional<RegionDef> region;      ///< centre inside; none = anywhere
  std::optional<Region3Def> region3{};  ///< the same in 3D

  friend bool operator==(const SelectionDef&, const SelectionDef&) = default;
};

/// Fixity or prescribed velocity on a selection.
struct BoundaryDef {
  std::string name;
  SelectionDef select;
  bool fixVx = false, fixVy = false, fixSpin = false;  ///< fixSpin: the spin about z
  bool fixVz = false, fixWx = false, fixWy = false;    ///< 3D only
  Vec2 velocity;                             ///< prescribed value of fixed components (unit: m/s)
  Real spin = 0;                             ///< (unit: rad/s)
  Vec3 velocity3;                            ///< 3D: prescribed velocity (unit: m/s)
  Vec3 spin3;                                ///< 3D: prescribed spin (unit: rad/s)
  std::vector<VelocityPoint> velocityTable;  ///< non-empty: velocity in time instead of `velocity`
  Real rampTime = 0;  ///< > 0: `velocity` reached linearly from 0 over this (unit: s)
  SourcePos at;       ///< its `select`

  friend bool operator==(const BoundaryDef&, const BoundaryDef&) = default;
};

/// A servo-controlled wall: speed gain x (target - force) along `direction`.
struct ServoDef {
  bool enabled = false;
  Vec2 direction;     ///< the wall presses harder moving along this (normalised)
  Real force = 0;     ///< target force (unit: N); or
  Real stress = 0;    ///< target stress over the wall's length x thickness (unit: Pa)
  Real gain = 0;      ///< (unit: m/(N s))
  Real maxSpeed = 0;  ///< (unit: m/s)

  friend bool operator==(const ServoDef&, const ServoDef&) = default;
};

struct WallDef {
  std::string name;
  std::vector<Vec2> points;  ///< polyline (unit: m)
  Vec2 velocity;             ///< (unit: m/s)
  Real stiffness = 0;        ///< Kn (unit: N/m); 0 = stiffnessFactor x stiffest contact
  Real stiffnessFactor = 10;
  Real stiffnessRatio = 1;
  Real friction = 0.2;
  std::vector<VelocityPoint> velocityTable;  ///< non-empty: velocity in time instead of `velocity`
  Real rampTime = 0;  ///< > 0: `velocity` reached linearly from 0 over this (unit: s)
  ServoDef servo;

  friend bool operator==(const WallDef&, const WallDef&) = default;
};

/// The microbond vise blade (docs/virtual-tests.md section 6), turned into a wall.
struct BladeDef {
  bool enabled = false;
  std::string style = "vertical";    ///< "vertical" (face leans away) or "inclined" (leans over)
  Real faceAngle = 7 * kPi / 180;    ///< phi (unit: rad)
  Real wedgeAngle = 30 * kPi / 180;  ///< angle between face and back (unit: rad)
  Real tipGap = 2.5e-6;              ///< tip height above the fibre surface (unit: m)
  Real height = 0;            ///< face length above the tip; 0 = to the droplet top (unit: m)
  Real clearance = 0.5e-6;    ///< start clear of the droplet by this (unit: m)
  Real velocity = 0.1;        ///< along +x (unit: m/s)
  Real travel = 50e-6;        ///< (unit: m)
  Real stiffnessFactor = 10;  ///< x the stiffest particle contact
  Real friction = 0.2;
  SourcePos at;  ///< [blade]

  friend bool operator==(const BladeDef&, const BladeDef&) = default;
};

/// The 3D microbond specimen ([microbond], type = "microbond", world.dimension
/// = 3; docs/virtual-tests.md section 6): fibre along x, the droplet an
/// ellipsoid of revolution about it centred at x = 0, the held end at -x.
struct MicrobondDef {
  bool enabled = false;
  Real fibreRadius = 14.17e-6;     ///< r_f (unit: m)
  Real embeddedLength = 366.7e-6;  ///< L_e, the droplet's length along x (unit: m)
  Real dropletHeight = 143.3e-6;   ///< b, the droplet's semi-axis from the fibre axis (unit: m)
  Real overhangLoaded = 150e-6;    ///< fibre beyond the droplet on the held (-x) side (unit: m)
  Real overhangFree = 50e-6;       ///< fibre beyond the droplet on the free (+x) side (unit: m)
  std::string fibreMaterial = "glass";
  std::string matrixMaterial = "epoxy";
  std::string symmetry = "quarter";  ///< "quarter" (y >= 0, z >= 0) or "full"
  Real heldLength = 8e-6;            ///< fibre spheres this far from the -x end are held (unit: m)
  /// The fibre's own sphere radii (unit: m): > 0, the fibre cylinder is
  /// packed on its own with radii uniform in [min, max] and the droplet
  /// around it with the specimen's; 0, one packing of the specimen's radii.
  Real fibreSphereRadiusMin = 0, fibreSphereRadiusMax = 0;
  /// Fibre-matrix pairs closer than this get their bond (unit: m); 0 = bonds.gap_tolerance.
  Real interfaceGapTolerance = 0;
  Real pressureSampleFraction = 0.5;  ///< middle fraction of L_e where p_residual is measured
  /// The bulk elastic constants of the shear-lag reference curve (unit: Pa).
  Real fibreModulus = 60e9, matrixModulus = 2.8e9, matrixPoisson = 0.35;
  /// false: the fibre-fibre bonds keep their stiffness but never break (the
  /// test measures the interface; the fibre's stress at F_max is reported).
  bool fibreBreaks = false;
  /// Quarter model: "roller" holds the spheres that touch a symmetry plane
  /// normal to it (their normal velocity and in-plane spins fixed at zero),
  /// so that the plane carries tension as the mirrored part would;
  /// "contact" leaves the frictionless walls alone (compression only).
  std::string symmetryPlane = "roller";
  /// "bonds": each interface bond has the area its law derives (pi R_m^2 of
  /// a softening bond), so the bonds cover only part of the interface;
  /// "matched": the interface bonds' stiffnesses, strengths and areas are
  /// scaled by one factor so that their areas add up to the interface's,
  /// pi d_f L_e (a quarter of it in the quarter model).
  std::string interfaceArea = "bonds";
  SourcePos at;  ///< [microbond]

  /// Whole-specimen forces over the modelled part's: 4 (quarter) or 1 (full).
  Real forceFactor() const { return symmetry == "quarter" ? 4 : 1; }
  friend bool operator==(const MicrobondDef&, const MicrobondDef&) = default;
};

/// Which wall or boundary the run measures as its loading ([loading]).
struct LoadingDef {
  /// "" = the blade if any, else every driven boundary; "blade", "wall:<name>"
  /// or "boundary:<name>".
  std::string source;

  friend bool operator==(const LoadingDef&, const LoadingDef&) = default;
};

struct StopDef {
  Real time = 0;               ///< simulated time (unit: s); 0 = none
  std::int64_t steps = 0;      ///< 0 = none
  Real displacement = 0;       ///< loading displacement (unit: m); 0 = none
  Real forceDropFraction = 0;  ///< stop when the force falls below this x its peak (after peak)

  friend bool operator==(const StopDef&, const StopDef&) = default;
};

/// The thermal residual-stress stage before loading ([thermal],
/// docs/models.md "Thermal stage"): deltaT in `increments` equal steps, each
/// followed by `relaxSteps` damped steps with walls and prescribed
/// velocities at rest.
struct ThermalDef {
  bool enabled = false;            ///< the section is present
  Real deltaT = 0;                 ///< temperature change (unit: K); < 0 cools
  std::int64_t increments = 10;    ///< equal temperature steps
  std::int64_t relaxSteps = 1000;  ///< damped steps after each increment
  /// > 0: a relaxation ends early once the kinetic energy is below this
  /// fraction of the strain energy (checked every 100 steps); 0 = never early.
  Real kineticRatio = 0;
  SourcePos at;  ///< [thermal]

  friend bool operator==(const ThermalDef&, const ThermalDef&) = default;
};

struct OutputDef {
  std::int64_t recordEvery = 0;      ///< history rows every N steps; 0 = ~1000 rows
  std::int64_t vtuEvery = 0;         ///< VTU frames every N steps; 0 = none
  std::int64_t checkpointEvery = 0;  ///< steps; 0 = every checkpointMinutes
  Real checkpointMinutes = 5;
  std::vector<Real> pictureAt;  ///< loading displacements for pictures (unit: m)
  bool contactNetwork = true;   ///< close-up of the contact network near the blade

  friend bool operator==(const OutputDef&, const OutputDef&) = default;
};

struct ScenarioDef {
  std::string name;              ///< run folder name
  std::string file;              ///< path of the top scenario file
  std::string type = "generic";  ///< "generic", "tension", "microbond", "dcb"
  /// 2 (discs, the default) or 3 (spheres): world.dimension.
  int dimension = 2;
  // World settings.
  Real thickness = 1;
  Vec2 gravity;
  Vec3 gravity3;  ///< 3D
  Real localDamping = 0.7;
  Real viscousDamping = 0;
  Real timeStepSafety = 0.5;
  Real fixedTimeStep = 0;
  Real densityScale = 1;
  std::int64_t sortInterval = 0;  ///< Hilbert re-sort every N neighbour rebuilds; 0 = never
  std::vector<MaterialDef> materials;
  std::vector<GroupDef> groups;
  SpecimenDef specimen;
  Real bondGapTolerance = 0.1e-6;  ///< (unit: m)
  std::vector<BondDef> bonds;
  std::vector<BoundaryDef> boundaries;
  std::vector<WallDef> walls;
  std::vector<Wall3Def> walls3;  ///< 3D
  BladeDef blade;
  MicrobondDef microbond;  ///< 3D
  LoadingDef loading;
  StopDef stop;
  ThermalDef thermal;
  OutputDef output;

  friend bool operator==(const ScenarioDef&, const ScenarioDef&) = default;
};

}  // namespace debond
