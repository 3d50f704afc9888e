// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The sphere engine benchmark (World3). A scene is built, warmed up, then
// timed over a number of steps; the program prints spheres, steps, seconds,
// ns per particle-step (median of the repeats), the bytes per particle of the
// world's arrays (the capacity of every vector World3 holds, over N; the
// cell grid's private arrays are not counted; "used": their size instead)
// and the peak RSS per particle, the interactions per particle, the process
// CPU time per particle-step (less sensitive than the wall time to other
// work on a shared machine; on two threads it includes the waits), the
// contact candidates per particle and the neighbour rebuilds of the timed
// steps, and can append CSV rows.
//   B1-3D: bonded tension. Equal spheres (R = 1.25 um, 2540 kg/m^3) on a
//          simple cubic lattice, a bar about ten times as long (z) as it is
//          wide; every touching pair parallel-bonded (E = 60 GPa, kratio
//          2.5, unbreakable) beside the linear contact the engine keeps for
//          it; the bottom layer held, the top layer pulled up at 0.1 m/s.
//   B2-3D: granular. Spheres of radii uniform in [0.99, 1.01] mm
//          (2500 kg/m^3) on a face-centred cubic lattice of nearest-neighbour
//          distance 2 mm, so about half of the touching pairs start slightly
//          overlapped; a box of five planes (floor and four sides, open
//          top), gravity, linear springs kn = ks = 1e4 N/m, friction 0.5,
//          local damping 0.3. The pack relaxes and settles under gravity.
// --lammps DIR writes the B2-3D specimen (positions, radii, box, dt, springs)
// as a LAMMPS data file and a variable file for bench/lammps3d/in.b2.
#include <fmt/format.h>
#include <omp.h>
#include <sys/resource.h>
#include <time.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "world/world3.h"

using namespace debond;

namespace {

// B2-3D constants, shared with the LAMMPS deck through writeLammps.
constexpr Real kGrainRadius = 1e-3;    // mean radius (unit: m)
constexpr Real kGrainSpread = 0.01;    // radii uniform in R (1 +- spread)
constexpr Real kGrainDensity = 2500;   // (unit: kg/m^3)
constexpr Real kGrainStiffness = 1e4;  // kn = ks (unit: N/m)
constexpr Real kGrainFriction = 0.5;   //
constexpr Real kGrainDamping = 0.3;    // PFC local damping
constexpr Real kGravity = 9.81;        // (unit: m/s^2)
constexpr Real kGrainDtFactor = 0.1;   // dt = factor sqrt(m_min / kn)

/// A small deterministic generator (the same radii on every platform).
struct SplitMix {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  Real uniform() { return Real(next() >> 11) * 0x1.0p-53; }
};

struct Box {
  Vec3 hi;  // the box is [0, hi.x] x [0, hi.y] x [0, inf): floor and four sides
};

void addPlaneWall(World3& w, const std::string& name, Vec3 point, Vec3 normal,
                  const LinearContactParams& law) {
  Wall3 wall;
  wall.name = name;
  addPlane3(wall, point, normal);
  wall.contact = law;
  w.walls.push_back(std::move(wall));
}

World3 granularBox3(std::size_t n, Box& box) {
  World3 w;
  w.group("grain");
  LinearContactParams law;
  law.normalStiffness = kGrainStiffness;
  law.stiffnessRatio = 1;
  law.friction = kGrainFriction;
  w.setContactLawAll(law);
  // FCC: points (i, j, k) * a/2 with i + j + k even, a = d sqrt(2).
  const Real d = 2 * kGrainRadius, h = d / std::sqrt(2.0);
  const auto m = static_cast<std::size_t>(std::lround(std::cbrt(Real(n) / 4)));
  const std::size_t side = 2 * std::max<std::size_t>(m, 1);  // points per row
  SplitMix rng{12345};
  for (std::size_t k = 0; w.particles.size() < n; ++k)
    for (std::size_t j = 0; j < side && w.particles.size() < n; ++j)
      for (std::size_t i = 0; i < side && w.particles.size() < n; ++i) {
        if ((i + j + k) % 2) continue;
        const Real r = kGrainRadius * (1 + kGrainSpread * (2 * rng.uniform() - 1));
        w.particles.add(
            {kGrainRadius + Real(i) * h, kGrainRadius + Real(j) * h, kGrainRadius + Real(k) * h}, r,
            kGrainDensity, 1, 0);
      }
  const Real width = 2 * kGrainRadius + Real(side - 1) * h;
  box.hi = {width, width, 0};
  addPlaneWall(w, "floor", {0, 0, 0}, {0, 0, 1}, law);
  addPlaneWall(w, "x0", {0, 0, 0}, {1, 0, 0}, law);
  addPlaneWall(w, "x1", {width, 0, 0}, {-1, 0, 0}, law);
  addPlaneWall(w, "y0", {0, 0, 0}, {0, 1, 0}, law);
  addPlaneWall(w, "y1", {0, width, 0}, {0, -1, 0}, law);
  Real mMin = w.particles.mass[0];
  for (Real mass : w.particles.mass) mMin = std::min(mMin, mass);
  w.settings.fixedTimeStep = kGrainDtFactor * std::sqrt(mMin / kGrainStiffness);
  w.settings.gravity = {0, 0, -kGravity};
  w.settings.localDamping = kGrainDamping;
  return w;
}

World3 bondedBar3(std::size_t n) {
  World3 w;
  w.group("glass");
  const Real r = 1.25e-6, density = 2540, pullSpeed = 0.1;
  LinearContactParams law;
  law.modulus = 60e9;
  law.stiffnessRatio = 2.5;
  law.friction = 0.5;
  w.setContactLawAll(law);
  // s x s x nz, nz about 10 s.
  const auto s = std::max<std::size_t>(2, std::size_t(std::lround(std::cbrt(Real(n) / 10))));
  const auto nz = std::max<std::size_t>(2, std::size_t(std::lround(Real(n) / Real(s * s))));
  auto tagOf = [&](std::size_t i, std::size_t j, std::size_t k) {
    return static_cast<std::uint32_t>((k * s + j) * s + i);
  };
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < s; ++j)
      for (std::size_t i = 0; i < s; ++i)
        w.particles.add({2 * r * Real(i), 2 * r * Real(j), 2 * r * Real(k)}, r, density, 1, 0);
  ParallelBond::Params pb;
  pb.modulus = 60e9;
  pb.stiffnessRatio = 2.5;
  pb.tensileStrength = 1e12;  // unbreakable: the benchmark measures steady cost
  pb.shearStrength = 1e12;
  const BondKindId kind = w.bondKind("glass");
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < s; ++j)
      for (std::size_t i = 0; i < s; ++i) {
        const std::uint32_t t = tagOf(i, j, k);
        if (i + 1 < s) w.addBond<ParallelBond3>(t, tagOf(i + 1, j, k), pb, kind);
        if (j + 1 < s) w.addBond<ParallelBond3>(t, tagOf(i, j + 1, k), pb, kind);
        if (k + 1 < nz) w.addBond<ParallelBond3>(t, tagOf(i, j, k + 1), pb, kind);
      }
  const std::uint8_t all = kFixVx | kFixVy | kFixVz | kFixWx | kFixWy | kFixWz;
  for (std::size_t j = 0; j < s; ++j)
    for (std::size_t i = 0; i < s; ++i) {
      for (std::size_t k : {std::size_t{0}, nz - 1}) {
        const std::uint32_t p = w.particles.indexOf(tagOf(i, j, k));
        w.particles.fixity[p] = all;
        w.particles.fixedVel[p] = {0, 0, k == 0 ? 0 : pullSpeed};
        w.particles.vel[p] = w.particles.fixedVel[p];
      }
    }
  w.settings.localDamping = 0;
  return w;
}

bool g_used = false;  // worldBytes: size() instead of capacity()

template <class T>
std::size_t bytesOf(const std::vector<T>& v) {
  return (g_used ? v.size() : v.capacity()) * sizeof(T);
}

/// The capacity (used: the size) of every vector the world holds (the cell
/// grid's private arrays excepted), in bytes.
std::size_t worldBytes(const World3& w, bool used) {
  g_used = used;
  const ParticleStore3& P = w.particles;
  std::size_t b = bytesOf(P.pos) + bytesOf(P.vel) + bytesOf(P.spin) + bytesOf(P.angle) +
                  bytesOf(P.force) + bytesOf(P.moment) + bytesOf(P.radius) + bytesOf(P.mass) +
                  bytesOf(P.inertia) + bytesOf(P.invMass) + bytesOf(P.invInertia) +
                  bytesOf(P.fixity) + bytesOf(P.fixedVel) + bytesOf(P.fixedSpin) +
                  bytesOf(P.appliedForce) + bytesOf(P.appliedMoment) + bytesOf(P.group) +
                  bytesOf(P.tag) + bytesOf(P.tagToIndex);
  const ContactStore3& C = w.contacts;
  b += bytesOf(C.pair) + bytesOf(C.shear) + bytesOf(C.normal) + bytesOf(C.kn) + bytesOf(C.ks) +
       bytesOf(C.mu);
  const WallContactStore3& K = w.wallContacts;
  b += bytesOf(K.candidate) + bytesOf(K.shear) + bytesOf(K.normal) + bytesOf(K.kn) + bytesOf(K.ks) +
       bytesOf(K.mu);
  forEachStore(w.bonds, [&](const auto& s) {
    b += bytesOf(s.tagI) + bytesOf(s.tagJ) + bytesOf(s.i) + bytesOf(s.j) + bytesOf(s.coeffs) +
         bytesOf(s.state) + bytesOf(s.kind);
  });
  for (const Wall3& wall : w.walls)
    b += bytesOf(wall.facets) + bytesOf(wall.vertices) + bytesOf(wall.edgeInward) +
         bytesOf(wall.neighbours);
  b += bytesOf(w.posAtRebuild) + bytesOf(w.wallDispAtRebuild) + bytesOf(w.records) +
       bytesOf(w.incidenceStart) + bytesOf(w.incidence) + bytesOf(w.nearScratch) +
       bytesOf(w.blockScratch);
  return b;
}

/// Interactions per particle: touching sphere pairs and wall contacts, and
/// bonds; and all the records a step evaluates.
struct Interactions {
  double touching = 0, bonds = 0, records = 0;
  double candidates = 0;  // sphere-sphere contact candidates per particle
};

Interactions interactionsOf(const World3& w) {
  const ParticleStore3& P = w.particles;
  std::size_t touching = 0;
  for (std::size_t c = 0; c < w.contacts.size(); ++c) {
    const auto [i, j] = w.contacts.pair[c];
    const Real reach = P.radius[i] + P.radius[j];
    if (lengthSq(P.pos[j] - P.pos[i]) < reach * reach) ++touching;
  }
  for (std::size_t c = 0; c < w.wallContacts.size(); ++c) {
    const WallCandidate3& k = w.wallContacts.candidate[c];
    WallPoint3 at;
    if (wallContactPoint3(w.walls[k.wall], k.facet, P.pos[k.sphere], at) &&
        at.distance < P.radius[k.sphere])
      ++touching;
  }
  std::size_t bonds = 0;
  forEachStore(w.bonds, [&](const auto& s) { bonds += s.size(); });
  const double n = double(P.size());
  return {double(touching) / n, double(bonds) / n, double(w.records.size()) / n,
          double(w.contacts.size()) / n};
}

double peakRssBytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1024.0 * static_cast<double>(u.ru_maxrss);  // Linux reports KiB
}

World3 makeCase(const std::string& name, std::size_t n) {
  Box box;
  if (name == "B2") return granularBox3(n, box);
  return bondedBar3(n);
}

/// The B2-3D specimen for LAMMPS: DIR/b2.data (atom_style sphere: id type
/// diameter density x y z) and DIR/b2.vars (the time step, the springs, the
/// skin and the box, as LAMMPS variables).
void writeLammps(const std::string& dir, std::size_t n) {
  Box box;
  const World3 w = granularBox3(n, box);
  const ParticleStore3& P = w.particles;
  Real zTop = 0, rMin = P.radius[0];
  for (std::size_t p = 0; p < P.size(); ++p) {
    zTop = std::max(zTop, P.pos[p].z + P.radius[p]);
    rMin = std::min(rMin, P.radius[p]);
  }
  const Real zHi = 3 * zTop;  // the open top: room to rise
  std::FILE* f = std::fopen((dir + "/b2.data").c_str(), "w");
  if (!f) {
    fmt::print(stderr, "bench3d: cannot write {}/b2.data\n", dir);
    std::exit(1);
  }
  fmt::print(f, "B2-3D specimen written by debond_bench3d\n\n{} atoms\n1 atom types\n\n", P.size());
  fmt::print(f, "0 {:.17g} xlo xhi\n0 {:.17g} ylo yhi\n0 {:.17g} zlo zhi\n\nAtoms # sphere\n\n",
             box.hi.x, box.hi.y, zHi);
  for (std::size_t p = 0; p < P.size(); ++p)
    fmt::print(f, "{} 1 {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", p + 1, 2 * P.radius[p],
               kGrainDensity, P.pos[p].x, P.pos[p].y, P.pos[p].z);
  std::fclose(f);
  f = std::fopen((dir + "/b2.vars").c_str(), "w");
  if (!f) {
    fmt::print(stderr, "bench3d: cannot write {}/b2.vars\n", dir);
    std::exit(1);
  }
  // Normal viscous damping in LAMMPS where debond has PFC local damping: 0.2
  // of the critical 2 sqrt(m_eff kn) of two mean spheres.
  const Real mMean = kGrainDensity * 4.0 / 3.0 * kPi * std::pow(kGrainRadius, 3);
  const Real eta = 0.2 * 2 * std::sqrt(0.5 * mMean * kGrainStiffness);
  fmt::print(f, "variable dt equal {:.17g}\n", w.settings.fixedTimeStep);
  fmt::print(f, "variable kn equal {:.17g}\nvariable kt equal {:.17g}\n", kGrainStiffness,
             kGrainStiffness);
  fmt::print(f, "variable mu equal {:.17g}\nvariable etan equal {:.17g}\n", kGrainFriction, eta);
  fmt::print(f, "variable skin equal {:.17g}\nvariable g equal {:.17g}\n", 0.4 * rMin, kGravity);
  fmt::print(f, "variable xhi equal {:.17g}\nvariable yhi equal {:.17g}\n", box.hi.x, box.hi.y);
  std::fclose(f);
  fmt::print("wrote {0}/b2.data and {0}/b2.vars: {1} spheres, dt {2:.4e} s\n", dir, P.size(),
             w.settings.fixedTimeStep);
}

struct Timing {
  std::size_t particles = 0;
  std::int64_t steps = 0;
  double seconds = 0;
  double cpuSeconds = 0;  // CPU time of the process over the timed steps
  double bytesPerParticle = 0, usedBytesPerParticle = 0;
  Interactions inter;
  std::int64_t rebuilds = 0;  // neighbour-list rebuilds over the timed steps
  double nsPerParticleStep() const { return seconds * 1e9 / (double(particles) * double(steps)); }
  double cpuNsPerParticleStep() const {
    return cpuSeconds * 1e9 / (double(particles) * double(steps));
  }
};

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

void failOn(const World3& w, std::uint32_t status) {
  if (status & (kStepNaN | kStepEnergyBlowUp)) {
    fmt::print(stderr, "bench3d: the run failed at step {} (status {:#x})\n", w.stepCount, status);
    std::exit(1);
  }
}

Timing timeCase(const std::string& name, std::size_t n, std::int64_t steps, std::int64_t warmup) {
  World3 w = makeCase(name, n);
  const auto problems = initialize(w);
  if (!problems.empty()) {
    fmt::print(stderr, "bench3d: {}\n", problems.front());
    std::exit(1);
  }
  failOn(w, run(w, warmup));
  const std::int64_t rebuilds0 = w.rebuildCount;
  const double c0 = processCpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  const std::uint32_t s = run(w, steps);
  const auto t1 = std::chrono::steady_clock::now();
  const double c1 = processCpuSeconds();
  failOn(w, s);
  const double count = double(w.particles.size());
  return {w.particles.size(),
          steps,
          std::chrono::duration<double>(t1 - t0).count(),
          c1 - c0,
          double(worldBytes(w, false)) / count,
          double(worldBytes(w, true)) / count,
          interactionsOf(w),
          w.rebuildCount - rebuilds0};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"debond sphere engine benchmarks (ns per particle-step)"};
  std::vector<std::string> cases{"B2", "B1"};
  std::size_t n = 10000;
  std::int64_t steps = 300, warmup = 300;
  int threads = 1, repeat = 3;
  std::string csv, lammps;
  app.add_option("--case", cases, "cases to run (B1, B2)")->check(CLI::IsMember({"B1", "B2"}));
  app.add_option("-n,--particles", n, "spheres per scene")->check(CLI::Range(8, 100000000));
  app.add_option("--steps", steps, "timed steps")->check(CLI::PositiveNumber);
  app.add_option("--warmup", warmup, "untimed steps before timing")->check(CLI::NonNegativeNumber);
  app.add_option("--threads", threads, "OpenMP threads")->check(CLI::PositiveNumber);
  app.add_option("--repeat", repeat, "repeats (the median is reported)")
      ->check(CLI::PositiveNumber);
  app.add_option("--csv", csv, "append results to this CSV file");
  app.add_option("--lammps", lammps, "write the B2 specimen for LAMMPS into this folder and exit");
  CLI11_PARSE(app, argc, argv);
  if (!lammps.empty()) {
    writeLammps(lammps, n);
    return 0;
  }
  omp_set_num_threads(threads);

  fmt::print(
      "{:<5} {:>9} {:>7} {:>6} {:>9} {:>13} {:>7} {:>7} {:>11} {:>8} {:>8} {:>8} {:>9} {:>9} {:>7} "
      "{:>8}\n",
      "case", "spheres", "threads", "steps", "seconds", "ns/p-step med", "min", "max", "world B/p",
      "RSS B/p", "touch/p", "bonds/p", "cpu ns", "used B/p", "cand/p", "rebuilds");
  for (const auto& name : cases) {
    std::vector<Timing> runs;
    for (int r = 0; r < repeat; ++r) runs.push_back(timeCase(name, n, steps, warmup));
    const double rss = peakRssBytes() / static_cast<double>(runs.front().particles);
    std::vector<double> cpu;
    for (const Timing& t : runs) cpu.push_back(t.cpuNsPerParticleStep());
    std::sort(cpu.begin(), cpu.end());
    std::sort(runs.begin(), runs.end(),
              [](const Timing& a, const Timing& b) { return a.seconds < b.seconds; });
    const Timing& med = runs[runs.size() / 2];
    const double cpuMed = cpu[cpu.size() / 2];
    fmt::print(
        "{:<5} {:>9} {:>7} {:>6} {:>9.3f} {:>13.2f} {:>7.2f} {:>7.2f} {:>11.0f} {:>8.0f} "
        "{:>8.2f} {:>8.2f} {:>9.2f} {:>9.0f} {:>7.2f} {:>8}\n",
        name, med.particles, threads, med.steps, med.seconds, med.nsPerParticleStep(),
        runs.front().nsPerParticleStep(), runs.back().nsPerParticleStep(), med.bytesPerParticle,
        rss, med.inter.touching, med.inter.bonds, cpuMed, med.usedBytesPerParticle,
        med.inter.candidates, med.rebuilds);
    if (!csv.empty()) {
      std::ofstream out(csv, std::ios::app);
      out << fmt::format(
          "{},{},{},{},{:.6f},{:.3f},{:.3f},{:.3f},{:.0f},{:.0f},{:.3f},{:.3f},{:.3f},{:.3f},{:.0f}"
          "\n",
          name, med.particles, threads, med.steps, med.seconds, med.nsPerParticleStep(),
          runs.front().nsPerParticleStep(), runs.back().nsPerParticleStep(), med.bytesPerParticle,
          rss, med.inter.touching, med.inter.bonds, med.inter.records, cpuMed,
          med.usedBytesPerParticle);
    }
  }
  return 0;
}
