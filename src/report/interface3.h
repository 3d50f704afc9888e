// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The fibre-matrix interface of a sphere world (World3) whose fibre is a
// cylinder about the x axis, as the 3D microbond test reports it
// (docs/interface-outputs.md): every bond between the fibre group and the
// matrix group with its place on the fibre surface, its area, its state and
// its tractions; the debonded area fraction; the interface shear stress
// tau(x) binned along the embedded length; the Cox / Greszczuk shear-lag
// curve it is checked against in the elastic stage; and the unrolled picture
// of the interface (x against the angle around the fibre, one dot per bond,
// coloured by state).
//
// Conventions (the fibre axis is the line y = y0, z = z0 along x):
//   - theta = atan2(z - z0, y - y0) of the bond's contact point, in degrees,
//     in (-180, 180]: 0 on +y, 90 on +z (a quarter model y >= 0, z >= 0
//     covers [0, 90]);
//   - e_r = (0, cos theta, sin theta), the outward radial direction;
//   - the traction is the force the matrix sphere's bond exerts on the fibre
//     sphere, divided by the bond's area: its whole force (normal and shear
//     parts: a bond between two spheres is inclined to the radius, so its
//     normal force carries axial load too), resolved on e_x and e_r;
//   - axial shear traction tau = F_fibre . e_x / A (unit: Pa): > 0 when the
//     matrix pushes the fibre towards +x, i.e. when the interface resists the
//     fibre being pulled towards -x out of the droplet (the microbond test,
//     whose blades push the droplet towards +x);
//   - radial normal traction sigma_r = F_fibre . e_r / A (unit: Pa): > 0 in
//     tension (the matrix pulls the fibre surface outwards), < 0 under a
//     radial pressure p = -sigma_r.
#pragma once

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

#include "bonds/bond_area3.h"
#include "core/vec3.h"
#include "laws/bond_common.h"
#include "laws/law_table.h"
#include "world/world3.h"

namespace debond {

/// Where the fibre axis lies: the line (y, z) = (y0, z0) along x.
struct FibreAxis {
  Real y0 = 0;  ///< (unit: m)
  Real z0 = 0;  ///< (unit: m)
};

/// One fibre-matrix bond.
struct InterfaceBond {
  Vec3 point;         ///< contact point (unit: m), picture3.h's bondContactPoint
  Real x = 0;         ///< axial position of the contact point (unit: m)
  Real thetaDeg = 0;  ///< angle around the axis, atan2(z - z0, y - y0) (unit: degree)
  Real area = 0;      ///< bond area (unit: m^2), see bondArea3
  BondStatus status = BondStatus::Intact;  ///< Intact, Yielded (softening started) or Broken
  Vec3 forceOnFibre;        ///< the bond's force on the fibre sphere (unit: N); zero once broken
  Real axialForce = 0;      ///< forceOnFibre . e_x (unit: N)
  Real shearTraction = 0;   ///< tau = axialForce / area (unit: Pa), > 0 resists a pull to -x
  Real normalTraction = 0;  ///< sigma_r = forceOnFibre . e_r / area (unit: Pa), > 0 tension
  std::uint32_t fibreTag = 0, matrixTag = 0;  ///< the two spheres' stable tags
};

/// Every bond between group `fibreGroup` and group `matrixGroup` (either end
/// first), in bond-store order (the stores in BondModels3 order). Bonds of
/// any kind label count: the groups decide.
std::vector<InterfaceBond> interfaceBonds(const World3& w, std::int32_t fibreGroup,
                                          std::int32_t matrixGroup, FibreAxis axis = {});

/// The same by group names; throws std::invalid_argument naming a group the
/// world does not have.
std::vector<InterfaceBond> interfaceBonds(const World3& w, const std::string& fibreGroup = "fibre",
                                          const std::string& matrixGroup = "matrix",
                                          FibreAxis axis = {});

/// Area-weighted debonded fraction: broken bond area / all interface bond
/// area, in [0, 1]; 0 when there are no interface bonds.
Real debondedFraction(const std::vector<InterfaceBond>& bonds);

/// The interface shear stress along the embedded length, in equal bins.
struct ShearProfileOptions {
  Real xEntry = 0;          ///< x where the loaded fibre enters the matrix (unit: m)
  Real embeddedLength = 0;  ///< L_e (unit: m), > 0; bins cover [xEntry, xEntry + L_e]
  int bins = 20;            ///< N, >= 1
  Real fibreRadius = 0;     ///< r_f (unit: m), > 0
  /// The angle around the fibre the model covers (unit: rad), in (0, 2 pi]:
  /// 2 pi for a full model, pi / 2 for a quarter model.
  Real angularCoverage = 2 * kPi;
};

struct ShearProfileBin {
  Real xFrom = 0, xTo = 0;  ///< bin edges, measured from xEntry (unit: m)
  Real tau = 0;             ///< sum of axialForce / (r_f coverage (xTo - xFrom)) (unit: Pa)
  Real bondArea = 0;        ///< area of the intact and yielding bonds in the bin (unit: m^2)
  std::uint32_t bonds = 0;  ///< intact and yielding bonds in the bin
};

/// tau(x): in bin k, the sum of the axial forces of the intact and yielding
/// bonds whose contact point lies in it, over the bin's interface area
/// r_f * angularCoverage * dx. Broken bonds and contact points outside the
/// embedded length are left out. Throws std::invalid_argument on bad options.
std::vector<ShearProfileBin> shearProfile(const std::vector<InterfaceBond>& bonds,
                                          const ShearProfileOptions& options);

/// The profile as CSV through the project's CSV writer: columns
/// x_um (bin centre from the entry), tau_MPa, bonds. Throws std::runtime_error on I/O.
void writeShearProfileCsv(const std::filesystem::path& path,
                          const std::vector<ShearProfileBin>& profile);

/// The Cox / Greszczuk shear-lag model of a fibre of radius r_f embedded
/// over L_e in a coaxial matrix cylinder of outer radius R_m and section A_m,
/// loaded at x = 0 (docs/interface-outputs.md):
///   tau(x) = F beta cosh(beta (L_e - x)) / (2 pi r_f sinh(beta L_e)),
///   beta^2 = 2 G_m / (E_f r_f^2 ln(R_m / r_f)) (1 + E_f A_f / (E_m A_m)),  A_f = pi r_f^2.
struct ShearLagModel {
  Real fibreModulus = 0;        ///< E_f (unit: Pa)
  Real fibreRadius = 0;         ///< r_f (unit: m)
  Real matrixModulus = 0;       ///< E_m (unit: Pa)
  Real matrixShearModulus = 0;  ///< G_m (unit: Pa)
  Real matrixRadius = 0;        ///< R_m (unit: m), > r_f
  Real matrixArea = 0;          ///< A_m (unit: m^2)
  Real embeddedLength = 0;      ///< L_e (unit: m)
};

/// beta (unit: 1/m). Throws std::invalid_argument on a non-positive input or R_m <= r_f.
Real shearLagBeta(const ShearLagModel& m);

/// tau(x) (unit: Pa) for the load F (unit: N) at x (unit: m, from the loaded
/// end), in a form that neither overflows at large beta L_e nor loses digits
/// as beta L_e -> 0 (beta = 0 gives the uniform F / (2 pi r_f L_e)).
Real shearLagTau(Real force, Real beta, Real fibreRadius, Real embeddedLength, Real x);

/// The mean of tau over [x0, x1] (unit: Pa), in closed form (what a bin of a
/// measured profile compares with).
Real shearLagMeanTau(Real force, Real beta, Real fibreRadius, Real embeddedLength, Real x0,
                     Real x1);

/// The coaxial cylinder that stands for an ellipsoidal droplet (semi-axes
/// L_e / 2 along the fibre and b from the axis): the cylinder of length L_e
/// with the droplet's matrix volume, R_m = b sqrt(2/3) (the ellipsoid's
/// volume 4/3 pi (L_e/2) b^2 over L_e is 2/3 pi b^2), A_m = pi (R_m^2 - r_f^2).
/// DESIGN.md gives the reason for this choice.
struct EquivalentCylinder {
  Real radius = 0;  ///< R_m (unit: m)
  Real area = 0;    ///< A_m (unit: m^2)
};
EquivalentCylinder ellipsoidEquivalentCylinder(Real semiAxisB, Real fibreRadius);

/// How a measured profile's shape departs from the shear-lag curve.
struct ShapeComparison {
  Real maxRelativeDeviation = 0;  ///< max |m_k / mean(m) - c_k / mean(c)| / (c_k / mean(c))
  Real atX = 0;                   ///< centre of the worst bin, from the entry (unit: m)
  int binsCompared = 0;
};

/// Compares the bins whose centres lie in the middle 80 % of the embedded
/// length ([0.1 L_e, 0.9 L_e] from the entry) with the curve's mean over each
/// bin, both normalised by their mean over those bins. The load F cancels.
/// Throws std::invalid_argument when no bin is compared or a mean is not positive.
ShapeComparison compareWithShearLag(const std::vector<ShearProfileBin>& profile, Real beta,
                                    Real embeddedLength);

/// The unrolled interface: x (um, horizontal) against theta (degrees,
/// vertical), one dot per bond, coloured by state (intact blue, yielding
/// black, broken red) with a legend, a title and axis labels.
struct InterfacePictureOptions {
  int widthPx = 1200;        ///< >= 200
  int heightPx = 600;        ///< >= 150
  double dotRadiusPx = 2.5;  ///< > 0
  Real thetaMinDeg = -180;   ///< vertical range (unit: degree)
  Real thetaMaxDeg = 180;
  /// Horizontal range (unit: m); xMin == xMax: the bonds' range plus a margin.
  Real xMin = 0, xMax = 0;
};

/// Writes the picture as PNG (`pngPath`) and, when `svgPath` is not empty,
/// SVG. Each file is written completely before it appears and is never
/// written over: when either already exists, nothing is written and
/// std::runtime_error names it. Throws std::invalid_argument on bad options,
/// std::runtime_error on a Cairo or I/O failure.
void writeInterfacePicture(const std::vector<InterfaceBond>& bonds,
                           const std::filesystem::path& pngPath,
                           const std::filesystem::path& svgPath, const std::string& title,
                           const InterfacePictureOptions& options = {});

}  // namespace debond
