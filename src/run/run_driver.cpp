// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
#include "run/run_driver.h"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <type_traits>

#include "io/atomic_file.h"
#include "io/csv_writer.h"
#include "io/json_summary.h"
#include "io/progress.h"
#include "report/interface3.h"
#include "report/picture3.h"
#include "report/world_report.h"
#include "report/world_report3.h"
#include "run/run_say.h"
#include "run/run_state.h"
#include "scenario/parse.h"
#include "setup/build_world.h"
#include "setup/build_world3.h"
#include "setup/microbond3.h"
#include "world/thermal.h"
#include "world/world_file.h"
#include "world/world_tables.h"

#ifndef DEBOND_SOURCE_DIR
#define DEBOND_SOURCE_DIR "."
#endif
#ifndef DEBOND_DATA_DIR
#define DEBOND_DATA_DIR "."
#endif

namespace debond {

namespace fs = std::filesystem;

namespace {

template <class W>
constexpr bool kIs2D = std::is_same_v<W, World>;

/// The position type of a world's dimension.
template <class W>
using PosOf = std::conditional_t<kIs2D<W>, Vec2, Vec3>;

template <class W>
using RunStateOf = RunStateT<PosOf<W>>;

/// The loading force along the loading direction: the 2D force's x
/// component (the cutting force, or along a wall or grip's motion), the 3D
/// force's along-component.
Real forceAlong(const World& w, const Loading& load) { return loadingForce(w, load).x; }
Real forceAlong(const World3& w, const Loading& load) { return loadingForce(w, load).along; }

/// The sphere world's failure bits in words.
std::string describeStatus(const World3& w, std::uint32_t status) {
  std::string msg;
  if (status & kStepNaN) msg += "a position or velocity became NaN or infinite; ";
  if (status & kStepEnergyBlowUp)
    msg += fmt::format("kinetic energy {:.3e} J exceeds {} x the work put in ({:.3e} J); ",
                       w.energy.kinetic, w.settings.blowUpRatio,
                       std::abs(w.energy.input()) + std::abs(w.energy.initial));
  if (status & kStepDtUnstable)
    msg += fmt::format(
        "the interactions stiffened: world.time_step.fixed = {:.3e} s is now above the "
        "stability limit {:.3e} s of the leapfrog; ",
        w.settings.fixedTimeStep, 2 * w.dtEstimate);
  return fmt::format(
      "the run blew up at step {} (t = {:.6e} s): {}reduce the time step or the "
      "loading speed",
      w.stepCount, w.time, msg);
}

/// The pictures of a stage of a sphere-world run (start, first interface
/// yielding, debonding, end, `output.picture_at`). The 3D pictures are not
/// drawn yet: this writes nothing and returns false, so that no picture is
/// listed; the 3D picture writer is to be called from here.
bool drawStage3(const World3& w, const ScenarioDef& def, const fs::path& pngPath,
                const fs::path& svgPath, const std::string& title) {
  // A section through the middle of the spheres' box, normal to z, seen from
  // +z with y up: spheres cut by it as discs, damage dots within half a mean
  // diameter of it.
  if (w.particles.size() == 0) return false;
  Vec3 lo = w.particles.pos[0], hi = lo;
  for (const Vec3& x : w.particles.pos) {
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
  }
  SectionView3 view;
  view.origin = 0.5 * (lo + hi);
  std::string where = "mid-plane";
  if (def.microbond.enabled) {
    // The axial section z = 0; in the quarter model the spheres lie in z >=
    // 0, so the plane through the first layer, z = radius_max, stands for it.
    const Real z = def.microbond.symmetry == "quarter" ? def.specimen.radiusMax : 0;
    view.origin = {0, 0, z};
    where = fmt::format("{:.2f} um, the axial section", z * 1e6);
  }
  writeWorldPicture3(w, pngPath, svgPath, fmt::format("{} (section z = {})", title, where), view,
                     Picture3Mode::Section);
  return true;
}

/// The caller's callback for the world's dimension.
const auto& callbackOf(const RunHooks& hooks, const World&) { return hooks.callback; }
const auto& callbackOf(const RunHooks& hooks, const World3&) { return hooks.callback3; }

// ---- The 3D microbond's outputs (docs/virtual-tests.md, "The microbond test in 3D")

/// The extra history columns of a 3D microbond (none otherwise).
const std::vector<std::string> kMicrobondColumns = {"blade_disp_m", "blade_force_x_N",
                                                    "held_reaction_x_N", "debonded_fraction",
                                                    "interface_pressure_MPa"};

/// The whole specimen's x-force of the blades on it (unit: N): the modelled
/// part's times the symmetry factor.
Real microbondBladeForce(const World3& w, const ScenarioDef& def) {
  Real f = 0;
  for (std::size_t k : microbondBlades(w)) f -= w.walls[k].load.force.x;
  return def.microbond.forceFactor() * f;
}

/// The whole specimen's x-force of the held spheres' supports on it (unit: N).
Real microbondHeldReaction(const World3& w, const ScenarioDef& def, const Loading& load) {
  Real f = 0;
  for (std::uint32_t tag : load.held) f -= w.particles.force[w.particles.indexOf(tag)].x;
  return def.microbond.forceFactor() * f;
}

/// The interface's debonded area fraction (report/interface3.h: the bonds
/// between the groups "fibre" and "matrix", each weighted by its own area).
Real microbondDebonded(const World3& w) { return debondedFraction(interfaceBonds(w)); }

/// The shear profile's bins for a microbond: the embedded length from the
/// loaded entry x = -L_e / 2, over the model's angle (pi / 2 in the quarter model).
ShearProfileOptions microbondProfileOptions(const ScenarioDef& def) {
  const MicrobondDef& m = def.microbond;
  ShearProfileOptions o;
  o.xEntry = -0.5 * m.embeddedLength;
  o.embeddedLength = m.embeddedLength;
  o.bins = 20;
  o.fibreRadius = m.fibreRadius;
  o.angularCoverage = m.symmetry == "quarter" ? 0.5 * kPi : 2 * kPi;
  return o;
}

/// Beside a stage picture of a microbond: the unrolled interface
/// (`<file>-interface.png/.svg`) and the shear profile (`<file>-shear.csv`).
void writeMicrobondInterface(const World3& w, const ScenarioDef& def, const fs::path& dir,
                             const std::string& file, const std::string& title) {
  const std::vector<InterfaceBond> bonds = interfaceBonds(w);
  InterfacePictureOptions o;
  if (def.microbond.symmetry == "quarter") o.thetaMinDeg = 0, o.thetaMaxDeg = 90;
  writeInterfacePicture(bonds, dir / (file + "-interface.png"), dir / (file + "-interface.svg"),
                        title, o);
  writeShearProfileCsv(dir / (file + "-shear.csv"),
                       shearProfile(bonds, microbondProfileOptions(def)));
}

/// The radial pressure of the droplet on the fibre over the x-range
/// [-L_e f / 2, L_e f / 2] (thermal.h), its pressure scaled from the model's
/// angle to the whole circumference; zero without the two groups.
RadialPressure microbondRadialPressure(const World3& w, const MicrobondDef& m, Real fraction) {
  const std::int32_t fibre = findGroup(w, "fibre"), matrix = findGroup(w, "matrix");
  if (fibre < 0 || matrix < 0) return {};
  const Real half = 0.5 * fraction * m.embeddedLength;
  RadialPressure rp =
      radialInterfacePressure(w, fibre, matrix, {0, 0, 0}, {1, 0, 0}, -half, half, m.fibreRadius);
  // radialInterfacePressure divides by the whole circumference 2 pi a.
  rp.pressure /= m.symmetry == "quarter" ? 0.25 : 1;
  return rp;
}

/// The same over the whole embedded length (unit: Pa, > 0 compressive).
Real microbondInterfacePressure(const World3& w, const MicrobondDef& m) {
  return microbondRadialPressure(w, m, 1).pressure;
}

/// The radial interface pressure of the thermal stage, kept in the run
/// folder (a resume reads it back).
constexpr const char* kThermalPressureFile = "thermal-pressure.json";

/// After the thermal stage of a microbond: the radial pressure on the fibre
/// over the middle `pressure_sample_fraction` of the embedded length.
void saveThermalPressure(const World3& w, const ScenarioDef& def, const fs::path& dir) {
  const MicrobondDef& m = def.microbond;
  if (findGroup(w, "fibre") < 0 || findGroup(w, "matrix") < 0) return;
  const RadialPressure rp = microbondRadialPressure(w, m, m.pressureSampleFraction);
  const Real half = 0.5 * m.pressureSampleFraction * m.embeddedLength;
  writeJsonFile(dir / kThermalPressureFile, {{"p_residual_Pa", rp.pressure},
                                             {"bonds", rp.bonds},
                                             {"contacts", rp.contacts},
                                             {"sample_from_m", -half},
                                             {"sample_to_m", half}});
}

/// The history's columns and a row of them, with the microbond's columns in 3D.
std::vector<std::string> runColumns(const World& w, const ScenarioDef&) {
  return historyColumns(w);
}
std::vector<std::string> runColumns(const World3& w, const ScenarioDef& def) {
  std::vector<std::string> c = historyColumns(w);
  if (def.microbond.enabled) c.insert(c.end(), kMicrobondColumns.begin(), kMicrobondColumns.end());
  return c;
}
std::vector<double> runRow(World& w, const ScenarioDef&, const Loading& load,
                           const std::vector<Vec2>& start) {
  return historyRow(w, load, start);
}
std::vector<double> runRow(World3& w, const ScenarioDef& def, const Loading& load,
                           const std::vector<Vec3>& start) {
  std::vector<double> row = historyRow(w, load, start);
  if (def.microbond.enabled) {
    row.push_back(loadingDisplacement(w, load, start));
    row.push_back(microbondBladeForce(w, def));
    row.push_back(microbondHeldReaction(w, def, load));
    row.push_back(microbondDebonded(w));
    row.push_back(microbondInterfacePressure(w, def.microbond) / 1e6);
  }
  return row;
}

/// The first damage of a 3D microbond: the bonds that first yielded or
/// broke (in the same step), by kind, and the least distance of their
/// contact points from a blade's edge in the xy-plane.
struct FirstDamage3 {
  bool seen = false;
  std::vector<std::string> kinds;
  Real edgeDistance = 0;  ///< (unit: m)
  Vec3 at;                ///< contact point of the bond nearest an edge (unit: m)
};

void findFirstDamage(const World3& w, FirstDamage3& d) {
  const ParticleStore3& P = w.particles;
  const std::vector<std::size_t> blades = microbondBlades(w);
  d.seen = true;
  d.edgeDistance = std::numeric_limits<Real>::infinity();
  forEachStore(w.bonds, [&](const auto& store) {
    for (std::size_t b = 0; b < store.size(); ++b) {
      if (store.state[b].status == BondStatus::Intact) continue;
      const std::string& kind = w.bondKindNames[std::size_t(store.kind[b])];
      if (std::find(d.kinds.begin(), d.kinds.end(), kind) == d.kinds.end()) d.kinds.push_back(kind);
      const Vec3 xi = P.pos[store.i[b]], xj = P.pos[store.j[b]];
      const Vec3 dij = xj - xi;
      const Real L = length(dij);
      const Vec3 xc = L > 0 ? xi + (P.radius[store.i[b]] / L) * dij : xi;
      for (std::size_t k : blades) {
        // The blade's reference point is its edge's midpoint (walls/wall_geometry3.h).
        const Vec3 edge = w.walls[k].momentCentre();
        const Real dist = std::hypot(xc.x - edge.x, xc.y - edge.y);
        if (dist < d.edgeDistance) d.edgeDistance = dist, d.at = xc;
      }
    }
  });
}

/// Mean of `y` over the rows of history.csv whose `gate` is at least
/// `threshold` and the largest |y| with its `x`; NaN where no row counts.
struct HistoryFigures {
  Real gatedMean = std::numeric_limits<Real>::quiet_NaN();
  Real peak = 0, peakX = 0;
};
HistoryFigures readHistoryFigures(const fs::path& csv, const std::string& x, const std::string& y,
                                  const std::string& gate, Real threshold) {
  HistoryFigures h;
  std::ifstream in(csv);
  std::string line;
  if (!std::getline(in, line)) return h;
  auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::size_t a = 0;
    for (std::size_t b; (b = l.find(',', a)) != std::string::npos; a = b + 1)
      f.push_back(l.substr(a, b - a));
    f.push_back(l.substr(a));
    return f;
  };
  const std::vector<std::string> head = split(line);
  auto col = [&](const std::string& name) {
    return std::size_t(std::find(head.begin(), head.end(), name) - head.begin());
  };
  const std::size_t cx = col(x), cy = col(y), cg = col(gate);
  if (cx >= head.size() || cy >= head.size() || cg >= head.size()) return h;
  Real sum = 0;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split(line);
    if (f.size() != head.size()) continue;
    const Real vx = std::strtod(f[cx].c_str(), nullptr), vy = std::strtod(f[cy].c_str(), nullptr);
    if (std::abs(vy) > std::abs(h.peak)) h.peak = vy, h.peakX = vx;
    if (std::strtod(f[cg].c_str(), nullptr) >= threshold) sum += vy, ++n;
  }
  if (n > 0) h.gatedMean = sum / Real(n);
  return h;
}

/// mu_i: the friction of the contact that replaces a broken interface bond,
/// the fibre and matrix materials' contact (the smaller `friction`).
Real microbondInterfaceFriction(const ScenarioDef& def) {
  const MaterialDef *f = nullptr, *m = nullptr;
  for (const MaterialDef& mat : def.materials) {
    if (mat.name == def.microbond.fibreMaterial) f = &mat;
    if (mat.name == def.microbond.matrixMaterial) m = &mat;
  }
  return f && m ? combineMaterials(*f, *m).friction : 0;
}

/// The shear-lag comparison (report/interface3.h) of the profile at the
/// history row on the rising branch (before the peak) whose blade force is
/// nearest 40 % of F_max; that profile is written to
/// shear-profile-elastic.csv. Null when no row of this run lies on the
/// rising branch between 30 % and 50 % of F_max.
template <class P>
nlohmann::json shearLagFigures(const ScenarioDef& def, const fs::path& dir, Real peak,
                               Real peakDisp, const std::vector<P>& rows) {
  const MicrobondDef& m = def.microbond;
  const P* best = nullptr;
  for (const P& r : rows) {
    if (r.disp > peakDisp) break;
    const Real q = r.force / peak;
    if (q < 0.3 || q > 0.5) continue;
    if (!best || std::abs(q - 0.4) < std::abs(best->force / peak - 0.4)) best = &r;
  }
  if (!best || !(peak > 0)) return nullptr;
  ShearLagModel model;
  model.fibreModulus = m.fibreModulus;
  model.fibreRadius = m.fibreRadius;
  model.matrixModulus = m.matrixModulus;
  model.matrixShearModulus = m.matrixModulus / (2 * (1 + m.matrixPoisson));
  const EquivalentCylinder cyl = ellipsoidEquivalentCylinder(m.dropletHeight, m.fibreRadius);
  model.matrixRadius = cyl.radius;
  model.matrixArea = cyl.area;
  model.embeddedLength = m.embeddedLength;
  const Real beta = shearLagBeta(model);
  writeShearProfileCsv(dir / "shear-profile-elastic.csv", best->bins);
  nlohmann::json out = {{"force_N", best->force},
                        {"fraction_of_F_max", best->force / peak},
                        {"blade_disp_m", best->disp},
                        {"beta_per_m", beta},
                        {"beta_L_e", beta * m.embeddedLength},
                        {"profile_csv", "shear-profile-elastic.csv"},
                        {"max_relative_deviation", nullptr}};
  try {
    const ShapeComparison c = compareWithShearLag(best->bins, beta, m.embeddedLength);
    out["max_relative_deviation"] = c.maxRelativeDeviation;
    out["at_x_m"] = c.atX;
    out["bins_compared"] = c.binsCompared;
  } catch (const std::invalid_argument& e) {
    out["not_compared"] = e.what();
  }
  return out;
}

/// A stage picture: the 2D picture, or drawStage3. True when one was written.
bool drawStage(const World& w, const ScenarioDef&, const fs::path& png, const fs::path& svg,
               const std::string& title) {
  writeWorldPicture(w, png, svg, title);
  return true;
}
bool drawStage(const World3& w, const ScenarioDef& def, const fs::path& png, const fs::path& svg,
               const std::string& title) {
  return drawStage3(w, def, png, svg, title);
}

template <class W>
int kindIndex(const W& w, const std::string& name) {
  for (std::size_t k = 0; k < w.bondKindNames.size(); ++k)
    if (w.bondKindNames[k] == name) return int(k);
  return -1;
}

template <class W>
std::uint64_t countOf(const W& w, int kind, BondStatus s) {
  if (kind < 0 || std::size_t(kind) >= w.bondCounts.byKind.size()) return 0;
  return w.bondCounts.byKind[std::size_t(kind)][static_cast<int>(s)];
}

template <class W>
void writeSummary(const fs::path& dir, const ScenarioDef& def, const std::string& scenarioFile,
                  W& w, const RunStateOf<W>& st, double wall, std::uint32_t failure, bool stopped,
                  const nlohmann::json& extra = {}) {
  updateStrainEnergy(w);
  nlohmann::json summary = makeSummary(def.name);
  summary["scenario_file"] = scenarioFile;
  summary["particles"] = w.particles.size();
  summary["steps"] = w.stepCount;
  summary["time_step_s"] = w.dt;
  summary["density_scale"] = def.densityScale;
  if constexpr (!kIs2D<W>) summary["dimension"] = 3;
  // Per group: the discs' density and the packed assembly's bulk density
  // (disc density x solid fraction), both before density scaling.
  if (!st.groups.empty()) summary["groups"] = nlohmann::json::parse(st.groups);
  auto& r = summary["results"];
  r[kIs2D<W> ? "peak_force_x_N" : "peak_force_N"] = st.peakForce;
  r["displacement_at_peak_m"] = st.peakDisp;
  r["final_displacement_m"] = loadingDisplacement(w, st.loading, st.start);
  if (kIs2D<W> && st.loading.bladeWall >= 0 &&
      def.specimen.region.shape == RegionDef::Shape::Union) {
    // Apparent interfacial shear strength of the half model, F_max / (L_e t).
    Real embedded = 0;
    for (const auto& part : def.specimen.region.parts)
      if (part.shape == RegionDef::Shape::HalfEllipse || part.shape == RegionDef::Shape::Ellipse)
        embedded = 2 * part.semiAxes.x;
    if (embedded > 0) r["apparent_ifss_Pa"] = std::abs(st.peakForce) / (embedded * def.thickness);
  }
  if constexpr (kIs2D<W>) r["debonded_length_m"] = debondedLength(w);
  if (!extra.is_null()) r["microbond"] = extra;
  r["matrix_yielded_at_first_interface_yield"] = st.matrixYieldAtFirstInterfaceYield;
  for (std::size_t k = 0; k < w.bondKindNames.size(); ++k)
    for (int s = 0; s < 3; ++s)
      r["bonds"][w.bondKindNames[k]][s == 0   ? "intact"
                                     : s == 1 ? "yielded"
                                              : "broken"] =
          k < w.bondCounts.byKind.size() ? w.bondCounts.byKind[k][std::size_t(s)] : 0;
  const EnergyLedger& e = w.energy;
  r["energy"] = {{"wall_work_J", e.wallWork},
                 {"fixity_work_J", e.fixityWork},
                 {"body_work_J", e.bodyWork},
                 {"kinetic_J", e.kinetic},
                 {"strain_J", e.strain},
                 {"damping_J", e.damping},
                 {"friction_J", e.friction},
                 {"softening_J", e.softening},
                 {"contact_formation_J", e.contactFormation},
                 {"imbalance_J", e.imbalance()}};
  r["kinetic_over_strain_end"] = e.strain > 0 ? e.kinetic / e.strain : 0;
  // The rate from the time in the step alone, not the pictures, checkpoints
  // and files around it.
  const double stepping = st.steppingSeconds;
  summary["performance"] = {
      {"wall_time_s", wall},
      {"stepping_time_s", stepping},
      {"particle_steps_per_s",
       stepping > 0 ? double(w.particles.size()) * double(st.step) / stepping : 0}};
  summary["status"] = failure   ? describeStatus(w, failure)
                      : stopped ? fmt::format("stopped by the caller at step {}", st.step)
                                : "completed";
  writeJsonFile(dir / "summary.json", summary);
}

/// The stepping loop shared by run and resume, and by both dimensions.
template <class W>
int drive(const fs::path& dir, const ScenarioDef& def, const std::string& scenarioFile, W& w,
          RunStateOf<W>& st, CsvWriter& history, const std::string& sourceDir, Say& say) {
  const RunHooks& hooks = say.hooks;
  const bool profile = hooks.profile;
  if constexpr (kIs2D<W>) w.profile.enabled = profile;
  const Loading& load = st.loading;
  PvdIndex pvd;
  if (fs::exists(dir / "particles.pvd")) pvd = PvdIndex::read(dir / "particles.pvd");
  const int interfaceKind = kindIndex(w, "interface");
  const int matrixKind = kindIndex(w, "matrix");
  auto stage = [&](const std::string& file, const std::string& title) {
    if (drawStage(w, def, dir / (file + ".png"), dir / (file + ".svg"),
                  fmt::format("{}: {} (d = {})", def.name, title,
                              formatLength(loadingDisplacement(w, load, st.start)))))
      st.pictures.push_back(file + ".png");
    if constexpr (!kIs2D<W>)
      if (def.microbond.enabled)
        writeMicrobondInterface(w, def, dir, file,
                                fmt::format("{}: interface, {} (d = {})", def.name, title,
                                            formatLength(loadingDisplacement(w, load, st.start))));
  };
  // The 3D microbond's progress shows the whole specimen's blade force (the
  // modelled quarter's x the force factor), as its history and summary do.
  const Real progressFactor = def.microbond.enabled ? def.microbond.forceFactor() : 1;
  const char* quantity = def.microbond.enabled ? "blade force, whole specimen [N]"
                         : load.bladeWall >= 0 ? "cutting force [N]"
                                               : "force [N]";
  // The 3D microbond: the whole specimen's peak blade force, every step (a
  // resumed run starts from the history's), and the first damage.
  Real mbPeak = 0, mbPeakDisp = 0;
  FirstDamage3 firstDamage;
  // The shear profile at each history row of this run, for the shear-lag
  // comparison at an elastic-stage load (chosen at the end).
  struct RowProfile {
    Real force = 0, disp = 0;
    std::vector<ShearProfileBin> bins;
  };
  std::vector<RowProfile> rowProfiles;
  if constexpr (!kIs2D<W>)
    if (def.microbond.enabled) {
      history.flush();
      const HistoryFigures h = readHistoryFigures(dir / "history.csv", "blade_disp_m",
                                                  "blade_force_x_N", "debonded_fraction", 2);
      mbPeak = h.peak, mbPeakDisp = h.peakX;
      // A resumed run that had damage before its checkpoint does not know the first.
      std::uint64_t damaged = 0;
      for (const auto& byState : w.bondCounts.byKind) damaged += byState[1] + byState[2];
      firstDamage.seen = damaged > 0;
    }
  const auto startTime = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - startTime).count();
  };
  auto report = [&](double fraction, std::int64_t steps, Real force, Real disp, bool last) {
    if (hooks.progress)
      hooks.progress({fraction, steps, progressFactor * force, disp, last, quantity});
  };
  auto checkpoint = [&] {
    history.flush();
    st.historyRows = history.rowCount();
    if (def.output.vtuEvery > 0) pvd.write(dir / "particles.pvd");
    auto saved = st;
    saved.wallSeconds += elapsed();
    saveWorld(dir / "checkpoint.dbw", w, saved.encode());
  };

  auto lastCheckpoint = std::chrono::steady_clock::now();
  std::int64_t lastRowStep = -1;  ///< world step of the last history row written here
  std::uint32_t failure = 0;
  bool stopped = false;   // the caller's callback ended the run
  bool warnedDt = false;  // the fixed step above the estimate, said once
  // Stop on the first condition met: steps, loading displacement or time
  // (the step is re-estimated as contacts change, so the step count of a
  // displacement is not known in advance).
  auto fraction = [&](Real disp) {
    double f = 0;
    if (def.stop.steps > 0) f = std::max(f, double(st.step) / double(def.stop.steps));
    if (def.stop.displacement > 0) f = std::max(f, double(disp / def.stop.displacement));
    if (def.stop.time > 0) f = std::max(f, double(w.time / def.stop.time));
    return f;
  };
  for (; fraction(loadingDisplacement(w, load, st.start)) < 1; ++st.step) {
    if (def.output.checkpointEvery > 0
            ? st.step % def.output.checkpointEvery == 0
            : std::chrono::steady_clock::now() - lastCheckpoint >
                  std::chrono::duration<double>(60 * def.output.checkpointMinutes)) {
      checkpoint();
      lastCheckpoint = std::chrono::steady_clock::now();
    }
    const auto stepStart = std::chrono::steady_clock::now();
    const std::uint32_t s = debond::step(w);
    st.steppingSeconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - stepStart).count();
    if (s & kStepFailure) {
      failure = s;
      break;
    }
    if ((s & kStepDtAboveEstimate) && !warnedDt) {
      warnedDt = true;
      say.warn(
          fmt::format("debond: warning: world.time_step.fixed = {:.3e} s exceeds the stability "
                      "estimate {:.3e} s at step {} (the run fails above {:.3e} s)\n",
                      w.settings.fixedTimeStep, w.dtEstimate, w.stepCount, 2 * w.dtEstimate));
    }
    const Real force = forceAlong(w, load);
    const Real disp = loadingDisplacement(w, load, st.start);
    if constexpr (!kIs2D<W>)
      if (def.microbond.enabled) {
        const Real f = microbondBladeForce(w, def);
        if (std::abs(f) > std::abs(mbPeak)) mbPeak = f, mbPeakDisp = disp;
        if (!firstDamage.seen) {
          std::uint64_t damaged = 0;
          for (const auto& byState : w.bondCounts.byKind) damaged += byState[1] + byState[2];
          if (damaged > 0) findFirstDamage(w, firstDamage);
        }
      }
    if (std::abs(force) > std::abs(st.peakForce)) {
      st.peakForce = force;
      st.peakDisp = disp;
    }
    if ((st.step + 1) % st.recordEvery == 0) {
      history.writeRow(runRow(w, def, load, st.start));
      lastRowStep = w.stepCount;
      if constexpr (!kIs2D<W>)
        if (def.microbond.enabled)
          rowProfiles.push_back({microbondBladeForce(w, def), disp,
                                 shearProfile(interfaceBonds(w), microbondProfileOptions(def))});
    }
    if (def.output.vtuEvery > 0 && (st.step + 1) % def.output.vtuEvery == 0)
      writeWorldVtu(w, dir, st.vtuFrame++, pvd);
    if (!st.shotFirstYield && interfaceKind >= 0 &&
        countOf(w, interfaceKind, BondStatus::Yielded) > 0) {
      stage("stage1-interface-yields", "first interface yielding");
      st.shotFirstYield = true;
      st.matrixYieldAtFirstInterfaceYield = Real(countOf(w, matrixKind, BondStatus::Yielded));
    }
    if (!st.shotDebond && interfaceKind >= 0 && countOf(w, interfaceKind, BondStatus::Broken) > 0) {
      stage("stage2-debond-starts", "crack reaches the interface");
      st.shotDebond = true;
    }
    if (st.nextPictureAt < int(def.output.pictureAt.size()) &&
        disp >= def.output.pictureAt[std::size_t(st.nextPictureAt)]) {
      stage(fmt::format("at-{:.1f}um", disp * 1e6), "picture");
      ++st.nextPictureAt;
    }
    if (def.stop.forceDropFraction > 0 && std::abs(st.peakForce) > 0 &&
        std::abs(force) < def.stop.forceDropFraction * std::abs(st.peakForce) &&
        disp > 1.5 * st.peakDisp)
      break;
    report(fraction(disp), st.step + 1, force, disp, false);
    const auto& callback = callbackOf(hooks, w);
    if (callback && hooks.callbackEvery > 0 && (st.step + 1) % hooks.callbackEvery == 0 &&
        !callback(w, st.step + 1)) {
      stopped = true;
      ++st.step;
      break;
    }
  }
  report(fraction(loadingDisplacement(w, load, st.start)), st.step, forceAlong(w, load),
         loadingDisplacement(w, load, st.start), true);
  // The final state, unless the last step was a record step and wrote it.
  if (w.stepCount != lastRowStep) history.writeRow(runRow(w, def, load, st.start));
  history.close();
  stage("stage3-end", "end");
  if constexpr (kIs2D<W>) {
    if (def.output.contactNetwork && load.bladeWall >= 0) {
      const Vec2 tip = w.walls[std::size_t(load.bladeWall)].vertex(1);
      const Real half = 25e-6;
      writeWorldPicture(w, dir / "contact-network.png", dir / "contact-network.svg",
                        def.name + ": contact network near the blade tip",
                        PictureBox{{tip.x - half, std::max<Real>(0, tip.y - half)},
                                   {tip.x + 2 * half, tip.y + 1.5 * half}},
                        true);
      st.pictures.push_back("contact-network.png");
    }
  }
  if (def.output.vtuEvery > 0) {
    writeWorldVtu(w, dir, st.vtuFrame++, pvd);
    pvd.write(dir / "particles.pvd");
  }
  const double wall = st.wallSeconds + elapsed();
  nlohmann::json microbond;
  if constexpr (!kIs2D<W>)
    if (def.microbond.enabled) {
      const MicrobondDef& m = def.microbond;
      const HistoryFigures h = readHistoryFigures(dir / "history.csv", "blade_disp_m",
                                                  "blade_force_x_N", "debonded_fraction", 0.99);
      const Real embedded = kPi * 2 * m.fibreRadius * m.embeddedLength;
      const InterfaceCoverage coverage = interfaceCoverage(w, m);
      microbond = {{"symmetry", m.symmetry},
                   {"force_factor", m.forceFactor()},
                   {"F_max_N", mbPeak},
                   {"displacement_at_peak_m", mbPeakDisp},
                   {"fibre_radius_m", m.fibreRadius},
                   {"embedded_length_m", m.embeddedLength},
                   {"embedded_area_m2", embedded},
                   {"IFSS_MPa", std::abs(mbPeak) / embedded / 1e6},
                   {"fibre_stress_at_F_max_MPa",
                    std::abs(mbPeak) / (kPi * m.fibreRadius * m.fibreRadius) / 1e6},
                   {"fibre_breaks", m.fibreBreaks},
                   {"interface_area", m.interfaceArea},
                   {"interface_bonds", coverage.bonds},
                   {"interface_bond_area_fraction", coverage.fraction},
                   {"debonded_fraction_end", microbondDebonded(w)},
                   {"interface_pressure_end_MPa", microbondInterfacePressure(w, m) / 1e6},
                   {"friction_plateau_N", nullptr}};
      if (std::isfinite(h.gatedMean)) microbond["friction_plateau_N"] = h.gatedMean;
      if (firstDamage.seen && !firstDamage.kinds.empty())
        microbond["first_damage"] = {
            {"kinds", firstDamage.kinds},
            {"distance_to_blade_edge_m", firstDamage.edgeDistance},
            {"at_m", {firstDamage.at.x, firstDamage.at.y, firstDamage.at.z}}};
      microbond["shear_lag"] = shearLagFigures(def, dir, mbPeak, mbPeakDisp, rowProfiles);
      microbond["p_residual_MPa"] = nullptr;
      if (fs::exists(dir / kThermalPressureFile)) {
        const nlohmann::json t = nlohmann::json::parse(std::ifstream(dir / kThermalPressureFile));
        const Real p = t.at("p_residual_Pa").get<Real>();
        const Real mu = microbondInterfaceFriction(def);
        microbond["p_residual_MPa"] = p / 1e6;
        microbond["p_residual_sample"] = t;
        microbond["interface_friction"] = mu;
        microbond["friction_estimate_N"] = mu * p * embedded;
      }
      say.out("  microbond ({} model, forces x {}): F_max {:.4g} N at {}   IFSS {:.4g} MPa\n",
              m.symmetry, m.forceFactor(), mbPeak, formatLength(mbPeakDisp),
              std::abs(mbPeak) / embedded / 1e6);
    }
  writeSummary(dir, def, scenarioFile, w, st, wall, failure, stopped, microbond);
  // The state the run ended in, for `debond export`; the checkpoint goes.
  saveWorld(dir / "final.dbw", w);
  fs::remove(dir / "checkpoint.dbw");

  // Plot of the main curve, by the script the user can edit and re-run.
  const std::string plot = (dir / "force.png").string();
  // The 3D microbond's curve is the whole specimen's blade force.
  const bool blade3 = !kIs2D<W> && def.microbond.enabled;
  const std::string cmd = fmt::format(
      "/usr/bin/python3 '{}/scripts/plot_history.py' '{}' --x {} --y {} --xscale 1e6 "
      "--yscale {} --xlabel '{}' --ylabel '{}' --out '{}' > /dev/null 2>&1",
      sourceDir, (dir / "history.csv").string(), blade3 ? "blade_disp_m" : "disp_m",
      kIs2D<W> ? "force_x_N"
      : blade3 ? "blade_force_x_N"
               : "force_N",
      kIs2D<W> ? "1e-3" : "1", blade3 ? "blade displacement (um)" : "displacement (um)",
      kIs2D<W> ? "force (kN per m thickness)"
      : blade3 ? "blade force, whole specimen (N)"
               : "force (N)",
      plot);
  const bool plotted = std::system(cmd.c_str()) == 0;

  if constexpr (kIs2D<W>) {
    if (profile) {
      double total = 0;
      for (double t : w.profile.seconds) total += t;
      const double particleSteps = double(st.step) * double(w.particles.size());
      say.out("  profile ({} steps, {:.1f} ns per particle-step in the step):\n", st.step,
              particleSteps > 0 ? 1e9 * total / particleSteps : 0.0);
      for (int k = 0; k < static_cast<int>(Stage::Count); ++k) {
        const double t = w.profile.seconds[std::size_t(k)];
        say.out("    {:<24} {:10.1f} ms  {:5.1f} %  {:7.2f} ns per particle-step\n", kStageNames[k],
                1e3 * t, total > 0 ? 100 * t / total : 0.0,
                particleSteps > 0 ? 1e9 * t / particleSteps : 0.0);
      }
    }
  }
  // A symmetry model's loading wall carries the modelled part's force only;
  // the whole specimen's is the microbond line above.
  const bool partial = def.microbond.enabled && def.microbond.forceFactor() != 1;
  say.out("  steps: {}   wall time: {} (stepping {})   peak force{}: {:.4g} N at {}\n", st.step,
          Progress::formatSeconds(wall), Progress::formatSeconds(st.steppingSeconds),
          partial ? " (the modelled part's)" : "", st.peakForce, formatLength(st.peakDisp));
  updateStrainEnergy(w);
  say.out("  quasi-static check: kinetic / strain energy at the end = {:.3g}\n",
          w.energy.strain > 0 ? w.energy.kinetic / w.energy.strain : 0.0);
  if (failure) {
    say.problem(fmt::format("debond: {}", describeStatus(w, failure)));
    say.out("  partial results in {}\n", dir.string());
    return 1;
  }
  say.out("wrote {}\n", dir.string());
  if (plotted) say.out("  force plot:      {}\n", plot);
  for (const auto& p : st.pictures) say.out("  damage picture:  {}\n", (dir / p).string());
  say.out("  history:         {}\n  summary:         {}\n", (dir / "history.csv").string(),
          (dir / "summary.json").string());
  return 0;
}

}  // namespace

// The --force hint is given only where --force would help: the folder exists
// and its parent is a writable folder.
std::string outputFolderProblem(const fs::path& base, bool suffix) {
  if (base.native().find('\0') != std::string::npos)
    return "the output folder name contains a NUL byte";
  std::error_code ec;
  if (!suffix && fs::exists(base, ec)) {
    const fs::path parent = base.parent_path().empty() ? fs::path(".") : base.parent_path();
    const bool forceHelps = fs::is_directory(parent, ec) && ::access(parent.c_str(), W_OK) == 0;
    return fmt::format("run folder '{}' already exists; choose another name or remove it{}",
                       base.string(),
                       forceHelps ? " (or use --force to write to the next free name)" : "");
  }
  // The nearest existing ancestor must be a folder.
  for (fs::path p = base.parent_path(); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec)) {
      if (!fs::is_directory(p, ec))
        return fmt::format("cannot make run folder '{}': '{}' is not a folder", base.string(),
                           p.string());
      break;
    }
    if (p == p.parent_path()) break;
  }
  return {};
}

std::string scriptsRoot(const std::string& dir) {
  if (!dir.empty()) return dir;
  std::error_code ec;
  if (fs::exists(fs::path(DEBOND_SOURCE_DIR) / "scripts" / "plot_history.py", ec))
    return DEBOND_SOURCE_DIR;
  return DEBOND_DATA_DIR;
}

fs::path makeFreshRunFolder(const fs::path& base, bool suffix, bool forceGiven,
                            std::string& problem) {
  try {
    if (!base.parent_path().empty()) fs::create_directories(base.parent_path());
    return makeRunDirectory(base, suffix ? ExistingRunDir::AddSuffix : ExistingRunDir::Refuse);
  } catch (const std::exception& e) {
    // Taken since outputFolderProblem: --force would take the next free name.
    const bool taken = !forceGiven && fs::exists(base);
    problem = fmt::format("{}{}", e.what(),
                          taken ? " (or use --force to write to the next free name)" : "");
    return {};
  }
}

namespace {

void sayPacking(Say& say, const BuildResult& built) {
  const World& w = built.world;
  if (built.packing.overBoundingBox)
    say.out(
        "  particles: {}   porosity {:.3f} (over the discs' bounding box, {:.4g} um^2)   "
        "coordination {:.2f} (contacts), {:.2f} (bonds)\n",
        w.particles.size(), built.packing.porosity, built.packing.regionArea * 1e12,
        built.packing.meanCoordination, built.packing.bondCoordination);
  else
    say.out("  particles: {}   porosity {:.3f}   coordination {:.2f}\n", w.particles.size(),
            built.packing.porosity, built.packing.meanCoordination);
}

void sayPacking(Say& say, const BuildResult3& built) {
  const SpherePackStats& s = built.packing.stats;
  say.out("  spheres: {}   porosity {:.3f}{}   coordination {:.2f} (contacts), {:.2f} (bonds)\n",
          built.world.particles.size(), s.porosity,
          built.packing.overBoundingBox ? " (over the spheres' bounding box)" : "",
          s.meanCoordination, built.packing.bondCoordination);
}

/// alpha of each group of the world (unit: 1/K): its material's
/// thermal_expansion (0 for a group the scenario does not name).
std::vector<Real> thermalExpansionByGroup(const ScenarioDef& def, const World3& w) {
  std::vector<Real> alpha(w.groupNames.size(), 0);
  for (std::size_t g = 0; g < w.groupNames.size(); ++g)
    for (const GroupDef& gd : def.groups)
      if (gd.name == w.groupNames[g])
        for (const MaterialDef& m : def.materials)
          if (m.name == gd.material) alpha[g] = m.thermalExpansion;
  return alpha;
}

/// The [thermal] stage before loading (docs/models.md, "Thermal stage");
/// false when it failed (said).
bool thermalStage(const ScenarioDef& def, World3& w, Say& say) {
  const ThermalDef& t = def.thermal;
  // A microbond's groups ("fibre", "matrix") come from its [microbond].
  const ScenarioDef groupsDef = def.microbond.enabled ? expandMicrobond3(def) : def;
  const ThermalStageResult r = runThermalStage(w,
                                               {.deltaT = t.deltaT,
                                                .increments = t.increments,
                                                .relaxSteps = t.relaxSteps,
                                                .kineticRatio = t.kineticRatio},
                                               thermalExpansionByGroup(groupsDef, w));
  if (r.status & kStepFailure) {
    say.problem(
        fmt::format("debond: the thermal stage failed at its step {} (increment {} of {}): {}",
                    r.steps, r.increments, t.increments, describeStatus(w, r.status)));
    return false;
  }
  say.out(
      "  thermal stage: dT = {} K in {} increments, {} steps; largest radius change {:.3g} %; "
      "kinetic / strain energy at its end {:.2e}\n",
      t.deltaT, r.increments, r.steps, 100 * r.largestRadiusChange,
      r.strain > 0 ? r.kinetic / r.strain : 0.0);
  return true;
}

/// A built world into a fresh run folder, stepped to its stop condition.
template <class W, class Built>
void startRun(const ScenarioDef& def, const RunRequest& opt, const fs::path& base, Built& built,
              Say& say) {
  RunOutcome& outcome = say.outcome;
  if (!built.errors.empty()) {
    for (const auto& e : built.errors) say.problem(e);  // each names its file
    say.warn("debond: the scenario cannot be built; nothing was run or written.");
    outcome.fail(2);
    return;
  }
  W& w = built.world;
  sayPacking(say, built);
  for (const auto& n : built.notes) say.out("  {}\n", n);
  // The two speed-ups a user may have chosen, printed where the run starts.
  if (w.settings.fixedTimeStep > 0)
    say.out("  time step: {:.3e} s (fixed)   density scale: {}\n", w.dt, def.densityScale);
  else
    say.out("  time step: {:.3e} s ({} of the stable estimate)   density scale: {}\n", w.dt,
            w.settings.timeStepSafety, def.densityScale);

  // Fresh run folder; never overwrite. An explicit -o folder that exists is
  // refused unless --force, which then takes the next free suffix.
  std::string problem;
  const fs::path dir =
      makeFreshRunFolder(base, opt.outDir.empty() || opt.force, opt.force, problem);
  if (dir.empty()) {
    say.problem(fmt::format("debond: {}", problem));
    outcome.fail(2);
    return;
  }
  writeFileAtomic(dir / "scenario.toml", formatScenario(def));
  // The specimen (particles, groups, bonds) for reuse: specimen.kind = "file".
  writeFileAtomic(dir / "specimen.dbw", built.specimen);
  // The thermal stage, before the loading's start positions are taken. A
  // resume continues from a checkpoint written after it (radii and bond
  // states saved), so it never runs twice.
  if constexpr (!kIs2D<W>) {
    if (def.thermal.enabled && !thermalStage(def, w, say)) {
      outcome.dir = dir;
      outcome.fail(1);
      return;
    }
    if (def.thermal.enabled && def.microbond.enabled) saveThermalPressure(w, def, dir);
  }

  RunStateOf<W> st;
  st.loading = built.loading;
  {
    nlohmann::json groups = nlohmann::json::array();
    for (const GroupDensity& d : built.groups)
      groups.push_back({{"name", d.name},
                        {"particles", d.particles},
                        {"solid_fraction", d.solidFraction},
                        {"disc_density_kg_m3", d.discDensity},
                        {"bulk_density_kg_m3", d.bulkDensity},
                        {"given", d.fromBulk ? "bulk_density"
                                  : kIs2D<W> ? "density (of the discs)"
                                             : "density (of the spheres)"}});
    st.groups = groups.dump();
  }
  const Real speed = std::abs(st.loading.speed) > 0 ? std::abs(st.loading.speed) : 1;
  st.estimatedSteps = def.stop.steps;
  if (st.estimatedSteps == 0 && def.stop.displacement > 0)
    st.estimatedSteps = std::int64_t(std::ceil(def.stop.displacement / speed / w.dt));
  if (st.estimatedSteps == 0 && def.stop.time > 0)
    st.estimatedSteps = std::int64_t(std::ceil(def.stop.time / w.dt));
  st.recordEvery = def.output.recordEvery > 0 ? def.output.recordEvery
                                              : std::max<std::int64_t>(1, st.estimatedSteps / 1000);
  st.start.resize(w.particles.size());
  for (std::size_t p = 0; p < w.particles.size(); ++p)
    st.start[w.particles.tag[p]] = w.particles.pos[p];

  CsvWriter history = CsvWriter::create(dir / "history.csv", runColumns(w, def));
  history.writeRow(runRow(w, def, st.loading, st.start));
  if (drawStage(w, def, dir / "start.png", dir / "start.svg", def.name + ": start"))
    st.pictures.push_back("start.png");
  if (def.output.vtuEvery > 0) {
    PvdIndex pvd;
    writeWorldVtu(w, dir, st.vtuFrame++, pvd);
    pvd.write(dir / "particles.pvd");
  }
  outcome.dir = dir;
  outcome.code = drive(dir, def, opt.scenario, w, st, history, scriptsRoot(opt.sourceDir), say);
}

/// A checkpoint of either dimension continued where it stopped.
template <class W>
void resumeFrom(const fs::path& dir, const ScenarioDef& def, const std::string& sourceDir,
                Say& say) {
  RunOutcome& outcome = say.outcome;
  const std::string runDir = dir.string();
  W w;
  std::string extra;
  if (const std::string err = loadWorld(dir / "checkpoint.dbw", w, &extra); !err.empty()) {
    say.problem(fmt::format("debond: {}", err));
    outcome.fail(2);
    return;
  }
  restoreDerived(w);
  RunStateOf<W> st;
  if (const std::string why = st.decode(extra, w.particles.size(), w.walls.size()); !why.empty()) {
    say.problem(fmt::format("debond: {}: the run state of the checkpoint is unusable: {}",
                            (dir / "checkpoint.dbw").string(), why));
    outcome.fail(2);
    return;
  }
  // The history and the ParaView index the checkpoint continues: missing,
  // shortened or foreign ones are bad input, refused before anything is written.
  if (!fs::is_regular_file(dir / "history.csv")) {
    say.problem(fmt::format("debond: {} is missing: the checkpoint cannot be resumed",
                            (dir / "history.csv").string()));
    outcome.fail(2);
    return;
  }
  std::optional<CsvWriter> history;
  try {
    if (def.output.vtuEvery > 0 && fs::exists(dir / "particles.pvd"))
      (void)PvdIndex::read(dir / "particles.pvd");
    if (CsvWriter::countRows(dir / "history.csv") < st.historyRows)
      throw std::runtime_error(fmt::format(
          "{} has {} complete rows, the checkpoint saw {}", (dir / "history.csv").string(),
          CsvWriter::countRows(dir / "history.csv"), st.historyRows));
    history.emplace(CsvWriter::resume(dir / "history.csv", runColumns(w, def), st.historyRows));
  } catch (const std::exception& e) {
    say.problem(fmt::format("debond: {}: cannot resume: {}", runDir, e.what()));
    outcome.fail(2);
    return;
  }
  say.out("debond {}: resuming {} at step {} (about {} in all)\n", DEBOND_VERSION, def.name,
          st.step, st.estimatedSteps);
  outcome.dir = dir;
  outcome.code = drive(dir, def, (dir / "scenario.toml").string(), w, st, *history,
                       scriptsRoot(sourceDir), say);
}

}  // namespace

bool isSphereWorldFile(const fs::path& path) {
  // The sphere world's signature (world/world_file.h: a file of each
  // dimension starts with its own).
  constexpr char kSignature3[8] = {'D', 'E', 'B', 'O', 'N', 'D', 'W', '3'};
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  return in.read(head, sizeof head) && std::memcmp(head, kSignature3, sizeof head) == 0;
}

RunOutcome runScenario(const RunRequest& opt, const RunHooks& hooks) {
  RunOutcome outcome;
  Say say{hooks, outcome};
  const ParseResult parsed = parseScenario(opt.scenario, opt.overrides);
  if (!parsed.scenario) return say.scenarioErrors(parsed);
  return runScenarioDef(*parsed.scenario, opt, hooks);
}

RunOutcome runScenarioDef(const ScenarioDef& def, const RunRequest& opt, const RunHooks& hooks) {
  RunOutcome outcome;
  Say say{hooks, outcome};
  const fs::path base = opt.outDir.empty() ? fs::path("runs") / def.name : fs::path(opt.outDir);
  // The output folder is checked before the specimen is packed (which may
  // take minutes) and made only after it is built, so that a run refused
  // for either reason leaves nothing behind.
  if (const std::string why = outputFolderProblem(base, opt.outDir.empty() || opt.force);
      !why.empty()) {
    say.problem(fmt::format("debond: {}", why));
    return outcome.fail(2);
  }
  say.out("debond {}: {} ({})\n", DEBOND_VERSION, def.name, opt.scenario);
  if (def.dimension == 3) {
    BuildResult3 built = buildWorld3(def);
    startRun<World3>(def, opt, base, built, say);
  } else {
    BuildResult built = buildWorld(def);
    startRun<World>(def, opt, base, built, say);
  }
  return outcome;
}

RunOutcome resumeRun(const fs::path& dir, const std::string& sourceDir, const RunHooks& hooks) {
  RunOutcome outcome;
  Say say{hooks, outcome};
  if (!fs::exists(dir / "checkpoint.dbw")) {
    say.problem(fmt::format("debond: {} has no checkpoint.dbw: nothing to resume{}", dir.string(),
                            fs::exists(dir / "summary.json") ? " (the run finished)" : ""));
    return outcome.fail(2);
  }
  const ParseResult parsed = parseScenario((dir / "scenario.toml").string(), {});
  if (!parsed.scenario) {
    for (const auto& d : parsed.errors) say.problem(formatDiagnostic(d));
    return outcome.fail(2);
  }
  return resumeRunDef(dir, *parsed.scenario, sourceDir, hooks);
}

RunOutcome resumeRunDef(const fs::path& dir, const ScenarioDef& def, const std::string& sourceDir,
                        const RunHooks& hooks) {
  RunOutcome outcome;
  Say say{hooks, outcome};
  if (!fs::exists(dir / "checkpoint.dbw")) {
    say.problem(fmt::format("debond: {} has no checkpoint.dbw: nothing to resume{}", dir.string(),
                            fs::exists(dir / "summary.json") ? " (the run finished)" : ""));
    return outcome.fail(2);
  }
  // The dimension is the checkpoint's: each file carries its own signature.
  if (isSphereWorldFile(dir / "checkpoint.dbw"))
    resumeFrom<World3>(dir, def, sourceDir, say);
  else
    resumeFrom<World>(dir, def, sourceDir, say);
  return outcome;
}

RunHooks terminalHooks(bool profile) {
  RunHooks h;
  h.profile = profile;
  auto bar = std::make_shared<std::optional<Progress>>();
  h.progress = [bar](const RunProgress& p) {
    if (!*bar) bar->emplace(p.quantity);
    (*bar)->update(p.fraction, p.steps, p.force, p.last, p.displacement);
    if (p.last) (*bar)->finish();
  };
  return h;
}

}  // namespace debond
