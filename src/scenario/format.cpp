// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// formatScenario (parse.h): the resolved ScenarioDef written back as TOML,
// in the layout of docs/scenarios.md, every value in SI with its unit in a
// comment, for `debond check`. It must re-parse to the same def, bit for bit:
// reals are written as the shortest decimal that reads back to the same
// double (fmt's "{}"), and angles as the shortest number of degrees whose
// conversion gives back the same radians (else as a "... rad" string).
// Keys of other variants (another specimen kind or bond model) are left out;
// alternatives that are 0 (not given) are left out too.
#include <fmt/format.h>

#include <cstdlib>

#include "scenario/bond_keys.h"
#include "scenario/parse.h"

namespace debond {

namespace {

// Shortest round-trip decimal; large round numbers in exponent form
// ("6e+10", not "60000000000"), which TOML reads as the same float.
std::string num(Real v) {
  const std::string s = fmt::format("{}", v);
  if (s.find_first_of("e.ni") != std::string::npos || s.size() < 7 ||
      s.compare(s.size() - 4, 4, "0000") != 0)
    return s;
  const bool negative = s.front() == '-';
  const std::string digits = s.substr(negative ? 1 : 0);
  const std::string significant = digits.substr(0, digits.find_last_not_of('0') + 1);
  const std::size_t exponent = digits.size() - 1;
  const std::string mantissa =
      significant.size() > 1 ? significant.substr(0, 1) + "." + significant.substr(1) : significant;
  const std::string out = fmt::format("{}{}e+{:02}", negative ? "-" : "", mantissa, exponent);
  return std::strtod(out.c_str(), nullptr) == v ? out : s;
}

std::string vec(Vec2 v) { return fmt::format("[{}, {}]", num(v.x), num(v.y)); }
std::string vec(Vec3 v) { return fmt::format("[{}, {}, {}]", num(v.x), num(v.y), num(v.z)); }

std::string degrees(Real rad) {
  for (int digits = 1; digits <= 17; ++digits) {
    const double deg =
        std::strtod(fmt::format("{:.{}g}", rad * 180 / kPi, digits).c_str(), nullptr);
    if (deg * (kPi / 180) == rad) return num(deg);
  }
  return fmt::format("\"{} rad\"", num(rad));
}

std::string quote(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
          out += fmt::format("\\u{:04X}", static_cast<unsigned char>(c));
        else
          out += c;
    }
  }
  return out + "\"";
}

std::string stringArray(const std::vector<std::string>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + quote(v[i]);
  return out + "]";
}

std::string region(const RegionDef& r) {
  switch (r.shape) {
    case RegionDef::Shape::Rectangle:
      return fmt::format("{{ shape = \"rectangle\", min = {}, max = {} }}", vec(r.min), vec(r.max));
    case RegionDef::Shape::Ellipse:
      return fmt::format("{{ shape = \"ellipse\", center = {}, semi_axes = {} }}", vec(r.center),
                         vec(r.semiAxes));
    case RegionDef::Shape::HalfEllipse:
      return fmt::format(
          "{{ shape = \"half_ellipse\", center = {}, semi_axes = {}, half = \"{}\" }}",
          vec(r.center), vec(r.semiAxes), r.upperHalf ? "upper" : "lower");
    case RegionDef::Shape::Union:
    case RegionDef::Shape::Difference: {
      std::string parts;
      for (std::size_t i = 0; i < r.parts.size(); ++i)
        parts += (i ? ", " : "") + region(r.parts[i]);
      return fmt::format("{{ shape = \"{}\", parts = [{}] }}",
                         r.shape == RegionDef::Shape::Union ? "union" : "difference", parts);
    }
  }
  return "{}";
}

std::string region(const Region3Def& r) {
  using Shape = Region3Def::Shape;
  switch (r.shape) {
    case Shape::Box:
      return fmt::format("{{ shape = \"box\", min = {}, max = {} }}", vec(r.min), vec(r.max));
    case Shape::Cylinder:
      return fmt::format("{{ shape = \"cylinder\", start = {}, end = {}, radius = {} }}",
                         vec(r.start), vec(r.end), num(r.radius));
    case Shape::Ellipsoid:
      return fmt::format("{{ shape = \"ellipsoid\", center = {}, semi_axes = {} }}", vec(r.center),
                         vec(r.semiAxes));
    case Shape::HalfSpace:
      return fmt::format("{{ shape = \"half_space\", point = {}, normal = {} }}", vec(r.point),
                         vec(r.normal));
    case Shape::Intersection:
    case Shape::Union:
    case Shape::Difference: {
      std::string parts;
      for (std::size_t i = 0; i < r.parts.size(); ++i)
        parts += (i ? ", " : "") + region(r.parts[i]);
      return fmt::format("{{ shape = \"{}\", parts = [{}] }}",
                         r.shape == Shape::Intersection ? "intersection"
                         : r.shape == Shape::Union      ? "union"
                                                        : "difference",
                         parts);
    }
  }
  return "{}";
}

// Appends "key = value  # comment" lines.
struct Writer {
  std::string out;
  void line(std::string_view key, const std::string& value, std::string_view unit = {}) {
    out += fmt::format("{} = {}", key, value);
    if (!unit.empty()) out += fmt::format("  # {}", unit);
    out += '\n';
  }
  void header(std::string_view h) { out += fmt::format("\n{}\n", h); }
};

void writeBond(Writer& w, const BondDef& b) {
  w.header("[[bonds.rule]]");
  w.line("groups", stringArray({b.groupA, b.groupB}));
  w.line("kind", quote(b.kind));
  w.line("model", quote(b.model));
  if (b.region) w.line("region", region(*b.region), "m; contact points inside are bonded");
  if (b.region3) w.line("region", region(*b.region3), "m; contact points inside are bonded");
  writeBondLawKeys(b.params, [&w](std::string_view key, const std::string& value,
                                  std::string_view unit) { w.line(key, value, unit); });
}

void writeSpecimen(Writer& w, const SpecimenDef& sp, bool threeD, bool microbond) {
  static const char* const kKinds[] = {"random", "hexagonal",    "square", "file", "csv",
                                       "lammps", "simple_cubic", "fcc",    "hcp"};
  w.header("[specimen]");
  w.line("kind", quote(kKinds[static_cast<int>(sp.kind)]));
  static const char* const kReorder[] = {"auto", "always", "never"};
  if (sp.kind == SpecimenDef::Kind::File || sp.kind == SpecimenDef::Kind::Csv ||
      sp.kind == SpecimenDef::Kind::Lammps)
    w.line("reorder", quote(kReorder[static_cast<int>(sp.reorder)]),
           "along a Hilbert curve at set-up when scattered");
  if (sp.kind == SpecimenDef::Kind::File) {
    w.line("file", quote(sp.file));
    return;
  }
  if (sp.kind == SpecimenDef::Kind::Lammps) {
    w.line("data", quote(sp.data));
    const auto list = [&](const char* key, const std::vector<std::string>& names) {
      if (names.empty()) return;
      std::string v = "[";
      for (std::size_t k = 0; k < names.size(); ++k) v += (k ? ", " : "") + quote(names[k]);
      w.line(key, v + "]");
    };
    list("atom_types", sp.atomTypes);
    list("bond_types", sp.bondTypes);
    w.line("max_overlap", num(sp.maxOverlap), "of the smaller radius");
    return;
  }
  if (sp.kind == SpecimenDef::Kind::Csv) {
    w.line("particles", quote(sp.particles));
    if (!sp.bonds.empty()) w.line("bonds", quote(sp.bonds));
    w.line("max_overlap", num(sp.maxOverlap), "of the smaller radius");
    return;
  }
  if (!microbond) w.line("region", threeD ? region(sp.region3) : region(sp.region), "m");
  if (sp.kind == SpecimenDef::Kind::Random) {
    w.line("radius_min", num(sp.radiusMin), "m");
    w.line("radius_max", num(sp.radiusMax), "m");
    w.line("porosity", num(sp.porosity));
    w.line("seed", fmt::format("{}", sp.seed));
  } else {
    w.line("radius", num(sp.radius), "m");
  }
}

void writeVelocity(Writer& w, Vec2 velocity, const std::vector<VelocityPoint>& table, Real ramp) {
  if (table.empty()) {
    w.line("velocity", vec(velocity), "m/s");
    if (ramp > 0) w.line("ramp_time", num(ramp), "s");
    return;
  }
  std::string rows = "[";
  for (std::size_t i = 0; i < table.size(); ++i)
    rows += fmt::format("{}[{}, {}, {}]", i ? ", " : "", num(table[i].t), num(table[i].v.x),
                        num(table[i].v.y));
  w.line("velocity_table", rows + "]", "[s, m/s, m/s]");
}

}  // namespace

std::string formatReal(Real v) { return num(v); }
std::string formatDegrees(Real rad) { return degrees(rad); }

std::string formatScenario(const ScenarioDef& s) {
  Writer w;
  w.out = fmt::format("# Resolved scenario{}: includes merged, overrides applied, SI units.\n",
                      s.file.empty() ? "" : " from " + s.file);
  w.line("name", quote(s.name));
  w.line("type", quote(s.type));

  // A saved specimen fixes the thickness, materials, groups and bonds.
  const bool fromFile = s.specimen.kind == SpecimenDef::Kind::File;
  w.header("[world]");
  const bool threeD = s.dimension == 3;
  if (threeD) w.line("dimension", "3", "spheres");
  if (!fromFile && !threeD) w.line("thickness", num(s.thickness), "m");
  w.line("gravity", threeD ? vec(s.gravity3) : vec(s.gravity), "m/s^2");
  w.line("density_scale", num(s.densityScale));
  w.line("sort_interval", std::to_string(s.sortInterval), "neighbour rebuilds; 0 = never");
  w.header("[world.damping]");
  w.line("local", num(s.localDamping));
  w.line("viscous", num(s.viscousDamping), "1/s");
  w.header("[world.time_step]");
  w.line("safety", num(s.timeStepSafety));
  w.line("fixed", num(s.fixedTimeStep), "s; 0 = estimated");

  for (const MaterialDef& m : s.materials) {
    w.header("[[material]]");
    w.line("name", quote(m.name));
    if (m.bulkDensity > 0)
      w.line("bulk_density", num(m.bulkDensity), "kg/m^3, of the packed assembly");
    else
      w.line("density", num(m.density), threeD ? "kg/m^3, of the spheres" : "kg/m^3, of the discs");
    if (m.contactModulus > 0) w.line("contact_modulus", num(m.contactModulus), "Pa");
    if (m.contactStiffness > 0) w.line("contact_stiffness", num(m.contactStiffness), "N/m");
    w.line("stiffness_ratio", num(m.stiffnessRatio), "Kn / Ks");
    w.line("friction", num(m.friction));
    if (m.thermalExpansion != 0) w.line("thermal_expansion", num(m.thermalExpansion), "1/K");
  }
  for (const GroupDef& g : s.groups) {
    w.header("[[group]]");
    w.line("name", quote(g.name));
    w.line("material", quote(g.material));
    if (g.region) w.line("region", region(*g.region), "m");
    if (g.region3) w.line("region", region(*g.region3), "m");
  }
  const MicrobondDef& mb = s.microbond;
  if (mb.enabled) {
    w.header("[microbond]");
    w.line("fibre_radius", num(mb.fibreRadius), "m");
    w.line("embedded_length", num(mb.embeddedLength), "m");
    w.line("droplet_height", num(mb.dropletHeight), "m");
    w.line("overhang_loaded", num(mb.overhangLoaded), "m");
    w.line("overhang_free", num(mb.overhangFree), "m");
    w.line("held_length", num(mb.heldLength), "m");
    w.line("fibre_material", quote(mb.fibreMaterial));
    w.line("matrix_material", quote(mb.matrixMaterial));
    w.line("symmetry", quote(mb.symmetry));
    w.line("symmetry_plane", quote(mb.symmetryPlane));
    w.line("interface_area", quote(mb.interfaceArea));
    w.line("fibre_breaks", mb.fibreBreaks ? "true" : "false");
    if (mb.fibreSphereRadiusMin > 0) {
      w.line("fibre_sphere_radius_min", num(mb.fibreSphereRadiusMin), "m");
      w.line("fibre_sphere_radius_max", num(mb.fibreSphereRadiusMax), "m");
    }
    if (mb.interfaceGapTolerance > 0)
      w.line("interface_gap_tolerance", num(mb.interfaceGapTolerance), "m");
    w.line("pressure_sample_fraction", num(mb.pressureSampleFraction));
    w.line("fibre_modulus", num(mb.fibreModulus), "Pa");
    w.line("matrix_modulus", num(mb.matrixModulus), "Pa");
    w.line("matrix_poisson", num(mb.matrixPoisson));
  }
  writeSpecimen(w, s.specimen, threeD, mb.enabled);

  if (!fromFile) {
    w.header("[bonds]");
    w.line("gap_tolerance", num(s.bondGapTolerance), "m");
  }
  for (const BondDef& b : s.bonds) writeBond(w, b);

  for (const BoundaryDef& b : s.boundaries) {
    w.header("[[boundary]]");
    w.line("name", quote(b.name));
    std::string select = "{";
    if (!b.select.groups.empty()) select += " groups = " + stringArray(b.select.groups);
    const std::string selectRegion = b.select.region    ? region(*b.select.region)
                                     : b.select.region3 ? region(*b.select.region3)
                                                        : "";
    if (!selectRegion.empty())
      select += std::string(b.select.groups.empty() ? "" : ",") + " region = " + selectRegion;
    w.line("select", select + (select.size() > 1 ? " }" : "}"));
    std::vector<std::string> fix;
    if (b.fixVx) fix.push_back("vx");
    if (b.fixVy) fix.push_back("vy");
    if (threeD) {
      if (b.fixVz) fix.push_back("vz");
      if (b.fixWx) fix.push_back("wx");
      if (b.fixWy) fix.push_back("wy");
      if (b.fixSpin) fix.push_back("wz");
      w.line("fix", stringArray(fix));
      w.line("velocity", vec(b.velocity3), "m/s");
      if (b.rampTime > 0) w.line("ramp_time", num(b.rampTime), "s");
      w.line("spin", vec(b.spin3), "rad/s");
      continue;
    }
    if (b.fixSpin) fix.push_back("spin");
    w.line("fix", stringArray(fix));
    writeVelocity(w, b.velocity, b.velocityTable, b.rampTime);
    w.line("spin", num(b.spin), "rad/s");
  }
  static const char* const kWallKinds[] = {"plane", "rectangle", "polygons"};
  for (const Wall3Def& wall : s.walls3) {
    w.header("[[wall]]");
    w.line("name", quote(wall.name));
    w.line("kind", quote(kWallKinds[static_cast<int>(wall.kind)]));
    switch (wall.kind) {
      case Wall3Def::Kind::Plane:
        w.line("point", vec(wall.point), "m");
        w.line("normal", vec(wall.normal), "unit; towards the spheres");
        break;
      case Wall3Def::Kind::Rectangle:
        w.line("center", vec(wall.point), "m");
        w.line("normal", vec(wall.normal), "unit; towards the spheres");
        w.line("half_a", vec(wall.halfA), "m");
        w.line("half_b", vec(wall.halfB), "m");
        break;
      case Wall3Def::Kind::Polygons: {
        std::string facets = "[";
        for (std::size_t f = 0; f < wall.facets.size(); ++f) {
          facets += f ? ", [" : "[";
          for (std::size_t i = 0; i < wall.facets[f].size(); ++i)
            facets += (i ? ", " : "") + vec(wall.facets[f][i]);
          facets += "]";
        }
        w.line("facets", facets + "]", "m");
        break;
      }
    }
    w.line("velocity", vec(wall.velocity), "m/s");
    w.line("stiffness", num(wall.stiffness), "N/m; 0 = stiffness_factor x stiffest contact");
    w.line("stiffness_factor", num(wall.stiffnessFactor));
    w.line("stiffness_ratio", num(wall.stiffnessRatio));
    w.line("friction", num(wall.friction));
  }
  for (const WallDef& wall : s.walls) {
    w.header("[[wall]]");
    w.line("name", quote(wall.name));
    std::string points = "[";
    for (std::size_t i = 0; i < wall.points.size(); ++i)
      points += (i ? ", " : "") + vec(wall.points[i]);
    w.line("points", points + "]", "m");
    if (wall.servo.enabled) {
      const ServoDef& sv = wall.servo;
      w.line(
          "servo",
          fmt::format("{{ {} = {}, direction = {}, gain = {}, max_speed = {} }}",
                      sv.stress > 0 ? "stress" : "force", num(sv.stress > 0 ? sv.stress : sv.force),
                      vec(sv.direction), num(sv.gain), num(sv.maxSpeed)),
          "N or Pa, m/(N s), m/s");
    } else {
      writeVelocity(w, wall.velocity, wall.velocityTable, wall.rampTime);
    }
    w.line("stiffness", num(wall.stiffness), "N/m; 0 = stiffness_factor x stiffest contact");
    w.line("stiffness_factor", num(wall.stiffnessFactor));
    w.line("stiffness_ratio", num(wall.stiffnessRatio));
    w.line("friction", num(wall.friction));
  }

  const BladeDef& b = s.blade;
  if (!threeD || mb.enabled) {
    w.header("[blade]");
    w.line("enabled", b.enabled ? "true" : "false");
    w.line("style", quote(b.style));
    w.line("face_angle_deg", degrees(b.faceAngle), "deg");
    w.line("wedge_angle_deg", degrees(b.wedgeAngle), "deg");
    w.line("tip_gap", num(b.tipGap), "m");
    w.line("height", num(b.height), "m; 0 = to the droplet top");
    w.line("clearance", num(b.clearance), "m");
    w.line("velocity", num(b.velocity), "m/s");
    w.line("travel", num(b.travel), "m");
    w.line("stiffness_factor", num(b.stiffnessFactor));
    w.line("friction", num(b.friction));
  }

  if (!s.loading.source.empty()) {
    w.header("[loading]");
    w.line("source", quote(s.loading.source));
  }

  w.header("[stop]");
  w.line("time", num(s.stop.time), "s; 0 = none");
  w.line("steps", fmt::format("{}", s.stop.steps), "0 = none");
  w.line("displacement", num(s.stop.displacement), "m; 0 = none");
  w.line("force_drop_fraction", num(s.stop.forceDropFraction), "0 = none");

  if (s.thermal.enabled) {
    const ThermalDef& t = s.thermal;
    w.header("[thermal]");
    w.line("delta_T", num(t.deltaT), "K");
    w.line("increments", fmt::format("{}", t.increments));
    w.line("relax_steps", fmt::format("{}", t.relaxSteps), "steps after each increment");
    w.line("kinetic_ratio", num(t.kineticRatio), "0 = the full relax_steps");
  }

  const OutputDef& o = s.output;
  w.header("[output]");
  w.line("record_every", fmt::format("{}", o.recordEvery), "steps; 0 = about 1000 rows");
  w.line("vtu_every", fmt::format("{}", o.vtuEvery), "steps; 0 = none");
  w.line("checkpoint_every", fmt::format("{}", o.checkpointEvery), "steps; 0 = by time");
  w.line("checkpoint_minutes", num(o.checkpointMinutes), "minutes");
  std::string pictures = "[";
  for (std::size_t i = 0; i < o.pictureAt.size(); ++i)
    pictures += (i ? ", " : "") + num(o.pictureAt[i]);
  w.line("picture_at", pictures + "]", "m of loading displacement");
  w.line("contact_network", o.contactNetwork ? "true" : "false");
  return w.out;
}

}  // namespace debond
