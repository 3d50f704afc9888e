// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Encoding: a header (magic, version, sizes of the per-model records), then
// sections of length-prefixed arrays in a fixed order, then an FNV-1a
// checksum of everything before it. Arrays of plain structs are written as
// their bytes (the header records each struct's size, so a build with a
// different layout refuses the file instead of misreading it).
#include "world/world_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <type_traits>

#include "world/world3.h"

namespace debond {

namespace {

constexpr char kMagic[8] = {'D', 'E', 'B', 'O', 'N', 'D', 'W', 'F'};
/// The sphere world's signature: a 2D reader meets it and says so, and the
/// reverse, instead of a layout mismatch.
constexpr char kMagic3[8] = {'D', 'E', 'B', 'O', 'N', 'D', 'W', '3'};
constexpr std::uint64_t kMaxGroups = 1u << 16;
constexpr std::uint64_t kMaxWalls = 1u << 16;
constexpr std::uint64_t kMaxBondKinds = 256;  // BondKindId is one byte

std::uint64_t fnv1a(const char* data, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t k = 0; k < n; ++k)
    h = (h ^ static_cast<unsigned char>(data[k])) * 1099511628211ull;
  return h;
}

// The bytes a record has in the file: the object's layout with every
// padding byte zero. Writing an object's own bytes would copy whatever its
// padding happened to hold, so that two identical runs wrote different
// files. A type without padding (a number, Vec2, IndexPair) is its bytes;
// a struct with padding, or one that may gain it, lists its members here, and
// a struct written without such a list does not compile.
template <class T>
constexpr bool kPlainRecord =
    std::is_arithmetic_v<T> || std::is_enum_v<T> || std::is_same_v<T, Vec2> ||
    std::is_same_v<T, IndexPair> || std::is_same_v<T, Vec3> || std::is_same_v<T, WallCandidate3>;
static_assert(sizeof(Vec2) == 2 * sizeof(Real) && sizeof(IndexPair) == 2 * sizeof(std::uint32_t));
static_assert(sizeof(Vec3) == 3 * sizeof(Real) &&
              sizeof(WallCandidate3) == 3 * sizeof(std::uint32_t));

template <class T, class... M>
void imageOf(const T& v, char* out, M T::*... members) {
  // Every member listed: what is left over must be padding, less than one alignment.
  static_assert((sizeof(M) + ...) <= sizeof(T) && sizeof(T) - (sizeof(M) + ...) < alignof(T),
                "a member of this record is missing from its list");
  std::memset(out, 0, sizeof(T));
  const char* base = reinterpret_cast<const char*>(&v);
  ((std::memcpy(out + (reinterpret_cast<const char*>(&(v.*members)) - base), &(v.*members),
                sizeof(v.*members))),
   ...);
}
void image(const WorldSettings& v, char* out) {
  using S = WorldSettings;
  imageOf(v, out, &S::thickness, &S::gravity, &S::localDamping, &S::viscousDamping,
          &S::timeStepSafety, &S::fixedTimeStep, &S::skin, &S::blowUpRatio, &S::sortInterval);
}
void image(const LinearContactParams& v, char* out) {
  using L = LinearContactParams;
  imageOf(v, out, &L::normalStiffness, &L::modulus, &L::stiffnessRatio, &L::friction);
}
void image(const EnergyLedger& v, char* out) {
  using E = EnergyLedger;
  imageOf(v, out, &E::kinetic, &E::strain, &E::wallWork, &E::fixityWork, &E::bodyWork, &E::damping,
          &E::friction, &E::softening, &E::initial, &E::contactFormation);
}
void image(const BondState& v, char* out) {
  using B = BondState;
  imageOf(v, out, &B::normal, &B::shear, &B::moment, &B::plasticDisp, &B::dissipated, &B::status);
}
void image(const ContactBond::Coeffs& v, char* out) {
  using C = ContactBond::Coeffs;
  imageOf(v, out, &C::kn, &C::ks, &C::fnc, &C::fsc);
}
void image(const ParallelBond::Coeffs& v, char* out) {
  using C = ParallelBond::Coeffs;
  imageOf(v, out, &C::kn, &C::ks, &C::kRot, &C::tensileForce, &C::momentArm, &C::shearForce,
          &C::shearSlope);
}
void image(const VelocityPoint& v, char* out) {
  using V = VelocityPoint;
  imageOf(v, out, &V::t, &V::v);
}
void image(const WallServo& v, char* out) {
  using S = WallServo;
  imageOf(v, out, &S::enabled, &S::direction, &S::target, &S::gain, &S::maxSpeed);
}
void image(const World3Settings& v, char* out) {
  using S = World3Settings;
  imageOf(v, out, &S::gravity, &S::localDamping, &S::viscousDamping, &S::timeStepSafety,
          &S::fixedTimeStep, &S::skin, &S::blowUpRatio);
}
void image(const BondState3& v, char* out) {
  using B = BondState3;
  imageOf(v, out, &B::normal, &B::shear, &B::twist, &B::bend, &B::plasticDisp, &B::dissipated,
          &B::status, &B::normalDir);
}
void image(const ParallelBond3::Coeffs& v, char* out) {
  using C = ParallelBond3::Coeffs;
  imageOf(v, out, &C::kn, &C::ks, &C::kTwist, &C::kBend, &C::tensileForce, &C::bendArm,
          &C::twistArm, &C::shearForce, &C::shearSlope);
}
void image(const Facet3& v, char* out) {
  using F = Facet3;
  imageOf(v, out, &F::kind, &F::first, &F::count, &F::normal, &F::origin, &F::boxLo, &F::boxHi,
          &F::neighbourFirst, &F::neighbourCount);
}
void image(const WallLoad3& v, char* out) {
  using L = WallLoad3;
  imageOf(v, out, &L::force, &L::moment);
}
void image(const SofteningBond::Coeffs& v, char* out) {
  using C = SofteningBond::Coeffs;
  imageOf(v, out, &C::kn, &C::ks, &C::fnc, &C::fsc, &C::upMax, &C::area);
}

class Writer {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    if constexpr (kPlainRecord<T>) {
      m_out.append(reinterpret_cast<const char*>(&v), sizeof(T));
    } else {
      char bytes[sizeof(T)];
      image(v, bytes);
      m_out.append(bytes, sizeof(T));
    }
  }
  template <class T>
  void array(const std::vector<T>& a) {
    pod<std::uint64_t>(a.size());
    if constexpr (kPlainRecord<T>) {
      if (!a.empty()) m_out.append(reinterpret_cast<const char*>(a.data()), a.size() * sizeof(T));
    } else {
      for (const T& v : a) pod(v);
    }
  }
  void text(const std::string& s) {
    pod<std::uint64_t>(s.size());
    m_out += s;
  }
  void count(std::uint64_t& n, std::uint64_t, std::size_t, const char*) { pod(n); }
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
    if (n && take(n * sizeof(T)))
      std::memcpy(a.data(), m_in.data() + m_pos - n * sizeof(T), n * sizeof(T));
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
  /// An element count: refused when above `limit` or when the rest of the
  /// file could not hold `n` elements of at least `minBytes` each.
  void count(std::uint64_t& n, std::uint64_t limit, std::size_t minBytes, const char* what) {
    pod(n);
    if (!m_error.empty()) return;
    if (n > limit || n > (m_end - m_pos) / std::max<std::size_t>(minBytes, 1)) {
      m_error = fmt::format(
          "the {} count {} is impossible (at most {}, and the file holds at most "
          "{} more bytes)",
          what, n, limit, m_end - m_pos);
      n = 0;
    }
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
/// The particle arrays, in file order (both dimensions).
template <class IO, class PS>
void particleFields(IO& io, PS& P) {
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
}

/// Group names, bond stores and bond kinds (both dimensions).
template <class IO, class W>
void groupFields(IO& io, W& w) {
  // A string is at least its 8-byte length.
  std::uint64_t groups = w.groupNames.size();
  io.count(groups, kMaxGroups, 8, "group");
  if constexpr (!std::is_const_v<W>) w.groupNames.resize(groups);
  for (auto& g : w.groupNames) io.text(g);
  io.array(w.contactLaw);
}
template <class IO, class W>
void bondFields(IO& io, W& w) {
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
  io.count(kinds, kMaxBondKinds, 8, "bond kind");
  if constexpr (!std::is_const_v<W>) w.bondKindNames.resize(kinds);
  for (auto& k : w.bondKindNames) io.text(k);
}
/// Ledger, clock and neighbour-list bookkeeping (both dimensions).
template <class IO, class W>
void clockFields(IO& io, W& w) {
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

/// Visit every serialised field in order; `io` is a Writer or a Reader, and
/// `W` is `const World` or `World`. One list, so writing and reading cannot
/// drift apart.
template <class IO, class W>
void fields(IO& io, W& w) {
  auto& s = w.settings;
  io.pod(s);
  particleFields(io, w.particles);
  groupFields(io, w);
  // A wall is at least four strings or arrays.
  std::uint64_t walls = w.walls.size();
  io.count(walls, kMaxWalls, 16, "wall");
  if constexpr (!std::is_const_v<W>) w.walls.resize(walls);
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
  // A boundary motion is at least its two 8-byte array lengths.
  std::uint64_t motions = w.boundaryMotions.size();
  io.count(motions, kMaxWalls, 16, "boundary motion");
  if constexpr (!std::is_const_v<W>) w.boundaryMotions.resize(motions);
  for (auto& m : w.boundaryMotions) {
    io.array(m.tags);
    io.array(m.table);
    io.pod(m.fixVx);
    io.pod(m.fixVy);
  }
  bondFields(io, w);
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
  clockFields(io, w);
}

/// The sphere world's fields, in file order.
template <class IO, class W>
void fields3(IO& io, W& w) {
  io.pod(w.settings);
  particleFields(io, w.particles);
  groupFields(io, w);
  std::uint64_t walls = w.walls.size();
  io.count(walls, kMaxWalls, 16, "wall");
  if constexpr (!std::is_const_v<W>) w.walls.resize(walls);
  for (auto& wall : w.walls) {
    io.text(wall.name);
    io.array(wall.facets);
    io.array(wall.vertices);
    io.array(wall.edgeInward);
    io.array(wall.neighbours);
    io.pod(wall.boxLo);
    io.pod(wall.boxHi);
    io.pod(wall.tolerance);
    io.pod(wall.finalized);
    io.pod(wall.displacement);
    io.pod(wall.velocity);
    io.pod(wall.reference);
    io.pod(wall.contact);
    io.pod(wall.load);
  }
  bondFields(io, w);
  io.array(w.contacts.pair);
  io.array(w.contacts.shear);
  io.array(w.contacts.normal);
  io.array(w.contacts.kn);
  io.array(w.contacts.ks);
  io.array(w.contacts.mu);
  io.array(w.wallContacts.candidate);
  io.array(w.wallContacts.shear);
  io.array(w.wallContacts.normal);
  io.array(w.wallContacts.kn);
  io.array(w.wallContacts.ks);
  io.array(w.wallContacts.mu);
  clockFields(io, w);
}

/// Record sizes that must match between the writing and the reading build.
std::vector<std::uint32_t> layoutSizes() {
  std::vector<std::uint32_t> sizes = {sizeof(WorldSettings), sizeof(LinearContactParams),
                                      sizeof(EnergyLedger),  sizeof(BondState),
                                      sizeof(VelocityPoint), sizeof(WallServo)};
  forEachBondModel(
      [&](auto tag) { sizes.push_back(sizeof(typename decltype(tag)::Model::Coeffs)); });
  return sizes;
}

std::vector<std::uint32_t> layoutSizes3() {
  std::vector<std::uint32_t> sizes = {sizeof(World3Settings), sizeof(LinearContactParams),
                                      sizeof(EnergyLedger),   sizeof(BondState3),
                                      sizeof(Facet3),         sizeof(WallLoad3)};
  BondModels3::forEach(
      [&](auto tag) { sizes.push_back(sizeof(typename decltype(tag)::Model::Coeffs)); });
  return sizes;
}

bool finite(Real x) { return std::isfinite(x); }
bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
template <class T>
bool allFinite(const std::vector<T>& a) {
  return std::all_of(a.begin(), a.end(), [](const T& x) { return finite(x); });
}

/// What makes a parsed world unusable (every index, count and permutation is
/// checked, so that a file with a valid checksum but inconsistent content
/// cannot crash the step), or an empty string.
template <class D>
std::string particleInconsistency(const ParticleStoreT<D>& P, std::size_t groupCount) {
  const std::size_t n = P.pos.size();
  if (n >= std::numeric_limits<std::uint32_t>::max())
    return fmt::format("{} particles, more than a 32-bit index can address", n);
  const std::pair<const char*, std::size_t> sizes[] = {{"velocity", P.vel.size()},
                                                       {"spin", P.spin.size()},
                                                       {"angle", P.angle.size()},
                                                       {"force", P.force.size()},
                                                       {"moment", P.moment.size()},
                                                       {"radius", P.radius.size()},
                                                       {"mass", P.mass.size()},
                                                       {"inertia", P.inertia.size()},
                                                       {"inverse mass", P.invMass.size()},
                                                       {"inverse inertia", P.invInertia.size()},
                                                       {"fixity", P.fixity.size()},
                                                       {"prescribed velocity", P.fixedVel.size()},
                                                       {"prescribed spin", P.fixedSpin.size()},
                                                       {"applied force", P.appliedForce.size()},
                                                       {"applied moment", P.appliedMoment.size()},
                                                       {"group", P.group.size()},
                                                       {"tag", P.tag.size()},
                                                       {"tag-to-index", P.tagToIndex.size()}};
  for (const auto& [name, size] : sizes)
    if (size != n)
      return fmt::format("particle arrays of different lengths ({} positions, {} {} entries)", n,
                         size, name);
  for (std::size_t p = 0; p < n; ++p) {
    if (P.tag[p] >= n)
      return fmt::format("particle {} has tag {}, outside the tag-to-index map of {} entries", p,
                         P.tag[p], n);
    if (P.tagToIndex[P.tag[p]] != p)
      return fmt::format("the tags are not a permutation: tag {} of particle {} maps to index {}",
                         P.tag[p], p, P.tagToIndex[P.tag[p]]);
    if (P.group[p] < 0 || std::size_t(P.group[p]) >= groupCount)
      return fmt::format("particle {} has group {}, but the file names {} groups", p, P.group[p],
                         groupCount);
    if (!(P.radius[p] > 0) || !finite(P.radius[p]) || !(P.mass[p] > 0) || !finite(P.mass[p]) ||
        !(P.inertia[p] > 0) || !finite(P.inertia[p]))
      return fmt::format("particle {} has a radius, mass or inertia that is not finite and > 0", p);
    constexpr unsigned known = D::kDim == 2 ? (kFixVx | kFixVy | kFixSpin)
                                            : (kFixVx | kFixVy | kFixVz | kFixWx | kFixWy | kFixWz);
    if (P.fixity[p] > known)
      return fmt::format("particle {} has unknown fixity bits {}", p, int(P.fixity[p]));
  }
  if (!allFinite(P.pos) || !allFinite(P.vel) || !allFinite(P.spin) || !allFinite(P.angle) ||
      !allFinite(P.invMass) || !allFinite(P.invInertia) || !allFinite(P.fixedVel) ||
      !allFinite(P.fixedSpin) || !allFinite(P.appliedForce) || !allFinite(P.appliedMoment))
    return "a particle's state is not finite";
  return {};
}

/// The bond stores' indices, tags, kinds and states against the particles.
template <class W>
std::string bondInconsistency(const W& w) {
  const auto& P = w.particles;
  const std::size_t n = P.pos.size();
  std::string why;
  std::size_t model = 0;
  forEachStore(w.bonds, [&](const auto& store) {
    const std::size_t m = store.i.size();
    if (!why.empty()) return;
    if (store.j.size() != m || store.tagI.size() != m || store.tagJ.size() != m ||
        store.coeffs.size() != m || store.state.size() != m || store.kind.size() != m) {
      why = fmt::format("the arrays of bond model {} differ in length", model);
      return;
    }
    for (std::size_t b = 0; b < m && why.empty(); ++b) {
      if (store.i[b] >= n || store.j[b] >= n || store.i[b] == store.j[b])
        why = fmt::format("bond {} of model {} joins particles {} and {} (of {})", b, model,
                          store.i[b], store.j[b], n);
      else if (store.tagI[b] >= n || store.tagJ[b] >= n ||
               P.tagToIndex[store.tagI[b]] != store.i[b] ||
               P.tagToIndex[store.tagJ[b]] != store.j[b])
        why = fmt::format("bond {} of model {}: its tags {} and {} do not match its particles", b,
                          model, store.tagI[b], store.tagJ[b]);
      else if (store.kind[b] >= w.bondKindNames.size())
        why = fmt::format("bond {} of model {} has kind {}, but the file names {} kinds", b, model,
                          int(store.kind[b]), w.bondKindNames.size());
      else if (static_cast<int>(store.state[b].status) > static_cast<int>(BondStatus::Broken))
        why = fmt::format("bond {} of model {} has an unknown status", b, model);
    }
    ++model;
  });
  return why;
}

/// The clock and the rebuild bookkeeping.
template <class W>
std::string clockInconsistency(const W& w) {
  const std::size_t n = w.particles.pos.size();
  if (w.stepCount < 0) return fmt::format("a negative step count {}", w.stepCount);
  if (w.rebuildCount < 0) return fmt::format("a negative rebuild count {}", w.rebuildCount);
  if (!finite(w.time) || w.time < 0) return "the time is negative or not finite";
  if (!finite(w.dt) || w.dt < 0 || !finite(w.dtEstimate) || w.dtEstimate < 0)
    return "the time step or its estimate is negative or not finite";
  if (!finite(w.maxDispSq) || w.maxDispSq < 0)
    return "the displacement since the last rebuild is not finite";
  if (w.posAtRebuild.size() != n)
    return fmt::format("{} positions at the last rebuild for {} particles", w.posAtRebuild.size(),
                       n);
  if (w.wallDispAtRebuild.size() != w.walls.size())
    return fmt::format("{} wall displacements at the last rebuild for {} walls",
                       w.wallDispAtRebuild.size(), w.walls.size());
  return {};
}

std::string inconsistency(const World& w) {
  const ParticleStore& P = w.particles;
  const std::size_t n = P.pos.size();
  if (std::string why = particleInconsistency(P, w.groupNames.size()); !why.empty()) return why;
  const std::size_t groups = w.groupNames.size();
  if (w.contactLaw.size() != groups * groups)
    return fmt::format("{} contact laws for {} groups (expected {})", w.contactLaw.size(), groups,
                       groups * groups);
  std::size_t segments = 0;
  for (const Wall& wall : w.walls) {
    if (wall.points.size() < 2) return fmt::format("wall '{}' has fewer than 2 points", wall.name);
    if (!allFinite(wall.points) || !finite(wall.displacement) || !finite(wall.velocity))
      return fmt::format("wall '{}' has a coordinate that is not finite", wall.name);
    segments += wall.segmentCount();
  }
  if (std::string why = bondInconsistency(w); !why.empty()) return why;
  const ContactStore& C = w.contacts;
  const std::size_t nc = C.pair.size();
  if (C.shear.size() != nc || C.kn.size() != nc || C.ks.size() != nc || C.mu.size() != nc)
    return "the contact arrays differ in length";
  for (std::size_t c = 0; c < nc; ++c)
    if (C.pair[c].i >= n || C.pair[c].j >= n || C.pair[c].i >= C.pair[c].j)
      return fmt::format("contact {} joins particles {} and {} (of {})", c, C.pair[c].i,
                         C.pair[c].j, n);
    else if (c > 0 &&
             std::tie(C.pair[c - 1].i, C.pair[c - 1].j) >= std::tie(C.pair[c].i, C.pair[c].j))
      return fmt::format("the contacts are not sorted by particle pair (contact {})", c);
  const WallContactStore& WC = w.wallContacts;
  const std::size_t nw = WC.particle.size();
  if (WC.segment.size() != nw || WC.shear.size() != nw || WC.kn.size() != nw ||
      WC.ks.size() != nw || WC.mu.size() != nw)
    return "the wall-contact arrays differ in length";
  for (std::size_t c = 0; c < nw; ++c)
    if (WC.particle[c] >= n || WC.segment[c] >= segments)
      return fmt::format("wall contact {} names particle {} (of {}) and segment {} (of {})", c,
                         WC.particle[c], n, WC.segment[c], segments);
    else if (c > 0 && std::tie(WC.segment[c - 1], WC.particle[c - 1]) >=
                          std::tie(WC.segment[c], WC.particle[c]))
      return fmt::format("the wall contacts are not sorted by segment and particle (contact {})",
                         c);
  for (std::size_t k = 0; k < w.boundaryMotions.size(); ++k) {
    const BoundaryMotion& m = w.boundaryMotions[k];
    for (std::size_t t = 0; t < m.tags.size(); ++t)
      if (m.tags[t] >= n || (t > 0 && m.tags[t - 1] >= m.tags[t]))
        return fmt::format("boundary motion {} names particle tag {} (of {}) out of order or range",
                           k, m.tags[t], n);
  }
  if (std::string why = clockInconsistency(w); !why.empty()) return why;
  const WorldSettings& s = w.settings;
  if (!(s.thickness > 0) || !finite(s.thickness) ||
      !(s.timeStepSafety > 0 && s.timeStepSafety <= 1) || !(s.fixedTimeStep >= 0) ||
      !finite(s.fixedTimeStep) || s.sortInterval < 0)
    return "the world settings are out of range (thickness, time step, sort interval)";
  return {};
}

std::string inconsistency(const World3& w) {
  const ParticleStore3& P = w.particles;
  const std::size_t n = P.pos.size();
  if (std::string why = particleInconsistency(P, w.groupNames.size()); !why.empty()) return why;
  const std::size_t groups = w.groupNames.size();
  if (w.contactLaw.size() != groups * groups)
    return fmt::format("{} contact laws for {} groups (expected {})", w.contactLaw.size(), groups,
                       groups * groups);
  for (const Wall3& wall : w.walls) {
    if (!wall.finalized || wall.facets.empty())
      return fmt::format("wall '{}' has no facets or was not finished", wall.name);
    if (wall.edgeInward.size() != wall.vertices.size() || !allFinite(wall.vertices) ||
        !allFinite(wall.edgeInward) || !finite(wall.displacement) || !finite(wall.velocity) ||
        !finite(wall.reference))
      return fmt::format("wall '{}' has inconsistent or non-finite geometry", wall.name);
    for (const Facet3& f : wall.facets)
      if (f.first > wall.vertices.size() || f.count > wall.vertices.size() - f.first ||
          (f.kind == FacetKind::Polygon && f.count < 3) || f.kind > FacetKind::Plane ||
          f.neighbourFirst > wall.neighbours.size() ||
          f.neighbourCount > wall.neighbours.size() - f.neighbourFirst || !finite(f.normal) ||
          !finite(f.origin))
        return fmt::format("wall '{}' has a facet outside its vertex or neighbour lists",
                           wall.name);
    for (std::uint32_t k : wall.neighbours)
      if (k >= wall.facets.size())
        return fmt::format("wall '{}' names facet {} of {}", wall.name, k, wall.facets.size());
  }
  if (std::string why = bondInconsistency(w); !why.empty()) return why;
  const ContactStore3& C = w.contacts;
  const std::size_t nc = C.pair.size();
  if (C.shear.size() != nc || C.normal.size() != nc || C.kn.size() != nc || C.ks.size() != nc ||
      C.mu.size() != nc)
    return "the contact arrays differ in length";
  for (std::size_t c = 0; c < nc; ++c)
    if (C.pair[c].i >= n || C.pair[c].j >= n || C.pair[c].i >= C.pair[c].j)
      return fmt::format("contact {} joins particles {} and {} (of {})", c, C.pair[c].i,
                         C.pair[c].j, n);
    else if (c > 0 &&
             std::tie(C.pair[c - 1].i, C.pair[c - 1].j) >= std::tie(C.pair[c].i, C.pair[c].j))
      return fmt::format("the contacts are not sorted by particle pair (contact {})", c);
  const WallContactStore3& WC = w.wallContacts;
  const std::size_t nw = WC.candidate.size();
  if (WC.shear.size() != nw || WC.normal.size() != nw || WC.kn.size() != nw || WC.ks.size() != nw ||
      WC.mu.size() != nw)
    return "the wall-contact arrays differ in length";
  for (std::size_t c = 0; c < nw; ++c) {
    const WallCandidate3& k = WC.candidate[c];
    if (k.wall >= w.walls.size() || k.facet >= w.walls[k.wall].facets.size() || k.sphere >= n)
      return fmt::format("wall contact {} names wall {}, facet {}, sphere {} out of range", c,
                         k.wall, k.facet, k.sphere);
    const WallCandidate3& prev = WC.candidate[c > 0 ? c - 1 : 0];
    if (c > 0 &&
        std::tie(prev.wall, prev.facet, prev.sphere) >= std::tie(k.wall, k.facet, k.sphere))
      return fmt::format("the wall contacts are not sorted (contact {})", c);
  }
  if (std::string why = clockInconsistency(w); !why.empty()) return why;
  const World3Settings& s = w.settings;
  if (!(s.timeStepSafety > 0 && s.timeStepSafety <= 1) || !(s.fixedTimeStep >= 0) ||
      !finite(s.fixedTimeStep) || !(s.localDamping >= 0 && s.localDamping < 1))
    return "the world settings are out of range (time step, damping)";
  return {};
}

/// What the codec of each world type needs: its signature, its layout and
/// its field list; the other dimension's signature for the message.
struct Codec2 {
  static constexpr const char* kMagicOf = kMagic;
  static constexpr const char* kOther = kMagic3;
  static constexpr const char* kName = "2D (disc)";
  static constexpr const char* kOtherName = "3D (sphere)";
  static std::vector<std::uint32_t> sizes() { return layoutSizes(); }
  template <class IO, class W>
  static void visit(IO& io, W& w) {
    fields(io, w);
  }
};
struct Codec3 {
  static constexpr const char* kMagicOf = kMagic3;
  static constexpr const char* kOther = kMagic;
  static constexpr const char* kName = "3D (sphere)";
  static constexpr const char* kOtherName = "2D (disc)";
  static std::vector<std::uint32_t> sizes() { return layoutSizes3(); }
  template <class IO, class W>
  static void visit(IO& io, W& w) {
    fields3(io, w);
  }
};
template <class W>
using CodecOf = std::conditional_t<std::is_same_v<W, World3>, Codec3, Codec2>;

template <class W>
std::string encodeAny(const W& w, const WorldFileExtra& extra) {
  using C = CodecOf<W>;
  Writer out;
  out.bytes().append(C::kMagicOf, sizeof(kMagic));
  out.pod(kWorldFileVersion);
  out.array(C::sizes());
  C::visit(out, w);
  out.text(extra);
  const std::uint64_t sum = fnv1a(out.bytes().data(), out.bytes().size());
  out.pod(sum);
  return std::move(out.bytes());
}

template <class W>
std::string decodeAny(const std::string& bytes, const std::string& source, W& w,
                      WorldFileExtra* extra) {
  using C = CodecOf<W>;
  auto bad = [&](const std::string& why) {
    return fmt::format("{}: not a usable debond world file: {}", source, why);
  };
  if (bytes.size() >= sizeof(kMagic) && std::memcmp(bytes.data(), C::kOther, sizeof(kMagic)) == 0)
    return fmt::format(
        "{}: this is a {} world file; it cannot be loaded as a {} world (give a scenario of the "
        "same dimension)",
        source, C::kOtherName, C::kName);
  if (bytes.size() < sizeof(kMagic) + 4 + 8 ||
      std::memcmp(bytes.data(), C::kMagicOf, sizeof(kMagic)) != 0)
    return bad("it does not start with the debond world-file signature");
  std::uint32_t version = 0;
  std::memcpy(&version, bytes.data() + sizeof(kMagic), 4);
  if (version != kWorldFileVersion)
    return bad(
        fmt::format("format version {}, this build reads version {}", version, kWorldFileVersion));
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
  if (in.error().empty() && sizes != C::sizes())
    return bad("written by a build with a different record layout");
  W loaded;
  C::visit(in, loaded);
  std::string extraText;
  in.text(extraText);
  if (in.error().empty() && !in.atEnd()) in.fail("unexpected bytes after the last section");
  if (!in.error().empty()) return bad(in.error());
  // A world saved before its first neighbour list has no rebuild positions;
  // the current ones stand for them (the next rebuild replaces them).
  if (loaded.posAtRebuild.empty() && loaded.wallDispAtRebuild.empty()) {
    loaded.posAtRebuild = loaded.particles.pos;
    for (const auto& wall : loaded.walls) loaded.wallDispAtRebuild.push_back(wall.displacement);
  }
  if (const std::string why = inconsistency(loaded); !why.empty()) return bad(why);
  w = std::move(loaded);
  if (extra) *extra = std::move(extraText);
  return {};
}

template <class W>
void saveAny(const std::filesystem::path& path, const W& w, const WorldFileExtra& extra) {
  if (path.native().find('\0') != std::string::npos)
    throw std::invalid_argument("a world file path contains a NUL byte");
  const std::string bytes = encodeAny(w, extra);
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.close();  // a full disk shows at the last flush, here, not in the destructor
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw std::runtime_error(fmt::format("cannot write {}", tmp.string()));
    }
  }
  std::filesystem::rename(tmp, path);
}

template <class W>
std::string loadAny(const std::filesystem::path& path, W& w, WorldFileExtra* extra) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fmt::format("{}: cannot open the file", path.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return decodeAny(ss.str(), path.string(), w, extra);
}

}  // namespace

std::string encodeWorld(const World& w, const WorldFileExtra& extra) { return encodeAny(w, extra); }
std::string encodeWorld(const World3& w, const WorldFileExtra& extra) {
  return encodeAny(w, extra);
}
std::string decodeWorld(const std::string& bytes, const std::string& source, World& w,
                        WorldFileExtra* extra) {
  return decodeAny(bytes, source, w, extra);
}
std::string decodeWorld(const std::string& bytes, const std::string& source, World3& w,
                        WorldFileExtra* extra) {
  return decodeAny(bytes, source, w, extra);
}
void saveWorld(const std::filesystem::path& path, const World& w, const WorldFileExtra& extra) {
  saveAny(path, w, extra);
}
void saveWorld(const std::filesystem::path& path, const World3& w, const WorldFileExtra& extra) {
  saveAny(path, w, extra);
}
std::string loadWorld(const std::filesystem::path& path, World& w, WorldFileExtra* extra) {
  return loadAny(path, w, extra);
}
std::string loadWorld(const std::filesystem::path& path, World3& w, WorldFileExtra* extra) {
  return loadAny(path, w, extra);
}

}  // namespace debond
