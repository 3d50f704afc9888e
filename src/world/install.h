// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Bond installation (docs/models.md sections 4 and 5): bonds between all pairs of
// chosen particles closer than a gap tolerance, or between explicit pairs,
// with the model and parameters picked by the pair of particle groups (for
// the microbond specimen: fibre-fibre parallel bond, matrix-matrix and
// fibre-matrix contact softening). Every bond starts with zero force at the
// current separation, so a bonded assembly starts stress-free.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "world/world.h"

namespace debond {

/// Which bond joins a pair of groups. kAnyGroup matches every group.
struct BondRule {
  static constexpr std::int32_t kAnyGroup = -1;
  std::int32_t groupA = kAnyGroup;
  std::int32_t groupB = kAnyGroup;
  std::string kind;  ///< label for counts and pictures (e.g. "interface")
  BondParams params;
  /// Where the rule applies: true for the contact points (unit: m) it bonds;
  /// empty = everywhere. A pair it rejects is left to the next rule.
  std::function<bool(Vec2)> where = {};

  bool matches(std::int32_t a, std::int32_t b) const {
    const auto ok = [](std::int32_t want, std::int32_t g) {
      return want == kAnyGroup || want == g;
    };
    return (ok(groupA, a) && ok(groupB, b)) || (ok(groupA, b) && ok(groupB, a));
  }
};

struct InstallReport {
  std::size_t created = 0;           ///< bonds made
  std::vector<std::size_t> perRule;  ///< bonds made by each rule
  std::size_t unmatched = 0;         ///< close pairs that no rule covered
};

/// Bond every pair of particles in `subset` (all particles when empty) whose
/// gap |x_j - x_i| - R_i - R_j is below `gapTolerance` (unit: m), with the
/// first rule that matches its groups and whose `where` accepts the pair's
/// contact point (docs/models.md section 1). Pairs already bonded are skipped.
/// Contact point x_c = x_i + (R_i - U^n / 2) n of a pair, where a bond rule's
/// region is tested (docs/models.md section 1).
Vec2 pairContactPoint(const ParticleStore& P, std::uint32_t i, std::uint32_t j);

InstallReport installBonds(World& w, std::span<const BondRule> rules, Real gapTolerance,
                           std::span<const std::uint32_t> subset = {});

/// Bond one explicit pair of particle indices with the given rule's model.
void installBond(World& w, std::uint32_t i, std::uint32_t j, const BondRule& rule);

}  // namespace debond
