// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// libFuzzer target over the readers of specimens made elsewhere: each input
// is parsed as a particle list (CSV), as a bond list against a fixed list
// of five particles (those of the seeds, fuzz/seeds/), and as a LAMMPS data
// file. A list that parses must
// format to text that parses back to the same rows; any crash, sanitizer
// report or round-trip mismatch is a finding.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "specimen/specimen_csv.h"
#include "specimen/specimen_lammps.h"

namespace {

using namespace debond;

CsvReadOptions options() {
  CsvReadOptions o;
  o.groups = {"fibre", "matrix"};
  o.maxRows = 100000;
  return o;
}

const CsvParticles& fiveParticles() {
  static const CsvParticles p = parseParticlesCsv(
      "x,y,radius,group\n0,0,1e-6,fibre\n2e-6,0,1e-6,fibre\n4e-6,0,1e-6,fibre\n"
      "1e-6,1.7320508075688772e-6,1e-6,matrix\n3e-6,1.7320508075688772e-6,1e-6,matrix\n",
      "fixed", options());
  if (!p.errors.empty()) std::abort();
  return p;
}

bool sameRows(const CsvParticles& a, const CsvParticles& b) {
  if (a.rows.size() != b.rows.size()) return false;
  for (std::size_t k = 0; k < a.rows.size(); ++k) {
    const CsvParticle &p = a.rows[k], &q = b.rows[k];
    if (p.tag != q.tag || p.group != q.group || p.radius != q.radius || p.pos.x != q.pos.x ||
        p.pos.y != q.pos.y || p.vel.x != q.vel.x || p.vel.y != q.vel.y || p.spin != q.spin)
      return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const CsvParticles particles = parseParticlesCsv(text, "input.csv", options());
  if (particles.errors.empty()) {
    const CsvParticles back =
        parseParticlesCsv(formatParticlesCsv(particles.rows), "formatted.csv", options());
    if (!back.errors.empty() || !sameRows(particles, back)) std::abort();
  }
  const CsvBonds bonds = parseBondsCsv(text, "bonds.csv", fiveParticles());
  if (bonds.errors.empty()) {
    const CsvBonds back =
        parseBondsCsv(formatBondsCsv(bonds.rows), "formatted.csv", fiveParticles());
    if (!back.errors.empty() || back.rows.size() != bonds.rows.size()) std::abort();
  }
  LammpsReadOptions lammps;
  lammps.csv = options();
  lammps.atomTypes = {"fibre", "matrix"};
  lammps.bondTypes = {"fibre", "interface", "matrix"};
  const LammpsData d = parseLammpsData(text, "input.data", lammps);
  (void)d;
  return 0;
}
