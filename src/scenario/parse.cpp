// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// parseScenario (parse.h): load the tree with its includes (tree.h), apply
// the overrides, then read the sections in a fixed order, materials before
// groups and groups before anything that names them, so that every name can
// be checked where it is used. This file reads the top level, [world],
// [[material]], [[group]], [specimen], [stop] and [output]; bonds.cpp,
// loading.cpp and regions.cpp read the rest. Everything that could throw is
// inside one try block: a failure there is reported as an internal error
// diagnostic, never thrown to the caller.
#include "scenario/parse.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "scenario/sections.h"
#include "scenario/suggest.h"
#include "scenario/tree.h"

namespace debond {

namespace fs = std::filesystem;

std::string positionOf(const toml::node& n) {
  const toml::source_region& s = n.source();
  return fmt::format("{}:{}", s.path ? *s.path : std::string(kCommandLine), s.begin.line);
}

void forEachEntry(TableReader& r, std::string_view key,
                  const std::function<void(const toml::table&, const std::string&)>& fn) {
  const toml::node* n = r.node(key);
  if (!n) return;
  const auto* a = n->as_array();
  if (!a) {
    r.error(key, fmt::format("expected an array of tables ([[{}]]), got {}", r.keyPath(key),
                             typeName(*n)));
    return;
  }
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    if (const auto* t = e.as_table())
      fn(*t, indexPath(r.keyPath(key), i));
    else
      r.sink().add(e.source(), indexPath(r.keyPath(key), i),
                   fmt::format("expected a table, got {}", typeName(e)));
  }
}

const std::vector<std::string>& namesOfTheSpecimenFile() {
  static const std::vector<std::string> none;
  return none;
}

bool checkNames(TableReader& r, std::string_view key, const std::vector<std::string>& names,
                const std::vector<std::string>& defined, std::string_view what, bool wildcard) {
  if (&defined == &namesOfTheSpecimenFile()) return true;  // set-up checks them
  bool ok = true;
  const toml::node* n = r.table().get(key);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    if ((wildcard && name == "*") ||
        std::find(defined.begin(), defined.end(), name) != defined.end())
      continue;
    const toml::node* at = n && n->is_array() ? n->as_array()->get(i) : n;
    std::string known;
    for (const std::string& d : defined) known += (known.empty() ? "'" : ", '") + shown(d) + "'";
    r.sink().add(at ? at->source() : r.table().source(),
                 n && n->is_array() ? indexPath(r.keyPath(key), i) : r.keyPath(key),
                 fmt::format("unknown {} '{}'{}{}", what, shown(name), didYouMean(name, defined),
                             defined.empty() ? fmt::format(" (no {} is defined)", what)
                                             : fmt::format(" (defined: {})", known)));
    ok = false;
  }
  return ok;
}

namespace {

// Materials and groups per scenario: the contact-law table is groups x
// groups, and no composite has anywhere near this many phases.
constexpr std::size_t kMaxMaterials = 256;
constexpr std::size_t kMaxGroups = 256;

// True for the entries up to `limit`; the first one beyond it is reported.
bool withinLimit(TableReader& q, const std::string& path, std::size_t& count, std::size_t limit,
                 std::string_view what) {
  if (++count <= limit) return true;
  if (count == limit + 1)
    q.sink().add(q.table().source(), path,
                 fmt::format("more than {0} [[{1}]] entries: a scenario may have at most {0} {1}s "
                             "(this is entry {2})",
                             limit, what, count));
  return false;
}

// "key 'x' has no effect with specimen.kind = "file"", at the key.
void noEffectWithFile(TableReader& r, std::string_view key) {
  if (!r.node(key)) return;
  r.error(key, fmt::format("key '{}' has no effect with specimen.kind = \"file\": the saved "
                           "specimen fixes it",
                           r.keyPath(key)));
}

// world.dimension, read before everything else: regions, vectors and
// specimen kinds depend on it. An invalid value is reported here and the
// scenario read as 2D.
int readDimension(TableReader& top, DiagnosticSink& sink) {
  const toml::table* t = top.table().get_as<toml::table>("world");
  if (!t || !t->contains("dimension")) return 2;
  TableReader r(sink, *t, "world");
  std::int64_t d = 2;
  if (!r.integer("dimension", d, Bounds::any())) return 2;
  if (d != 2 && d != 3) {
    r.error("dimension",
            fmt::format("world.dimension must be 2 (discs) or 3 (spheres), got {}", d));
    return 2;
  }
  return static_cast<int>(d);
}

void readWorld(TableReader& top, ScenarioDef& s, bool fromFile) {
  const toml::table* t = top.subtable("world");
  if (!t) return;
  TableReader r(top.sink(), *t, "world");
  r.node("dimension");  // read by readDimension
  if (s.dimension == 3) {
    if (r.node("thickness"))
      r.error("thickness", "world.thickness does not apply in 3D: spheres have no thickness");
    r.vec3("gravity", s.gravity3, quantity::kAcceleration);
  } else {
    if (fromFile)
      noEffectWithFile(r, "thickness");
    else
      r.real("thickness", s.thickness, quantity::kLength, Bounds::positive());
    r.vec2("gravity", s.gravity, quantity::kAcceleration);
  }
  r.real("density_scale", s.densityScale, quantity::kNumber, Bounds::positive());
  r.integer("sort_interval", s.sortInterval);
  if (const toml::table* d = r.subtable("damping")) {
    TableReader q(r.sink(), *d, "world.damping");
    q.real("local", s.localDamping, quantity::kNumber, Bounds::range(0, 1, false, true));
    q.real("viscous", s.viscousDamping, quantity::kRate, Bounds::nonNegative());
    q.finish();
  }
  if (const toml::table* d = r.subtable("time_step")) {
    TableReader q(r.sink(), *d, "world.time_step");
    q.real("safety", s.timeStepSafety, quantity::kNumber, Bounds::range(0, 1, true, false));
    q.real("fixed", s.fixedTimeStep, quantity::kTime, Bounds::nonNegative());
    q.finish();
  }
  r.finish();
}

// "name" of an array-of-tables entry: required, not empty, unique.
bool readName(TableReader& q, std::string& name,
              std::vector<std::pair<std::string, const toml::node*>>& seen, std::string_view what) {
  if (!q.text("name", name, Need::Required)) return false;
  if (name.empty()) {
    q.error("name", fmt::format("{} name must not be empty", what));
    return false;
  }
  const auto prev =
      std::find_if(seen.begin(), seen.end(), [&](const auto& e) { return e.first == name; });
  if (prev != seen.end()) {
    q.error("name", fmt::format("{} '{}' is already defined at {}", what, shown(name),
                                positionOf(*prev->second)));
    return false;
  }
  seen.emplace_back(name, q.table().get("name"));
  return true;
}

void readMaterials(TableReader& top, ScenarioDef& s, std::vector<std::string>& names) {
  std::vector<std::pair<std::string, const toml::node*>> seen;
  std::size_t count = 0;
  forEachEntry(top, "material", [&](const toml::table& t, const std::string& path) {
    TableReader q(top.sink(), t, path);
    if (!withinLimit(q, path, count, kMaxMaterials, "material")) return;
    MaterialDef m;
    if (readName(q, m.name, seen, "material")) names.push_back(m.name);
    // Density of the discs, or of the packed assembly (its bulk density).
    q.real("density", m.density, quantity::kDensity, Bounds::positive());
    q.real("bulk_density", m.bulkDensity, quantity::kDensity, Bounds::positive());
    if (q.has("density") && q.has("bulk_density"))
      q.error("bulk_density",
              "give 'density' (of the discs) or 'bulk_density' (of the packed "
              "assembly), not both");
    const bool modulusFine =
        q.real("contact_modulus", m.contactModulus, quantity::kPressure, Bounds::nonNegative()) ||
        !q.has("contact_modulus");
    const bool stiffnessFine = q.real("contact_stiffness", m.contactStiffness, quantity::kStiffness,
                                      Bounds::nonNegative()) ||
                               !q.has("contact_stiffness");
    if (modulusFine && stiffnessFine) {
      if (m.contactModulus > 0 && m.contactStiffness > 0)
        q.error("contact_stiffness", "give 'contact_modulus' or 'contact_stiffness', not both");
      else if (!(m.contactModulus > 0) && !(m.contactStiffness > 0))
        q.error(q.has("contact_modulus") ? "contact_modulus" : "contact_stiffness",
                fmt::format("give 'contact_modulus' (Pa) or 'contact_stiffness' (N/m), > 0, {}",
                            q.where()));
    }
    q.real("stiffness_ratio", m.stiffnessRatio, quantity::kNumber, Bounds::positive());
    q.real("friction", m.friction, quantity::kNumber, Bounds::range(0, 10, false, false));
    // Per kelvin, a plain number: the [thermal] stage's radius change alpha R dT.
    q.real("thermal_expansion", m.thermalExpansion, quantity::kNumber,
           Bounds::range(-1e-3, 1e-3, false, false));
    q.finish();
    s.materials.push_back(std::move(m));
  });
  if (s.materials.empty() && (!top.has("material") || top.table().get("material")->is_array()))
    top.error("material", "no [[material]] is defined; a scenario needs at least one");
}

void readGroups(TableReader& top, ScenarioDef& s, const std::vector<std::string>& materials,
                std::vector<std::string>& names, bool fromCsv) {
  std::vector<std::pair<std::string, const toml::node*>> seen;
  const toml::table* rest = nullptr;  // the group without a region
  std::string restName;
  std::size_t count = 0;
  forEachEntry(top, "group", [&](const toml::table& t, const std::string& path) {
    TableReader q(top.sink(), t, path);
    if (!withinLimit(q, path, count, kMaxGroups, "group")) return;
    GroupDef g;
    g.at = q.position();
    g.regionAt = q.position("region");
    if (readName(q, g.name, seen, "group")) names.push_back(g.name);
    if (q.text("material", g.material, Need::Required))
      checkNames(q, "material", {g.material}, materials, "material", false);
    RegionDef region;
    Region3Def region3;
    if (fromCsv)
      q.notHere("region",
                "with specimen.kind = \"csv\" or \"lammps\" (the particle list gives each "
                "particle's group)");
    else if (s.dimension == 3 && readRegion3(q, "region", region3, Need::Optional))
      g.region3 = std::move(region3);
    else if (s.dimension == 2 && readRegion(q, "region", region, Need::Optional))
      g.region = std::move(region);
    if (!q.has("region") && !fromCsv) {
      if (rest)
        q.error("name", fmt::format("groups '{}' (at {}) and '{}' both have no region; only one "
                                    "group may take the rest of the specimen",
                                    restName, positionOf(*rest), g.name));
      rest = &t;
      restName = g.name;
    }
    q.finish();
    s.groups.push_back(std::move(g));
  });
  if (s.groups.empty() && (!top.has("group") || top.table().get("group")->is_array()))
    top.error("group", "no [[group]] is defined; a scenario needs at least one");
}

// A file of the specimen, relative to the scenario file that gives the key;
// stored absolute, so that formatScenario's output means the same file
// wherever it is written.
void readSpecimenPath(TableReader& r, const char* key, std::string& out, Need need,
                      std::string_view what) {
  const bool given = r.text(key, out, need);
  if (given && out.empty()) {
    r.error(key, fmt::format("specimen.{} is empty: name {}", key, what));
  } else if (given) {
    const toml::source_region& src = r.table().get(key)->source();
    fs::path p(out);
    if (p.is_relative() && src.path && *src.path != kCommandLine)
      p = fs::path(*src.path).parent_path() / p;
    std::error_code ec;
    p = fs::absolute(p, ec).lexically_normal();
    out = p.string();
    const fs::file_status status = fs::status(p, ec);
    if (status.type() == fs::file_type::not_found)
      r.error(key, fmt::format("specimen file '{}' does not exist", out));
    else if (!fs::is_regular_file(status))
      r.error(key, fmt::format("specimen file '{}' is not a regular file; {} is a plain file", out,
                               what));
  }
}

// The specimen kinds of each dimension, for the message on a kind of the other one.
const std::vector<std::string> kKinds2 = {"random", "hexagonal", "square", "file", "csv", "lammps"};
const std::vector<std::string> kKinds3 = {"random", "simple_cubic", "fcc", "hcp", "file"};

// False (with the error) when specimen.kind names a kind of the other dimension only.
bool kindOfThisDimension(TableReader& r, int dimension) {
  const toml::node* n = r.table().get("kind");
  const auto name = n ? n->value_exact<std::string>() : std::nullopt;
  if (!name) return true;
  const std::vector<std::string>& here = dimension == 3 ? kKinds3 : kKinds2;
  const std::vector<std::string>& there = dimension == 3 ? kKinds2 : kKinds3;
  if (std::find(here.begin(), here.end(), *name) != here.end() ||
      std::find(there.begin(), there.end(), *name) == there.end())
    return true;
  r.node("kind");
  std::string list;
  for (std::size_t i = 0; i < here.size(); ++i)
    list += fmt::format("{}'{}'", i == 0 ? "" : i + 1 == here.size() ? " or " : ", ", here[i]);
  r.error("kind", dimension == 3
                      ? fmt::format("specimen kind '{}' is a 2D kind; a 3D scenario "
                                    "(world.dimension = 3) takes {}",
                                    *name, list)
                      : fmt::format("specimen kind '{}' is a 3D kind (world.dimension = 3); a 2D "
                                    "scenario takes {}",
                                    *name, list));
  return false;
}

// [specimen] of a 3D scenario: a sphere packing, a lattice of spheres, or a
// saved sphere world (whose dimension the world file checks at load).
void readSpecimen3(TableReader& top, SpecimenDef& sp, bool microbond) {
  const toml::table* t = top.subtable("specimen", Need::Required);
  if (!t) return;
  TableReader r(top.sink(), *t, "specimen");
  sp.at = r.position();
  sp.regionAt = r.position("region");
  sp.fileAt = r.position("file");
  sp.porosity = 0.38;  // the 3D default
  using Kind = SpecimenDef::Kind;
  const std::vector<std::pair<std::string, Kind>> kinds = {{"random", Kind::Random},
                                                           {"simple_cubic", Kind::SimpleCubic},
                                                           {"fcc", Kind::Fcc},
                                                           {"hcp", Kind::Hcp},
                                                           {"file", Kind::File}};
  const bool hasKind =
      kindOfThisDimension(r, 3) && r.choice("kind", sp.kind, kinds, Need::Required);
  if (!hasKind) {
    // Without a valid kind the other keys cannot be judged; accept them quietly.
    for (const auto& [key, value] : *t) r.node(key.str());
    r.finish();
    return;
  }
  const bool random = sp.kind == Kind::Random;
  const bool lattice = sp.kind == Kind::SimpleCubic || sp.kind == Kind::Fcc || sp.kind == Kind::Hcp;
  const bool file = sp.kind == Kind::File;
  std::string kindName;
  for (const auto& [name, k] : kinds)
    if (k == sp.kind) kindName = name;
  const std::string notHere = fmt::format("to specimen kind '{}'", kindName);
  if (microbond)
    r.notHere("region", "with [microbond] (the microbond makes the specimen's region)");
  else if (random || lattice)
    readRegion3(r, "region", sp.region3, Need::Required);
  else
    r.notHere("region", notHere + " (the file gives the geometry)");
  if (random) {
    const bool lo = r.real("radius_min", sp.radiusMin, quantity::kLength, Bounds::positive()) ||
                    !r.has("radius_min");
    const bool hi = r.real("radius_max", sp.radiusMax, quantity::kLength, Bounds::positive()) ||
                    !r.has("radius_max");
    if (lo && hi && sp.radiusMin > sp.radiusMax)
      r.error(r.has("radius_min") ? "radius_min" : "radius_max",
              fmt::format("radius_min ({} m) is larger than radius_max ({} m)", sp.radiusMin,
                          sp.radiusMax));
    // The sphere packer's range (SpherePackParams::validate).
    r.real("porosity", sp.porosity, quantity::kNumber, Bounds::range(0.35, 0.7, false, false));
    std::int64_t seed = static_cast<std::int64_t>(sp.seed);
    if (r.integer("seed", seed, Bounds::nonNegative())) sp.seed = static_cast<std::uint64_t>(seed);
  } else {
    for (const char* k : {"radius_min", "radius_max", "porosity", "seed"})
      r.notHere(k, notHere + " (it is a key of kind 'random')");
  }
  if (lattice)
    r.real("radius", sp.radius, quantity::kLength, Bounds::positive(), Need::Required);
  else
    r.notHere("radius", notHere + " (it is a key of kinds 'simple_cubic', 'fcc' and 'hcp')");
  if (file) {
    readSpecimenPath(r, "file", sp.file, Need::Required, "a saved world (.dbw)");
    using Reorder = SpecimenDef::Reorder;
    r.choice("reorder", sp.reorder,
             std::vector<std::pair<std::string, Reorder>>{
                 {"auto", Reorder::Auto}, {"always", Reorder::Always}, {"never", Reorder::Never}},
             Need::Optional);
  } else {
    r.notHere("file", notHere + " (it is a key of kind 'file')");
    r.notHere("reorder", notHere + " (it is a key of kind 'file')");
  }
  for (const char* k : {"particles", "bonds", "max_overlap", "data", "atom_types", "bond_types"})
    r.notHere(k,
              "in a 3D scenario (world.dimension = 3): it is a key of the 2D kinds 'csv' and "
              "'lammps'");
  r.finish();
}

void readSpecimen(TableReader& top, SpecimenDef& sp) {
  const toml::table* t = top.subtable("specimen", Need::Required);
  if (!t) return;
  TableReader r(top.sink(), *t, "specimen");
  sp.at = r.position();
  sp.regionAt = r.position("region");
  sp.fileAt = r.position("file");
  using Kind = SpecimenDef::Kind;
  const std::vector<std::pair<std::string, Kind>> kinds = {
      {"random", Kind::Random}, {"hexagonal", Kind::Hexagonal},
      {"square", Kind::Square}, {"file", Kind::File},
      {"csv", Kind::Csv},       {"lammps", Kind::Lammps}};
  const bool hasKind =
      kindOfThisDimension(r, 2) && r.choice("kind", sp.kind, kinds, Need::Required);
  const bool random = !hasKind || sp.kind == Kind::Random;
  const bool lattice = !hasKind || sp.kind == Kind::Hexagonal || sp.kind == Kind::Square;
  const bool file = !hasKind || sp.kind == Kind::File;
  const bool csv = !hasKind || sp.kind == Kind::Csv;
  const bool lammps = !hasKind || sp.kind == Kind::Lammps;
  std::string kindName;
  for (const auto& [name, k] : kinds)
    if (k == sp.kind) kindName = name;
  const std::string notHere = fmt::format("to specimen kind '{}'", kindName);
  if (random || lattice) {
    readRegion(r, "region", sp.region, hasKind ? Need::Required : Need::Optional);
  } else {
    r.notHere("region", notHere + (csv && !lammps ? " (the particle list gives the geometry)"
                                                  : " (the file gives the geometry)"));
  }
  if (random) {
    const bool lo = r.real("radius_min", sp.radiusMin, quantity::kLength, Bounds::positive()) ||
                    !r.has("radius_min");
    const bool hi = r.real("radius_max", sp.radiusMax, quantity::kLength, Bounds::positive()) ||
                    !r.has("radius_max");
    if (lo && hi && sp.radiusMin > sp.radiusMax)
      r.error(r.has("radius_min") ? "radius_min" : "radius_max",
              fmt::format("radius_min ({} m) is larger than radius_max ({} m)", sp.radiusMin,
                          sp.radiusMax));
    // The packer's range (PackingParams::validate): looser is not a packing
    // the front can hold, denser not one it can reach.
    r.real("porosity", sp.porosity, quantity::kNumber, Bounds::range(0.05, 0.4, false, false));
    std::int64_t seed = static_cast<std::int64_t>(sp.seed);
    if (r.integer("seed", seed, Bounds::nonNegative())) sp.seed = static_cast<std::uint64_t>(seed);
  } else {
    for (const char* k : {"radius_min", "radius_max", "porosity", "seed"})
      r.notHere(k, notHere + " (it is a key of kind 'random')");
  }
  if (lattice)
    r.real("radius", sp.radius, quantity::kLength, Bounds::positive(),
           hasKind ? Need::Required : Need::Optional);
  else
    r.notHere("radius", notHere + " (it is a key of kinds 'hexagonal' and 'square')");
  auto path = [&](const char* key, std::string& out, Need need, std::string_view what) {
    readSpecimenPath(r, key, out, hasKind ? need : Need::Optional, what);
  };
  if (file)
    path("file", sp.file, Need::Required, "a saved specimen (.dbw)");
  else
    r.notHere("file", notHere + " (it is a key of kind 'file')");
  if (csv) {
    sp.particlesAt = r.position("particles");
    sp.bondsAt = r.position("bonds");
    path("particles", sp.particles, Need::Required, "a particle list (.csv)");
    path("bonds", sp.bonds, Need::Optional, "a bond list (.csv)");
  } else {
    for (const char* k : {"particles", "bonds"})
      r.notHere(k, notHere + " (it is a key of kind 'csv')");
  }
  if (file || csv || lammps) {
    using Reorder = SpecimenDef::Reorder;
    r.choice("reorder", sp.reorder,
             std::vector<std::pair<std::string, Reorder>>{
                 {"auto", Reorder::Auto}, {"always", Reorder::Always}, {"never", Reorder::Never}},
             Need::Optional);
  } else {
    r.notHere("reorder", notHere + " (it is a key of kinds 'file', 'csv' and 'lammps')");
  }
  if (csv || lammps)
    r.real("max_overlap", sp.maxOverlap, quantity::kNumber, Bounds::range(0, 1, false, true));
  else
    r.notHere("max_overlap", notHere + " (it is a key of kinds 'csv' and 'lammps')");
  if (lammps) {
    sp.dataAt = r.position("data");
    path("data", sp.data, Need::Required, "a LAMMPS data file");
    r.stringList("atom_types", sp.atomTypes);
    r.stringList("bond_types", sp.bondTypes);
  } else {
    for (const char* k : {"data", "atom_types", "bond_types"})
      r.notHere(k, notHere + " (it is a key of kind 'lammps')");
  }
  r.finish();
}

// `travel` is a condition of its own where the blade is the loading:
// [stop] may then be absent or empty.
void readStop(TableReader& top, StopDef& st, bool bladeTravelStops) {
  const toml::table* t = top.subtable("stop");
  if (!t) {
    if (!top.has("stop") && !bladeTravelStops)
      top.error("stop",
                "missing [stop]: give at least one of time, steps, displacement or "
                "force_drop_fraction");
    return;
  }
  TableReader r(top.sink(), *t, "stop");
  bool fine = true;
  fine &= r.real("time", st.time, quantity::kTime, Bounds::nonNegative()) || !r.has("time");
  fine &= r.integer("steps", st.steps) || !r.has("steps");
  fine &= r.real("displacement", st.displacement, quantity::kLength, Bounds::nonNegative()) ||
          !r.has("displacement");
  fine &= r.real("force_drop_fraction", st.forceDropFraction, quantity::kNumber,
                 Bounds::range(0, 1, false, true)) ||
          !r.has("force_drop_fraction");
  if (fine && !(st.time > 0) && st.steps <= 0 && !(st.displacement > 0) &&
      !(st.forceDropFraction > 0) && !bladeTravelStops)
    top.error("stop",
              "[stop] has no condition: give at least one of time, steps, displacement "
              "or force_drop_fraction (> 0)");
  r.finish();
}

// The blade's travel ends the run: stop.displacement defaults to it and may
// not exceed it (the blade would stop short of it).
void applyBladeTravel(TableReader& top, ScenarioDef& s) {
  if (!(s.stop.displacement > 0)) {
    s.stop.displacement = s.blade.travel;
    return;
  }
  if (s.stop.displacement <= s.blade.travel) return;
  const toml::table* t = top.subtable("stop");
  if (!t) return;
  TableReader r(top.sink(), *t, "stop");
  r.error("displacement", fmt::format("displacement {} m exceeds blade.travel {} m, the blade's "
                                      "whole travel; raise blade.travel or lower displacement",
                                      s.stop.displacement, s.blade.travel));
}

// [thermal]: the residual-stress stage before loading (3D only; the
// materials' thermal_expansion must be known, so not with a saved specimen).
void readThermal(TableReader& top, ScenarioDef& s, bool fromFile) {
  if (!top.has("thermal")) return;
  const toml::table* t = top.subtable("thermal");
  if (!t) return;
  ThermalDef& th = s.thermal;
  th.enabled = true;
  th.at = top.position("thermal");
  TableReader r(top.sink(), *t, "thermal");
  if (s.dimension != 3) {
    top.error("thermal",
              "[thermal] is available in 3D only (world.dimension = 3); a disc world has no "
              "thermal stage");
    return;
  }
  if (fromFile) {
    top.error("thermal",
              "[thermal] needs each group's material (its thermal_expansion), which a saved "
              "specimen (specimen.kind = \"file\") does not bring");
    return;
  }
  // delta_T in kelvin, a plain number: not zero, at most 1000 K either way.
  if (r.real("delta_T", th.deltaT, quantity::kNumber, Bounds::range(-1000, 1000, false, false),
             Need::Required) &&
      th.deltaT == 0)
    r.error("delta_T", "delta_T must not be 0 (leave [thermal] out for no thermal stage)");
  r.integer("increments", th.increments, Bounds::range(1, 1e6, false, false));
  r.integer("relax_steps", th.relaxSteps, Bounds::range(1, 1e9, false, false));
  r.real("kinetic_ratio", th.kineticRatio, quantity::kNumber, Bounds::range(0, 1, false, true));
  r.finish();
}

void readOutput(TableReader& top, OutputDef& o) {
  const toml::table* t = top.subtable("output");
  if (!t) return;
  TableReader r(top.sink(), *t, "output");
  r.integer("record_every", o.recordEvery);
  r.integer("vtu_every", o.vtuEvery);
  r.integer("checkpoint_every", o.checkpointEvery);
  r.real("checkpoint_minutes", o.checkpointMinutes, quantity::kNumber, Bounds::positive());
  r.realList("picture_at", o.pictureAt, quantity::kLength, Bounds::nonNegative());
  r.boolean("contact_network", o.contactNetwork);
  r.finish();
}

void readScenario(const toml::table& root, ScenarioDef& s, DiagnosticSink& sink) {
  TableReader r(sink, root, "");
  // The loader consumed every file's include list; one left is a --set.
  r.notHere("include", "in a --set override (includes are merged before overrides)");
  s.name = fs::path(s.file).stem().string();
  if (r.text("name", s.name) && (s.name.empty() || s.name == "." || s.name == ".." ||
                                 s.name.find_first_of("/\\") != std::string::npos))
    r.error("name", fmt::format("name '{}' must be a plain folder name (no '/' or '\\')", s.name));
  r.choice(
      "type", s.type,
      {{"generic", "generic"}, {"tension", "tension"}, {"microbond", "microbond"}, {"dcb", "dcb"}});
  // The dimension first: it decides the shapes, vectors and kinds below.
  s.dimension = readDimension(r, sink);
  // Then the specimen: a saved one (kind "file") brings its own particles,
  // materials, groups, bonds and thickness, and the scenario may not give them.
  const bool microbond3 = s.dimension == 3 && s.type == "microbond";
  if (!microbond3 && r.has("microbond"))
    r.error("microbond",
            "[microbond] needs type = \"microbond\" and world.dimension = 3 (the 2D "
            "microbond gives its regions and [blade])"),
        r.node("microbond");
  if (s.dimension == 3)
    readSpecimen3(r, s.specimen, microbond3);
  else
    readSpecimen(r, s.specimen);
  const toml::table* specimen = root.get_as<toml::table>("specimen");
  const toml::node* kind = specimen ? specimen->get("kind") : nullptr;
  const bool fromFile = kind && kind->value_exact<std::string>() == "file";
  readWorld(r, s, fromFile);
  std::vector<std::string> materials, groups;
  if (fromFile) {
    for (const char* key : {"material", "group", "bonds"}) noEffectWithFile(r, key);
    // The boundaries' group names are those of the file: set-up checks them.
    readBoundaries(r, namesOfTheSpecimenFile(), s);
  } else {
    readMaterials(r, s, materials);
    if (microbond3) {
      // The microbond makes its groups: "fibre" and "matrix".
      r.notHere("group", "with [microbond] (it makes the groups \"fibre\" and \"matrix\")");
      readMicrobond3(r, materials, s.microbond);
      groups = {"fibre", "matrix"};
    } else {
      readGroups(r, s, materials, groups,
                 kind && (kind->value_exact<std::string>() == "csv" ||
                          kind->value_exact<std::string>() == "lammps"));
    }
    readBonds(r, groups, s);
    readBoundaries(r, groups, s);
  }
  readWalls(r, s);
  if (s.dimension == 3 && !s.microbond.enabled && r.node("blade"))
    r.error("blade",
            "[blade] in 3D (world.dimension = 3) needs type = \"microbond\"; use [[wall]]s");
  else
    readBlade(r, s.blade);
  if (s.microbond.enabled && !s.blade.enabled)
    r.error(r.has("blade") ? "blade" : "microbond",
            "a 3D microbond needs its vise: give [blade] (enabled)");
  readLoading(r, s);
  const bool bladeLoads =
      s.blade.enabled && (s.loading.source.empty() || s.loading.source == "blade");
  readStop(r, s.stop, bladeLoads);
  if (bladeLoads) applyBladeTravel(r, s);
  readThermal(r, s, fromFile);
  readOutput(r, s.output);
  r.finish();
}

}  // namespace

ParseResult parseScenario(const std::string& path, const std::vector<std::string>& overrides,
                          const ParseOptions& options) {
  DiagnosticSink sink(path);
  ParseResult result;
  try {
    std::optional<toml::table> root = loadScenarioTree(path, sink, options.allowIncludes);
    if (root) {
      applyOverrides(*root, overrides, sink);
      ScenarioDef s;
      s.file = path;
      readScenario(*root, s, sink);
      if (sink.empty()) result.scenario = std::move(s);
    }
  } catch (const std::exception& e) {
    sink.add(Diagnostic{path, 0, 0, "", fmt::format("internal error while parsing: {}", e.what())});
  }
  result.errors = std::move(sink.list());
  if (!result.errors.empty()) result.scenario.reset();
  return result;
}

std::string formatDiagnostic(const Diagnostic& d) {
  std::string out = fmt::format("{}:{}:{}: ", d.file, d.line, d.column);
  if (!d.key.empty()) out += d.key + ": ";
  return out + d.message;
}

}  // namespace debond
