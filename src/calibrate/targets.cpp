// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Targets file -> CalibrationTargets (targets.h), and the scenario of one
// virtual tension test. Every key and its unit are documented in
// docs/calibration.md; a key of the other bond model is an error that says
// which model it belongs to.
#include "calibrate/targets.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "scenario/reader.h"

namespace debond {

namespace {

constexpr std::string_view kParallel = "parallel_bond";
constexpr std::string_view kSoftening = "softening_bond";

void readMaterial(TableReader& top, CalibrationTargets& t) {
  const toml::table* tab = top.subtable("material", Need::Required);
  if (!tab) return;
  TableReader r(top.sink(), *tab, "material");
  r.text("name", t.name, Need::Required);
  r.choice("model", t.model,
           {{std::string(kParallel), std::string(kParallel)},
            {std::string(kSoftening), std::string(kSoftening)}},
           Need::Required);
  t.group = t.model == kSoftening ? "matrix" : "fibre";
  r.text("group", t.group);
  t.kind = t.group;
  r.text("kind", t.kind);
  r.real("density", t.density, quantity::kDensity, Bounds::positive(), Need::Required);
  r.real("friction", t.friction, quantity::kNumber, Bounds::range(0, 10, false, false));
  r.real("thermal_expansion", t.thermalExpansion, quantity::kNumber,
         Bounds::range(-1e-3, 1e-3, true, true));
  r.finish();
}

void readTargets(TableReader& top, CalibrationTargets& t) {
  const bool soft = t.model == kSoftening;
  if (const toml::table* tab = top.subtable("targets", Need::Required)) {
    TableReader r(top.sink(), *tab, "targets");
    r.real("modulus", t.modulus, quantity::kPressure, Bounds::positive(), Need::Required);
    r.real("poisson", t.poisson, quantity::kNumber, Bounds::range(-1, 0.5, true, true),
           Need::Required);
    if (soft) {
      r.real("yield_stress", t.yieldStress, quantity::kPressure, Bounds::positive(),
             Need::Required);
      r.real("plateau_strain", t.plateauStrain, quantity::kNumber, Bounds::range(0, 1, true, true),
             Need::Required);
    } else {
      for (const char* k : {"yield_stress", "plateau_strain"})
        r.notHere(k, "to model 'parallel_bond' (brittle; it is a target of softening_bond)");
    }
    r.finish();
  }
  if (const toml::table* tab = top.subtable("tolerance")) {
    TableReader r(top.sink(), *tab, "tolerance");
    r.real("modulus", t.modulusTolerance, quantity::kNumber, Bounds::positive());
    r.real("poisson", t.poissonTolerance, quantity::kNumber, Bounds::positive());
    r.real("yield_stress", t.yieldTolerance, quantity::kNumber, Bounds::positive());
    r.real("plateau_strain", t.plateauTolerance, quantity::kNumber, Bounds::positive());
    r.finish();
  }
}

void readSpecimen(TableReader& top, CalibrationSpecimen& s) {
  const toml::table* tab = top.subtable("specimen", Need::Required);
  if (!tab) return;
  TableReader r(top.sink(), *tab, "specimen");
  std::int64_t dimension = 2;
  if (r.integer("dimension", dimension, Bounds::range(2, 3, false, false)))
    s.dimension = int(dimension);
  const bool three = s.dimension == 3;
  r.real("length", s.length, quantity::kLength, Bounds::positive(), Need::Required);
  r.real("width", s.width, quantity::kLength, Bounds::positive(), Need::Required);
  const bool lattice = three &&
                       r.choice("kind", s.kind,
                                {{"random", std::string("random")},
                                 {"simple_cubic", std::string("simple_cubic")},
                                 {"fcc", std::string("fcc")}}) &&
                       s.kind != "random";
  if (three) {
    r.real("height", s.height, quantity::kLength, Bounds::positive());
    if (s.height <= 0) s.height = s.width;
    r.notHere("thickness", "with dimension = 3 (spheres have no thickness)");
  } else {
    for (const char* k : {"kind", "height", "radius"})
      r.notHere(k, "with dimension = 2 (a key of the 3D specimen)");
  }
  if (lattice) {
    r.real("radius", s.radius, quantity::kLength, Bounds::positive(), Need::Required);
    s.radiusMin = s.radiusMax = s.radius;
    for (const char* k : {"radius_min", "radius_max", "porosity", "seed"})
      r.notHere(k, "to a lattice specimen (it is a key of kind = \"random\")");
  } else {
    if (three) r.notHere("radius", "to kind = \"random\" (it is a key of the lattices)");
    const bool lo = r.real("radius_min", s.radiusMin, quantity::kLength, Bounds::positive());
    const bool hi = r.real("radius_max", s.radiusMax, quantity::kLength, Bounds::positive());
    if ((lo || hi) && s.radiusMin > s.radiusMax)
      r.error(hi ? "radius_max" : "radius_min", "radius_min is larger than radius_max");
    if (three) {
      s.porosity = 0.38;
      r.real("porosity", s.porosity, quantity::kNumber, Bounds::range(0.35, 0.7, false, false));
    } else {
      r.real("porosity", s.porosity, quantity::kNumber, Bounds::range(0, 0.5, true, true));
    }
  }
  std::int64_t seed = static_cast<std::int64_t>(s.seed);
  if (r.integer("seed", seed)) s.seed = static_cast<std::uint64_t>(seed);
  r.real("gap_tolerance", s.gapTolerance, quantity::kLength, Bounds::nonNegative());
  r.real("grip_length", s.gripLength, quantity::kLength, Bounds::positive());
  r.real("velocity", s.velocity, quantity::kVelocity, Bounds::positive());
  if (!three) r.real("thickness", s.thickness, quantity::kLength, Bounds::positive());
  r.real("local_damping", s.localDamping, quantity::kNumber, Bounds::range(0, 1, false, true));
  r.real("time_step_safety", s.timeStepSafety, quantity::kNumber, Bounds::range(0, 1, true, false));
  r.finish();
  if (s.gripLength <= 0) s.gripLength = 3 * (s.radiusMin + s.radiusMax);
  if (3 * s.gripLength >= s.length)
    top.error("specimen", fmt::format("the grips ({} m each) leave too short a gauge in a specimen "
                                      "{} m long",
                                      s.gripLength, s.length));
}

void readTest(TableReader& top, CalibrationTargets& t) {
  const toml::table* tab = top.subtable("test");
  if (!tab) return;
  TableReader r(top.sink(), *tab, "test");
  r.real("elastic_strain", t.elasticStrain, quantity::kNumber, Bounds::range(0, 0.1, true, false));
  r.real("ramp_strain", t.rampStrain, quantity::kNumber, Bounds::range(0, 0.1, false, false));
  r.real("max_strain", t.maxStrain, quantity::kNumber, Bounds::range(0, 1, true, false));
  std::int64_t n = t.maxTests;
  if (r.integer("max_tests", n, Bounds::range(2, 100, false, false))) t.maxTests = int(n);
  n = t.samples;
  if (r.integer("samples", n, Bounds::range(20, 100000, false, false))) t.samples = int(n);
  std::vector<Real> window;
  if (r.realList("window", window, quantity::kNumber, Bounds::range(0, 1, false, false))) {
    if (window.size() != 2 || !(window[0] < window[1]))
      r.error("window", "expected [lo, hi] with lo < hi, fractions of the peak stress");
    else
      t.window = {TensionWindow::Basis::PeakStress, window[0], window[1]};
  }
  std::vector<Real> range;
  if (r.realList("stiffness_ratio_range", range, quantity::kNumber, Bounds::positive())) {
    if (range.size() != 2 || !(range[0] < range[1]))
      r.error("stiffness_ratio_range", "expected [min, max] with min < max");
    else
      t.stiffnessRatioMin = range[0], t.stiffnessRatioMax = range[1];
  }
  r.real("plateau_fraction", t.criteria.plateauFraction, quantity::kNumber,
         Bounds::range(0, 1, true, true));
  r.real("failure_fraction", t.criteria.failureFraction, quantity::kNumber,
         Bounds::range(0, 1, true, true));
  r.finish();
}

void readStart(TableReader& top, CalibrationTargets& t) {
  const toml::table* tab = top.subtable("start", Need::Required);
  if (!tab) return;
  TableReader r(top.sink(), *tab, "start");
  MicroParams& p = t.start;
  const bool soft = t.model == kSoftening;
  r.real("modulus", p.bondModulus, quantity::kPressure, Bounds::positive(), Need::Required);
  r.real("contact_modulus_ratio", p.contactRatio, quantity::kNumber, Bounds::positive());
  r.real("stiffness_ratio", p.stiffnessRatio, quantity::kNumber, Bounds::positive(),
         Need::Required);
  const std::string other = soft ? "to model 'softening_bond' (it is a key of parallel_bond)"
                                 : "to model 'parallel_bond' (it is a key of softening_bond)";
  if (soft) {
    r.real("tensile_stress", p.tensile, quantity::kPressure, Bounds::positive(), Need::Required);
    r.real("shear_stress", p.shear, quantity::kPressure, Bounds::positive(), Need::Required);
    r.real("max_plastic_disp", p.maxPlasticDisp, quantity::kLength, Bounds::positive(),
           Need::Required);
    for (const char* k :
         {"tensile_strength", "shear_strength", "radius_multiplier", "moment_factor"})
      r.notHere(k, other);
  } else {
    r.real("tensile_strength", p.tensile, quantity::kPressure, Bounds::positive(), Need::Required);
    r.real("shear_strength", p.shear, quantity::kPressure, Bounds::positive(), Need::Required);
    r.real("radius_multiplier", p.radiusMultiplier, quantity::kNumber, Bounds::positive());
    r.real("moment_factor", p.momentFactor, quantity::kNumber, Bounds::range(0, 1, false, false));
    for (const char* k : {"tensile_stress", "shear_stress", "max_plastic_disp"})
      r.notHere(k, other);
  }
  r.finish();
  if (p.stiffnessRatio < t.stiffnessRatioMin || p.stiffnessRatio > t.stiffnessRatioMax)
    top.error("start",
              fmt::format("start.stiffness_ratio {} lies outside test.stiffness_ratio_range "
                          "[{}, {}]",
                          p.stiffnessRatio, t.stiffnessRatioMin, t.stiffnessRatioMax));
}

}  // namespace

TargetsParse parseTargets(const std::string& path) {
  TargetsParse out;
  DiagnosticSink sink(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    out.errors.push_back({path, 0, 0, "", fmt::format("cannot read targets file '{}'", path)});
    return out;
  }
  std::stringstream text;
  text << in.rdbuf();
  toml::table root;
  try {
    root = toml::parse(text.str(), path);
  } catch (const toml::parse_error& e) {
    sink.add(e.source(), "", std::string(e.description()));
    out.errors = std::move(sink.list());
    return out;
  }
  CalibrationTargets t;
  t.file = path;
  TableReader r(sink, root, "");
  readMaterial(r, t);
  // The model decides which keys apply; without one the rest cannot be judged.
  if (t.model.empty()) {
    out.errors = std::move(sink.list());
    return out;
  }
  readTargets(r, t);
  readSpecimen(r, t.specimen);
  readTest(r, t);
  readStart(r, t);
  r.finish();
  out.errors = std::move(sink.list());
  if (out.errors.empty()) out.targets = std::move(t);
  return out;
}

MaterialDef materialDef(const CalibrationTargets& t, const MicroParams& p) {
  MaterialDef m;
  m.name = t.name;
  m.density = t.density;
  m.contactModulus = p.contactRatio * p.bondModulus;
  m.stiffnessRatio = p.stiffnessRatio;
  m.friction = t.friction;
  m.thermalExpansion = t.thermalExpansion;
  return m;
}

BondDef bondDef(const CalibrationTargets& t, const MicroParams& p) {
  BondDef b;
  b.groupA = b.groupB = t.group;
  b.kind = t.kind;
  b.model = t.model;
  if (t.softening()) {
    SofteningBond::Params q;
    q.modulus = p.bondModulus;
    q.stiffnessRatio = p.stiffnessRatio;
    q.tensileStress = p.tensile;
    q.shearStress = p.shear;
    q.maxPlasticDisp = p.maxPlasticDisp;
    b.params = q;
  } else {
    ParallelBond::Params q;
    q.modulus = p.bondModulus;
    q.stiffnessRatio = p.stiffnessRatio;
    q.tensileStrength = p.tensile;
    q.shearStrength = p.shear;
    q.radiusMultiplier = p.radiusMultiplier;
    q.momentFactor = p.momentFactor;
    b.params = q;
  }
  return b;
}

namespace {

/// The 3D test's scenario: a box of spheres with grips of vx fixed only.
ScenarioDef tensionScenario3(const CalibrationTargets& t, const MicroParams& p) {
  const CalibrationSpecimen& sp = t.specimen;
  ScenarioDef s;
  s.name = "calibrate-" + t.name;
  s.file = t.file;
  s.type = "tension";
  s.dimension = 3;
  s.localDamping = sp.localDamping;
  s.viscousDamping = 0;
  s.timeStepSafety = sp.timeStepSafety;
  s.materials.push_back(materialDef(t, p));
  s.groups.push_back({t.group, t.name, std::nullopt, {}, {}});
  using K = SpecimenDef::Kind;
  s.specimen.kind = sp.kind == "simple_cubic" ? K::SimpleCubic
                    : sp.kind == "fcc"        ? K::Fcc
                                              : K::Random;
  s.specimen.region3.shape = Region3Def::Shape::Box;
  s.specimen.region3.min = {0, 0, 0};
  s.specimen.region3.max = {sp.length, sp.width, sp.height};
  s.specimen.radius = sp.radius;
  s.specimen.radiusMin = sp.radiusMin;
  s.specimen.radiusMax = sp.radiusMax;
  s.specimen.porosity = sp.porosity;
  s.specimen.seed = sp.seed;
  s.bondGapTolerance = sp.gapTolerance;
  s.bonds.push_back(bondDef(t, p));
  const Real m = 2 * sp.radiusMax;
  for (int side = 0; side < 2; ++side) {
    BoundaryDef g;
    g.name = side == 0 ? "left_grip" : "right_grip";
    Region3Def box;
    box.shape = Region3Def::Shape::Box;
    box.min = {side == 0 ? -m : sp.length - sp.gripLength, -m, -m};
    box.max = {side == 0 ? sp.gripLength : sp.length + m, sp.width + m, sp.height + m};
    g.select.region3 = box;
    g.fixVx = true;
    g.velocity3 = {side == 0 ? -sp.velocity : sp.velocity, 0, 0};
    s.boundaries.push_back(g);
  }
  s.stop.forceDropFraction = t.criteria.failureFraction;
  return s;
}

}  // namespace

ScenarioDef tensionScenario(const CalibrationTargets& t, const MicroParams& p) {
  if (t.specimen.dimension == 3) return tensionScenario3(t, p);
  const CalibrationSpecimen& sp = t.specimen;
  ScenarioDef s;
  s.name = "calibrate-" + t.name;
  s.file = t.file;
  s.type = "tension";
  s.thickness = sp.thickness;
  s.localDamping = sp.localDamping;
  s.viscousDamping = 0;
  s.timeStepSafety = sp.timeStepSafety;
  s.materials.push_back(materialDef(t, p));
  s.groups.push_back({t.group, t.name, std::nullopt, {}, {}});
  s.specimen.kind = SpecimenDef::Kind::Random;
  s.specimen.region.shape = RegionDef::Shape::Rectangle;
  s.specimen.region.min = {0, 0};
  s.specimen.region.max = {sp.length, sp.width};
  s.specimen.radiusMin = sp.radiusMin;
  s.specimen.radiusMax = sp.radiusMax;
  s.specimen.porosity = sp.porosity;
  s.specimen.seed = sp.seed;
  s.bondGapTolerance = sp.gapTolerance;
  s.bonds.push_back(bondDef(t, p));
  // Grips: the particles whose centres lie within gripLength of each end.
  const Real m = 2 * sp.radiusMax;
  for (int side = 0; side < 2; ++side) {
    BoundaryDef g;
    g.name = side == 0 ? "left_grip" : "right_grip";
    RegionDef box;
    box.shape = RegionDef::Shape::Rectangle;
    box.min = {side == 0 ? -m : sp.length - sp.gripLength, -m};
    box.max = {side == 0 ? sp.gripLength : sp.length + m, sp.width + m};
    g.select.region = box;
    g.fixVx = true;
    g.velocity = {side == 0 ? -sp.velocity : sp.velocity, 0};
    s.boundaries.push_back(g);
  }
  s.stop.forceDropFraction = t.criteria.failureFraction;
  return s;
}

TensionOptions tensionOptions(const CalibrationTargets& t, bool toFailure) {
  TensionOptions o;
  o.targetStrain = toFailure ? 0 : t.elasticStrain;
  o.maxStrain = toFailure ? t.maxStrain : 2 * t.elasticStrain;
  o.stopAtFailure = toFailure;
  // The strength tests run ~100 times further: sample them more densely.
  o.samples = toFailure ? std::max(t.samples, 1000) : t.samples;
  o.rampStrain = t.rampStrain;
  o.window = t.window;
  o.criteria = t.criteria;
  o.width = t.specimen.width;
  return o;
}

}  // namespace debond
