// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// A particle list in a scattered order (as another code may write it) is
// re-sorted along a Hilbert curve at set-up, once, when it holds more than a
// few thousand particles; the particles keep their tags, positions and
// groups. An ordered list, or specimen.reorder = "never", is left as it is.
#include <algorithm>
#include <random>
#include <sstream>

#include "exchange_fixture.h"

namespace debond {
namespace {

using namespace exchange_test;

struct Disc {
  double x, y;
  const char* group;
};

/// A hexagonal lattice of 1 um discs, 72 x 70 = 5040, glass below, epoxy above.
std::vector<Disc> lattice() {
  std::vector<Disc> d;
  for (int row = 0; row < 70; ++row)
    for (int col = 0; col < 72; ++col)
      d.push_back({2e-6 * col + (row % 2 ? 1e-6 : 0), std::sqrt(3.0) * 1e-6 * row,
                   row < 35 ? "fibre" : "matrix"});
  return d;
}

std::string csvOf(const std::vector<Disc>& discs, const std::vector<std::size_t>& order) {
  std::ostringstream o;
  o.precision(17);
  o << "x,y,radius,group,tag\n";
  for (std::size_t k : order)
    o << discs[k].x << ',' << discs[k].y << ",1e-6," << discs[k].group << ',' << k << '\n';
  return o.str();
}

bool mentionsReorder(const BuildResult& b) {
  return std::any_of(b.notes.begin(), b.notes.end(), [](const std::string& n) {
    return n.find("re-ordered") != std::string::npos;
  });
}

TEST_F(Exchange, AScatteredListIsReorderedOnceKeepingEveryParticleByTag) {
  const std::vector<Disc> discs = lattice();
  std::vector<std::size_t> order(discs.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  write("ordered.csv", csvOf(discs, order));
  std::mt19937 rng(7);
  std::shuffle(order.begin(), order.end(), rng);
  // Rows shuffled but tags in the lattice's order: debond numbers the
  // particles by tag, so this one is not scattered.
  write("rows-shuffled.csv", csvOf(discs, order));

  // Tags given in a shuffled order of space: scattered.
  std::vector<std::size_t> byTag(discs.size());
  for (std::size_t k = 0; k < order.size(); ++k) byTag[k] = order[k];
  std::ostringstream shuffledTags;
  shuffledTags.precision(17);
  shuffledTags << "x,y,radius,group,tag\n";
  for (std::size_t t = 0; t < discs.size(); ++t) {
    const Disc& d = discs[byTag[t]];
    shuffledTags << d.x << ',' << d.y << ",1e-6," << d.group << ',' << t << '\n';
  }
  write("shuffled.csv", shuffledTags.str());

  for (const char* file : {"ordered.csv", "rows-shuffled.csv"}) {
    const BuildResult ordered = build(std::string(file) + ".toml",
                                      csvScenario("particles = \"" + std::string(file) + "\"\n"));
    EXPECT_FALSE(mentionsReorder(ordered)) << file;
    EXPECT_LT(orderScatter(ordered.world), 1.0 / 16) << file;
  }

  const BuildResult kept =
      build("b.toml", csvScenario("particles = \"shuffled.csv\"\nreorder = \"never\"\n"));
  EXPECT_FALSE(mentionsReorder(kept));
  EXPECT_GT(orderScatter(kept.world), 0.2) << "a shuffled order is scattered";

  const BuildResult sorted = build("c.toml", csvScenario("particles = \"shuffled.csv\"\n"));
  EXPECT_TRUE(mentionsReorder(sorted));
  EXPECT_LT(orderScatter(sorted.world), 1.0 / 16);
  // Every particle keeps its tag, position, radius and group.
  const ParticleStore& P = sorted.world.particles;
  const ParticleStore& Q = kept.world.particles;
  ASSERT_EQ(P.size(), discs.size());
  for (std::uint32_t t = 0; t < P.size(); ++t) {
    const std::uint32_t p = P.indexOf(t), q = Q.indexOf(t);
    EXPECT_EQ(P.pos[p].x, Q.pos[q].x);
    EXPECT_EQ(P.pos[p].y, Q.pos[q].y);
    EXPECT_EQ(P.radius[p], Q.radius[q]);
    EXPECT_EQ(P.group[p], Q.group[q]);
  }
  // The same bonds, by their particles' tags.
  auto bondTags = [](const World& w) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> b;
    forEachStore(w.bonds, [&](const auto& s) {
      for (std::size_t k = 0; k < s.size(); ++k)
        b.emplace_back(std::min(s.tagI[k], s.tagJ[k]), std::max(s.tagI[k], s.tagJ[k]));
    });
    std::sort(b.begin(), b.end());
    return b;
  };
  EXPECT_EQ(bondTags(sorted.world), bondTags(kept.world));
  EXPECT_GT(bondTags(sorted.world).size(), 2 * discs.size());
}

}  // namespace
}  // namespace debond
