// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The bond stage of a step: one homogeneous loop per bond model (one inline
// law, no dispatch per bond), in parallel over fixed blocks of bonds.
#pragma once

#include <algorithm>
#include <concepts>
#include <vector>

#include "core/parallel.h"
#include "forces/force_target.h"
#include "laws/bond_common.h"
#include "laws/contact_frame.h"

namespace debond {

struct BondStageTotals {
  Real dissipated = 0;
  bool events = false;
};

/// A model whose elastic step can run in the lanes of a vector loop:
/// elasticStep(c, f, s, q) gives the forces of an intact bond and whether
/// step() would keep them as they are, keepElastic(s, q) the state it then
/// leaves (see ParallelBond::elasticStep).
template <class M>
concept VectorBondModel = requires(const typename M::Coeffs& c, const ContactFrame& f,
                                   const BondState& s, BondState& w, FrameForce& q) {
  { M::elasticStep(c, f, s, q) } -> std::same_as<bool>;
  M::keepElastic(w, q);
};

/// A value in a slot of 64 bytes: an array of them is one the vectoriser
/// can load in lanes (GCC 12 loads groups of a power of two elements only;
/// some Coeffs are 48 bytes).
template <class T>
struct alignas(64) Slot {
  T v;
};

/// The vector pass over a run of bonds: per bond, the elastic step's forces
/// in the contact frame and in world axes, and whether the bond is intact
/// and stays elastic. The states are first copied into structure-of-arrays
/// (BondState is 48 bytes), Coeffs not of 64 bytes into 64-byte slots.
template <class M, std::size_t N>
struct ElasticRun {
  static constexpr bool kSlotCoeffs = sizeof(typename M::Coeffs) != 64;
  alignas(64) Real stateNormal[N], stateShear[N], stateMoment[N], statePlastic[N];
  alignas(64) Real normal[N], shear[N], moment[N], fx[N], fy[N], momentI[N], momentJ[N];
  alignas(64) std::int64_t status[N], elastic[N];
  Slot<typename M::Coeffs> coeffs[kSlotCoeffs ? N : 1];
};

template <class M, std::size_t N>
void elasticPass(ElasticRun<M, N>& out, const FrameBatch<N>& frames, std::size_t count,
                 const typename M::Coeffs* coeffs, const BondState* state) {
  for (std::size_t k = 0; k < count; ++k) {
    out.stateNormal[k] = state[k].normal;
    out.stateShear[k] = state[k].shear;
    out.stateMoment[k] = state[k].moment;
    out.statePlastic[k] = state[k].plasticDisp;
    out.status[k] = static_cast<std::int64_t>(state[k].status);
  }
  if constexpr (ElasticRun<M, N>::kSlotCoeffs)
    for (std::size_t k = 0; k < count; ++k) out.coeffs[k].v = coeffs[k];
#pragma GCC ivdep
  for (std::size_t k = 0; k < count; ++k) {
    BondState s;
    s.normal = out.stateNormal[k];
    s.shear = out.stateShear[k];
    s.moment = out.stateMoment[k];
    s.plasticDisp = out.statePlastic[k];
    const ContactFrame f = frames.frame(k);
    FrameForce q;
    bool elastic;
    if constexpr (ElasticRun<M, N>::kSlotCoeffs)
      elastic = M::elasticStep(out.coeffs[k].v, f, s, q);
    else
      elastic = M::elasticStep(coeffs[k], f, s, q);
    const Vec2 fj = forceOnJ(f, q);
    out.normal[k] = q.normal;
    out.shear[k] = q.shear;
    out.moment[k] = q.moment;
    out.fx[k] = fj.x;
    out.fy[k] = fj.y;
    out.momentI[k] = momentOnI(f, q);
    out.momentJ[k] = momentOnJ(f, q);
    out.elastic[k] = elastic & (out.status[k] != static_cast<std::int64_t>(BondStatus::Broken));
  }
}

/// The scatter of a block's bonds onto the particles on one thread, with
/// the sums of the current first particle i held in registers while
/// consecutive bonds share it (bonds come ordered by i): each particle
/// still receives the same additions in the same order, but the chain of
/// additions to one particle no longer goes through memory bond by bond.
/// A bond's j is never its own i, so the held particle is never written
/// through memory while held.
class BondScatter {
 public:
  explicit BondScatter(const ForceTarget& t) : m_t(t) {}
  ~BondScatter() { flush(); }
  BondScatter(const BondScatter&) = delete;
  BondScatter& operator=(const BondScatter&) = delete;

  void deliver(std::size_t r, std::uint32_t i, std::uint32_t j, const ForceRecord& rec) {
    if (!m_t.scatter) {
      m_t.records[r] = rec;
      return;
    }
    if (i != m_i) {
      flush();
      m_i = i;
      m_force = m_t.force[i];
      m_moment = m_t.moment[i];
    }
    m_force -= rec.fj;
    m_moment += rec.mi;
    m_t.force[j] += rec.fj;
    m_t.moment[j] += rec.mj;
  }
  void deliver(std::size_t r, std::uint32_t i, std::uint32_t j, const ContactFrame& f,
               const FrameForce& q) {
    deliver(r, i, j, ForceRecord{forceOnJ(f, q), momentOnI(f, q), momentOnJ(f, q)});
  }
  void flush() {
    if (m_i == kNone) return;
    m_t.force[m_i] = m_force;
    m_t.moment[m_i] = m_moment;
    m_i = kNone;
  }

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  const ForceTarget& m_t;
  std::uint32_t m_i = kNone;
  Vec2 m_force{};
  Spin m_moment = 0;
};

/// Which loop evaluateBonds runs: the law bond by bond (the default), or the
/// elastic step of runs of bonds in vector lanes where the model has one,
/// the law finishing the others. Both give the same bits. On the machine
/// the figures of bench/results come from (AMD EPYC, GCC 12, AVX-512) the
/// vector path is the slower (bench/bond_stage_bench.cpp measures both):
/// the law is a handful of operations, and copying the 48-byte states into
/// lanes costs more than it saves.
enum class BondPath { Vector, Scalar };

/// One bond model's loop of a step into `target`, whose records for this
/// store start at `offset`.
template <BondPath kPath = BondPath::Scalar, class Store>
BondStageTotals evaluateBonds(Store& B, const ForceTarget& target, std::size_t offset, Real dt,
                              std::vector<Real>& partial) {
  using M = typename Store::Model;
  const std::size_t blocks = blockCount(B.size(), kStageBlock);
  partial.assign(2 * std::max<std::size_t>(blocks, 1), 0);
  Real* partialOut = partial.data();
  parallelForBlocks(
      B.size(), kStageBlock, [&](std::size_t begin, std::size_t end, std::size_t blk) {
        const ForceTarget t = target;
        const std::uint32_t* bi = B.i.data();
        const std::uint32_t* bj = B.j.data();
        const typename M::Coeffs* coeffs = B.coeffs.data();
        BondState* state = B.state.data();
        Real dissipated = 0, events = 0;
        // In runs of bonds: the frames first, in one vectorised loop over the
        // run (gathers, independent square roots and divisions), then the laws.
        FrameBatch<64> frames;
        BondScatter scatter(t);
        if constexpr (kPath == BondPath::Vector && VectorBondModel<M>) {
          // The laws too: the elastic step of every bond of the run in vector
          // lanes, then in bond order the state, the scalar law for the few
          // that break or yield (step() redoes them from the unchanged state)
          // and the forces onto the particles, each particle receiving its
          // additions in the same order as ever.
          ElasticRun<M, 64> run;
          for (std::size_t first = begin; first < end; first += frames.kSize) {
            const std::size_t count = std::min(end - first, frames.kSize);
            makeFrames(frames, count, bi + first, bj + first, t.pos, t.radius, t.vel, t.spin, dt);
            elasticPass<M>(run, frames, count, coeffs + first, state + first);
            for (std::size_t k = 0; k < count; ++k) {
              const std::size_t b = first + k;
              BondState& s = state[b];
              if (run.elastic[k]) {
                M::keepElastic(s, FrameForce{run.normal[k], run.shear[k], run.moment[k]});
                scatter.deliver(
                    offset + b, bi[b], bj[b],
                    ForceRecord{{run.fx[k], run.fy[k]}, run.momentI[k], run.momentJ[k]});
                continue;
              }
              if (s.status == BondStatus::Broken) {
                t.clear(offset + b);
                continue;
              }
              const ContactFrame f = frames.frame(k);
              const BondStepResult r = M::step(coeffs[b], f, s);
              dissipated += r.dissipated;
              if (r.broke || r.yielded) events += 1;
              scatter.deliver(offset + b, bi[b], bj[b], f, r.force);
            }
          }
        } else {
          for (std::size_t run = begin; run < end; run += frames.kSize) {
            const std::size_t count = std::min(end - run, frames.kSize);
            makeFrames(frames, count, bi + run, bj + run, t.pos, t.radius, t.vel, t.spin, dt);
            for (std::size_t k = 0; k < count; ++k) {
              const std::size_t b = run + k;
              BondState& s = state[b];
              if (s.status == BondStatus::Broken) {
                t.clear(offset + b);
                continue;
              }
              const ContactFrame f = frames.frame(k);
              const BondStepResult r = M::step(coeffs[b], f, s);
              dissipated += r.dissipated;
              if (r.broke || r.yielded) events += 1;
              scatter.deliver(offset + b, bi[b], bj[b], f, r.force);
            }
          }
        }
        scatter.flush();
        partialOut[2 * blk] = dissipated;
        partialOut[2 * blk + 1] = events;
      });
  BondStageTotals t;
  for (std::size_t blk = 0; blk < blocks; ++blk) {
    t.dissipated += partial[2 * blk];
    t.events = t.events || partial[2 * blk + 1] > 0;
  }
  return t;
}

}  // namespace debond
