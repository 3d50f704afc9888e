// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// [bonds] and its [[bonds.rule]] entries: which pair of groups gets which
// bond model with which parameters (docs/models.md section 4), optionally only
// where the pair's contact point lies in a region. Each model's keys, their
// units, ranges and alternatives are the law's own (its Params::keys, read
// by scenario/bond_keys.h): strengths are forces (N) for contact_bond and
// softening_bond but stresses (Pa) for parallel_bond, and `stiffness` is N/m
// except for parallel_bond (Pa/m). A key of another model is an error naming
// the model it belongs to.
#include <fmt/format.h>

#include <algorithm>

#include "scenario/bond_keys.h"
#include "scenario/sections.h"

namespace debond {

namespace {

void readRule(TableReader& r, const std::vector<std::string>& groups, BondDef& d, int dimension) {
  static const std::vector<std::pair<std::string, std::string>> models =
      bondModelChoices<BondModels>();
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
  Region3Def region3;
  if (dimension == 3 && readRegion3(r, "region", region3, Need::Optional))
    d.region3 = std::move(region3);
  else if (dimension == 2 && readRegion(r, "region", region, Need::Optional))
    d.region = std::move(region);
  // The default label: the group's name within one group, "interface" between two.
  if (r.text("kind", d.kind)) {
    if (d.kind.empty()) r.error("kind", "kind must not be empty");
  } else if (!d.groupA.empty()) {
    d.kind = d.groupA == d.groupB && d.groupA != "*" ? d.groupA
             : d.groupA == "*" || d.groupB == "*"    ? "bond"
                                                     : "interface";
  }
  readBondLawKeys<BondModels>(r, hasModel ? std::string_view(d.model) : std::string_view(),
                              d.params);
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
    readRule(q, groups, d, s.dimension);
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
