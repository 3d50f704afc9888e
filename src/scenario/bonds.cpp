// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// [bonds] and its [[bonds.rule]] entries: which pair of groups gets which
// bond model with which parameters (docs/models.md section 4), optionally only
// where the pair's contact point lies in a region. Each model has its
// own keys, with the units its law uses: strengths are forces (N) for
// contact_bond and softening_bond but stresses (Pa) for parallel_bond, and
// `stiffness` is N/m except for parallel_bond (Pa/m). A key of another model
// is an error naming the model it belongs to. Alternatives that the laws
// take in one of two forms (modulus or stiffness, strength or stress,
// max_plastic_disp or fracture_energy) must be given exactly once; a value of
// 0 counts as not given, as in the laws' own validate().
#include <fmt/format.h>

#include <algorithm>

#include "laws/law_table.h"
#include "scenario/sections.h"

namespace debond {

namespace {

constexpr std::string_view kContact = "contact_bond";
constexpr std::string_view kParallel = "parallel_bond";
constexpr std::string_view kSoftening = "softening_bond";
static_assert(ContactBond::kName == kContact && ParallelBond::kName == kParallel &&
              SofteningBond::kName == kSoftening);

// The keys that only some models have, with the models that have them.
struct ModelKey {
  std::string_view key;
  std::vector<std::string_view> models;
};
const std::vector<ModelKey> kModelKeys = {
    {"tensile_strength", {kContact, kParallel, kSoftening}},
    {"shear_strength", {kContact, kParallel, kSoftening}},
    {"tensile_stress", {kSoftening}},
    {"shear_stress", {kSoftening}},
    {"max_plastic_disp", {kSoftening}},
    {"fracture_energy", {kSoftening}},
    {"cohesion", {kParallel}},
    {"friction_angle_deg", {kParallel}},
    {"radius_multiplier", {kParallel}},
    {"moment_factor", {kParallel}},
};

// Exactly one of two alternatives must be > 0 (both already read, valid or not).
void exactlyOne(TableReader& r, std::string_view a, Real va, std::string_view b, Real vb,
                std::string_view unitA, std::string_view unitB) {
  if (va > 0 && vb > 0)
    r.error(b, fmt::format("give '{}' or '{}', not both", a, b));
  else if (!(va > 0) && !(vb > 0) && !r.has(a) && !r.has(b))
    r.error(a, fmt::format("missing '{}' ({}) or '{}' ({}) {}", a, unitA, b, unitB, r.where()));
  else if (!(va > 0) && !(vb > 0))
    r.error(r.has(a) ? a : b, fmt::format("one of '{}' or '{}' must be > 0", a, b));
}

void readRule(TableReader& r, const std::vector<std::string>& groups, BondDef& d) {
  const std::vector<std::pair<std::string, std::string>> models = {
      {std::string(kContact), std::string(kContact)},
      {std::string(kParallel), std::string(kParallel)},
      {std::string(kSoftening), std::string(kSoftening)}};
  std::vector<std::string> pair;
  if (r.stringList("groups", pair, Need::Required)) {
    if (pair.size() != 2)
      r.error("groups",
              fmt::format("expected two group names [\"a\", \"b\"], got {}", pair.size()));
    else if (checkNames(r, "groups", pair, groups, "group", true)) {
      d.groupA = pair[0];
      d.groupB = pair[1];
    }
  }
  const bool hasModel = r.choice("model", d.model, models, Need::Required);
  // Any model: only pairs whose contact point lies in the region are bonded.
  RegionDef region;
  if (readRegion(r, "region", region, Need::Optional)) d.region = std::move(region);
  // The default label: the group's name within one group, "interface" between two.
  if (r.text("kind", d.kind)) {
    if (d.kind.empty()) r.error("kind", "kind must not be empty");
  } else if (!d.groupA.empty()) {
    d.kind = d.groupA == d.groupB && d.groupA != "*" ? d.groupA
             : d.groupA == "*" || d.groupB == "*"    ? "bond"
                                                     : "interface";
  }
  if (!hasModel) {
    // Without a model the keys cannot be judged; accept them quietly.
    for (const char* k : {"modulus", "stiffness", "shear_stiffness", "stiffness_ratio"}) r.node(k);
    for (const ModelKey& k : kModelKeys) r.node(k.key);
    return;
  }
  const std::string_view m = d.model;
  for (const ModelKey& k : kModelKeys)
    if (std::find(k.models.begin(), k.models.end(), m) == k.models.end())
      r.notHere(k.key, fmt::format("to model '{}' (it is a key of {})", m, k.models.front()));

  const bool parallel = m == kParallel;
  const QuantityKind& stiffness = parallel ? quantity::kStiffnessPerArea : quantity::kStiffness;
  const QuantityKind& strength = parallel ? quantity::kPressure : quantity::kForce;
  // True when the key is absent or valid: only then are combinations judged.
  const auto fine = [&r](bool valid, std::string_view key) { return valid || !r.has(key); };
  if (fine(r.real("modulus", d.modulus, quantity::kPressure, Bounds::nonNegative()), "modulus") &
      fine(r.real("stiffness", d.stiffness, stiffness, Bounds::nonNegative()), "stiffness"))
    exactlyOne(r, "modulus", d.modulus, "stiffness", d.stiffness, "Pa", stiffness.unit);
  r.real("shear_stiffness", d.shearStiffness, stiffness, Bounds::nonNegative());
  r.real("stiffness_ratio", d.stiffnessRatio, quantity::kNumber, Bounds::positive());

  if (m == kContact) {
    r.real("tensile_strength", d.tensileStrength, strength, Bounds::positive(), Need::Required);
    r.real("shear_strength", d.shearStrength, strength, Bounds::positive(), Need::Required);
  } else if (parallel) {
    const std::string_view hint = "; parallel_bond strengths are stresses";
    r.real("tensile_strength", d.tensileStrength, strength, Bounds::positive(), Need::Required,
           hint);
    if (fine(r.real("shear_strength", d.shearStrength, strength, Bounds::nonNegative(),
                    Need::Optional, hint),
             "shear_strength") &
        fine(r.real("cohesion", d.cohesion, quantity::kPressure, Bounds::nonNegative()),
             "cohesion"))
      exactlyOne(r, "shear_strength", d.shearStrength, "cohesion", d.cohesion, "Pa", "Pa");
    if (r.real("friction_angle_deg", d.frictionAngle, quantity::kAngleDeg,
               Bounds::range(0, kPi / 2, false, true)) &&
        !(d.cohesion > 0))
      r.error("friction_angle_deg",
              "friction_angle_deg needs 'cohesion' (it sets tau_c = c - "
              "sigma_n tan(phi))");
    r.real("radius_multiplier", d.radiusMultiplier, quantity::kNumber, Bounds::positive());
    r.real("moment_factor", d.momentFactor, quantity::kNumber, Bounds::range(0, 1, false, false));
  } else {
    const auto pairOf = [&](std::string_view a, Real& va, const QuantityKind& ka,
                            std::string_view b, Real& vb, const QuantityKind& kb,
                            std::string_view hint) {
      if (fine(r.real(a, va, ka, Bounds::nonNegative(), Need::Optional, hint), a) &
          fine(r.real(b, vb, kb, Bounds::nonNegative()), b))
        exactlyOne(r, a, va, b, vb, ka.unit, kb.unit);
    };
    pairOf("tensile_strength", d.tensileStrength, strength, "tensile_stress", d.tensileStress,
           quantity::kPressure, "; for a stress use 'tensile_stress'");
    pairOf("shear_strength", d.shearStrength, strength, "shear_stress", d.shearStress,
           quantity::kPressure, "; for a stress use 'shear_stress'");
    pairOf("max_plastic_disp", d.maxPlasticDisp, quantity::kLength, "fracture_energy",
           d.fractureEnergy, quantity::kEnergyPerArea, {});
  }
}

}  // namespace

void readBonds(TableReader& top, const std::vector<std::string>& groups, ScenarioDef& s) {
  const toml::table* t = top.subtable("bonds");
  if (!t) return;
  TableReader r(top.sink(), *t, top.keyPath("bonds"));
  r.real("gap_tolerance", s.bondGapTolerance, quantity::kLength, Bounds::nonNegative());
  std::vector<std::pair<std::string, const toml::node*>> seen;  // sorted pair -> its groups node
  forEachEntry(r, "rule", [&](const toml::table& entry, const std::string& path) {
    TableReader q(r.sink(), entry, path);
    BondDef d;
    d.at = q.position();
    readRule(q, groups, d);
    q.finish();
    if (!d.groupA.empty()) {
      const std::string id = std::min(d.groupA, d.groupB) + "|" + std::max(d.groupA, d.groupB);
      const auto prev =
          std::find_if(seen.begin(), seen.end(), [&](const auto& e) { return e.first == id; });
      if (prev != seen.end())
        q.error("groups", fmt::format("a rule for groups ('{}', '{}') is already given at {}",
                                      d.groupA, d.groupB, positionOf(*prev->second)));
      else
        seen.emplace_back(id, entry.get("groups"));
    }
    s.bonds.push_back(std::move(d));
  });
  r.finish();
}

}  // namespace debond
