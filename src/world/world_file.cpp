// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Encoding: a header (magic, version, sizes of the per-model records), then
// sections of length-prefixed arrays in a fixed order, then an FNV-1a
// checksum of everything before it. Arrays of plain structs are written as
// their bytes (the header records each struct's size, so a build with a
// different layout refuses the file instead of misreading it).
#include "world/world_file.h"

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include <fmt/format.h>

namespace debond {

namespace {

constexpr char kMagic[8] = {'D', 'E', 'B', 'O', 'N', 'D', 'W', 'F'};

std::uint64_t fnv1a(const char* data, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t k = 0; k < n; ++k) h = (h ^ static_cast<unsigned char>(data[k])) * 1099511628211ull;
  return h;
}

class Writer {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    m_out.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void array(const std::vector<T>& a) {
    pod<std::uint64_t>(a.size());
    if (!a.empty()) m_out.append(reinterpret_cast<const char*>(a.data()), a.size() * sizeof(T));
  }
  void text(const std::string& s) {
    pod<std::uint64_t>(s.size());
    m_out += s;
  }
  std::string& bytes() { return m_out; }

 private:
  std::string m_out;
};

/// Reader that never reads past the end: the first failure is remembered and
/// every later read is a no-op.
class Reader {
 public:
  Reader(const std::string& bytes, std::size_t end) : m_in(bytes), m_end(end) {}
  template <class T>
  void pod(T& v) {
    if (!take(sizeof(T))) return;
    std::memcpy(&v, m_in.data() + m_pos - sizeof(T), sizeof(T));
  }
  template <class T>
  void array(std::vector<T>& a) {
    std::uint64_t n = 0;
    pod(n);
    if (!m_error.empty()) return;
    if (n > (m_end - m_pos) / std::max<std::size_t>(sizeof(T), 1)) {
      m_error = "an array length runs past the end of the file (truncated or corrupt)";
      return;
    }
    a.resize(n);
    if (n && take(n * sizeof(T))) std::memcpy(a.data(), m_in.data() + m_pos - n * sizeof(T), n * sizeof(T));
  }
  void text(std::string& s) {
    std::uint64_t n = 0;
    pod(n);
    if (!m_error.empty()) return;
    if (n > m_end - m_pos) {
      m_error = "a string runs past the end of the file (truncated or corrupt)";
      return;
    }
    s.assign(m_in.data() + m_pos, n);
    m_pos += n;
  }
  const std::string& error() const { return m_error; }
  bool atEnd() const { return m_pos == m_end; }
  void fail(std::string e) {
    if (m_error.empty()) m_error = std::move(e);
  }

 private:
  bool take(std::size_t n) {
    if (!m_error.empty()) return false;
    if (m_end - m_pos < n) {
      m_error = "the file ends early (truncated)";
      return false;
    }
    m_pos += n;
    return true;
  }
  const std::string& m_in;
  std::size_t m_end;
  std::size_t m_pos = 0;
  std::string m_error;
};

/// Visit every serialised field in order; `io` is a Writer or a Reader, and
/// `W` is `const World` or `World`. One list, so writing and reading cannot
/// drift apart.
template <class IO, class W>
void fields(IO& io, W& w) {
  auto& s = w.settings;
  io.pod(s);
  auto& P = w.particles;
  io.array(P.pos);
  io.array(P.vel);
  io.array(P.spin);
  io.array(P.angle);
  io.array(P.force);
  io.array(P.moment);
  io.array(P.radius);
  io.array(P.mass);
  io.array(P.inertia);
  io.array(P.invMass);
  io.array(P.invInertia);
  io.array(P.fixity);
  io.array(P.fixedVel);
  io.array(P.fixedSpin);
  io.array(P.appliedForce);
  io.array(P.appliedMoment);
  io.array(P.group);
  io.array(P.tag);
  io.array(P.tagToIndex);
  std::uint64_t groups = w.groupNames.size();
  io.pod(groups);
  if constexpr (!std::is_const_v<W>) w.groupNames.resize(std::min<std::uint64_t>(groups, 1u << 16));
  for (auto& g : w.groupNames) io.text(g);
  io.array(w.contactLaw);
  std::uint64_t walls = w.walls.size();
  io.pod(walls);
  if constexpr (!std::is_const_v<W>) w.walls.resize(std::min<std::uint64_t>(walls, 1u << 16));
  for (auto& wall : w.walls) {
    io.text(wall.name);
    io.array(wall.points);
    io.pod(wall.displacement);
    io.pod(wall.velocity);
    io.pod(wall.contact);
    io.pod(wall.reference);
    io.pod(wall.force);
    io.pod(wall.moment);
    io.array(wall.velocityTable);
    io.pod(wall.servo);
  }
  std::uint64_t motions = w.boundaryMotions.size();
  io.pod(motions);
  if constexpr (!std::is_const_v<W>)
    w.boundaryMotions.resize(std::min<std::uint64_t>(motions, 1u << 16));
  for (auto& m : w.boundaryMotions) {
    io.array(m.tags);
    io.array(m.table);
    io.pod(m.fixVx);
    io.pod(m.fixVy);
  }
  forEachStore(w.bonds, [&](auto& store) {
    io.array(store.tagI);
    io.array(store.tagJ);
    io.array(store.i);
    io.array(store.j);
    io.array(store.coeffs);
    io.array(store.state);
    io.array(store.kind);
  });
  std::uint64_t kinds = w.bondKindNames.size();
  io.pod(kinds);
  if constexpr (!std::is_const_v<W>) w.bondKindNames.resize(std::min<std::uint64_t>(kinds, 256));
  for (auto& k : w.bondKindNames) io.text(k);
  io.array(w.contacts.pair);
  io.array(w.contacts.shear);
  io.array(w.contacts.kn);
  io.array(w.contacts.ks);
  io.array(w.contacts.mu);
  io.array(w.wallContacts.segment);
  io.array(w.wallContacts.particle);
  io.array(w.wallContacts.shear);
  io.array(w.wallContacts.kn);
  io.array(w.wallContacts.ks);
  io.array(w.wallContacts.mu);
  io.pod(w.energy);
  io.pod(w.time);
  io.pod(w.stepCount);
  io.pod(w.dt);
  io.pod(w.dtEstimate);
  io.pod(w.rebuildCount);
  io.array(w.posAtRebuild);
  io.array(w.wallDispAtRebuild);
  io.pod(w.maxDispSq);
}

/// Record sizes that must match between the writing and the reading build.
std::vector<std::uint32_t> layoutSizes() {
  std::vector<std::uint32_t> sizes = {sizeof(WorldSettings), sizeof(LinearContactParams),
                                      sizeof(EnergyLedger), sizeof(BondState),
                                      sizeof(VelocityPoint), sizeof(WallServo)};
  forEachBondModel([&](auto tag) { sizes.push_back(sizeof(typename decltype(tag)::Model::Coeffs)); });
  return sizes;
}

}  // namespace

std::string encodeWorld(const World& w, const WorldFileExtra& extra) {
  Writer out;
  out.bytes().append(kMagic, sizeof(kMagic));
  out.pod(kWorldFileVersion);
  out.array(layoutSizes());
  fields(out, w);
  out.text(extra);
  const std::uint64_t sum = fnv1a(out.bytes().data(), out.bytes().size());
  out.pod(sum);
  return std::move(out.bytes());
}

std::string decodeWorld(const std::string& bytes, const std::string& source, World& w,
                        WorldFileExtra* extra) {
  auto bad = [&](const std::string& why) { return fmt::format("{}: not a usable debond world file: {}", source, why); };
  if (bytes.size() < sizeof(kMagic) + 4 + 8 || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    return bad("it does not start with the debond world-file signature");
  std::uint32_t version = 0;
  std::memcpy(&version, bytes.data() + sizeof(kMagic), 4);
  if (version != kWorldFileVersion)
    return bad(fmt::format("format version {}, this build reads version {}", version, kWorldFileVersion));
  const std::size_t body = bytes.size() - 8;
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + body, 8);
  if (fnv1a(bytes.data(), body) != stored) return bad("checksum mismatch (truncated or corrupt)");

  Reader in(bytes, body);
  char magic[sizeof(kMagic)];
  in.pod(magic);
  in.pod(version);
  std::vector<std::uint32_t> sizes;
  in.array(sizes);
  if (in.error().empty() && sizes != layoutSizes())
    return bad("written by a build with a different record layout");
  World loaded;
  fields(in, loaded);
  std::string extraText;
  in.text(extraText);
  if (in.error().empty() && !in.atEnd()) in.fail("unexpected bytes after the last section");
  if (!in.error().empty()) return bad(in.error());
  // Consistency: every array of the particle store has one entry per particle.
  const std::size_t n = loaded.particles.pos.size();
  const ParticleStore& P = loaded.particles;
  for (std::size_t size : {P.vel.size(), P.radius.size(), P.mass.size(), P.group.size(), P.tag.size(),
                           P.tagToIndex.size(), P.fixity.size(), P.appliedForce.size()})
    if (size != n) return bad("particle arrays of different lengths");
  bool indicesOk = true;
  forEachStore(loaded.bonds, [&](const auto& store) {
    for (std::size_t b = 0; b < store.size(); ++b)
      indicesOk = indicesOk && store.i[b] < n && store.j[b] < n;
  });
  for (const auto& pr : loaded.contacts.pair) indicesOk = indicesOk && pr.i < n && pr.j < n;
  for (std::uint32_t p : loaded.wallContacts.particle) indicesOk = indicesOk && p < n;
  for (const auto& m : loaded.boundaryMotions)
    for (std::uint32_t t : m.tags) indicesOk = indicesOk && t < n;
  if (!indicesOk) return bad("an interaction refers to a particle that does not exist");
  w = std::move(loaded);
  if (extra) *extra = std::move(extraText);
  return {};
}

void saveWorld(const std::filesystem::path& path, const World& w, const WorldFileExtra& extra) {
  const std::string bytes = encodeWorld(w, extra);
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", tmp.string()));
  }
  std::filesystem::rename(tmp, path);
}

std::string loadWorld(const std::filesystem::path& path, World& w, WorldFileExtra* extra) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fmt::format("{}: cannot open the file", path.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return decodeWorld(ss.str(), path.string(), w, extra);
}

}  // namespace debond
