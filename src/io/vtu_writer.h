// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// ParaView output (docs/virtual-tests.md section 7): particles and bonds as VTK XML
// UnstructuredGrid files (.vtu) and a time index (.pvd) over them. The
// writers read plain views (spans) that the caller fills from the engine;
// they never see the engine. Data are inline ASCII: simpler than base64,
// always valid, and exact, since numbers use the shortest round-trip form of
// appendNumber (csv_writer.h). Particles are points with one VTK_VERTEX cell
// each (so ParaView renders and glyphs them); bonds are VTK_LINE cells between
// the particle points. Points are 3D with z = 0. Every file is written
// atomically (writeFileAtomic).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/vec2.h"
#include "core/vec3.h"

namespace debond {

/// Average stress of one particle in 2D (unit: Pa). Written as the
/// 3-component point field "stress" with components xx, yy, xy.
struct Stress2D {
  Real xx = 0;
  Real yy = 0;
  Real xy = 0;
};

/// One extra per-point or per-cell scalar field, one value per entry.
/// A sphere's average stress, symmetric (unit: Pa).
struct Stress3D {
  Real xx = 0, yy = 0, zz = 0, xy = 0, yz = 0, xz = 0;
};

struct VtuScalarField {
  std::string name{};
  std::span<const Real> values{};
};

/// A frame of particles. `pos` and `radius` are required; the other spans are
/// written when non-empty and must then have pos.size() entries.
struct ParticlesVtuView {
  std::span<const Vec2> pos{};            ///< centres (unit: m)
  std::span<const Real> radius{};         ///< (unit: m)
  std::span<const Vec2> velocity{};       ///< (unit: m/s), written with z = 0
  std::span<const std::int32_t> group{};  ///< group id
  std::span<const Stress2D> stress{};     ///< (unit: Pa)
  std::vector<VtuScalarField> extra{};    ///< more Float64 point fields
  std::optional<double> time{};           ///< (unit: s), written as field data "TimeValue"
  // Spheres: set these instead of pos, velocity and stress.
  std::span<const Vec3> pos3{};         ///< centres (unit: m)
  std::span<const Vec3> velocity3{};    ///< (unit: m/s)
  std::span<const Vec3> spin3{};        ///< angular velocity, point data "spin" (unit: rad/s)
  std::span<const Stress3D> stress3{};  ///< (unit: Pa), six components
};

/// A frame of bonds (or contacts). Cells are lines between `points[i[k]]` and
/// `points[j[k]]`. `i`, `j` are required; the other spans are written when
/// non-empty and must then have i.size() entries.
struct BondsVtuView {
  std::span<const Vec2> points{};         ///< usually the particle centres (unit: m)
  std::span<const std::int32_t> i{};      ///< first endpoint, index into points
  std::span<const std::int32_t> j{};      ///< second endpoint, index into points
  std::span<const std::int32_t> kind{};   ///< cell data "kind" (model / group pair label)
  std::span<const std::int32_t> state{};  ///< cell data "state" (intact, yielded, broken...)
  std::span<const Real> force{};        ///< cell data "force" (unit: N), caller's choice of measure
  std::vector<VtuScalarField> extra{};  ///< more Float64 cell fields
  std::optional<double> time{};         ///< (unit: s), field data "TimeValue"
  std::span<const Vec3> points3{};      ///< spheres: set this instead of points (unit: m)
};

/// Write a particle frame. Throws std::invalid_argument on mismatched span
/// sizes and std::runtime_error on I/O failure.
void writeParticlesVtu(const std::filesystem::path& path, const ParticlesVtuView& view);

/// Write a bond frame. Throws std::invalid_argument on mismatched sizes or an
/// endpoint index outside `points`, std::runtime_error on I/O failure.
void writeBondsVtu(const std::filesystem::path& path, const BondsVtuView& view);

/// The .pvd collection that lists the frames of a run for ParaView: one
/// entry per (time, part) with the file name relative to the .pvd's folder.
/// Parts let ParaView show particles (part 0) and bonds (part 1) as two
/// blocks of one time series.
class PvdIndex {
 public:
  struct Entry {
    double time;       ///< (unit: s)
    std::string file;  ///< relative to the .pvd file's folder
    int part;
  };

  /// Append a frame. Entries are written in the order added.
  void add(double time, std::string file, int part = 0);
  /// Drop the entries with time > `time` (resume from a checkpoint at `time`).
  void eraseAfter(double time);
  /// Write the collection atomically. Throws std::runtime_error on failure.
  void write(const std::filesystem::path& path) const;
  /// Read a .pvd written by write() (resume). Throws std::runtime_error.
  static PvdIndex read(const std::filesystem::path& path);

  const std::vector<Entry>& entries() const { return m_entries; }

 private:
  std::vector<Entry> m_entries;
};

}  // namespace debond
