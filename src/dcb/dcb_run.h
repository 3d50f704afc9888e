// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The DCB test as a library (docs/virtual-tests.md section 4): step a built DCB world
// until the opening reaches its target, sampling opening, pulling force,
// crack tip and the energy ledger, and taking the interface forces at chosen
// openings (Fig. 9); then compare the record with beam theory
// (dcb/beam_theory.h): the elastic compliance before the crack grows, the
// peak force, and the propagation branch. No files are written here: the
// driver (dcb/dcb_driver.h) and the tests take the result.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dcb/beam_theory.h"
#include "dcb/dcb_probe.h"

namespace debond {

/// One sample of the run.
struct DcbSample {
  Real time = 0;  ///< (unit: s)
  std::int64_t step = 0;
  Real opening = 0;  ///< total opening delta (unit: m)
  /// Pulling force, the mean of the two arms, averaged over the time since
  /// the previous sample (impulse / duration: what a load cell of that
  /// bandwidth reads; the instantaneous reaction rings at the frequencies of
  /// the stiff bonds next to the pulled particles) (unit: N).
  Real force = 0;
  Real forceUpper = 0;   ///< upper arm, averaged likewise (unit: N)
  Real forceLower = 0;   ///< lower arm, averaged likewise (unit: N)
  Real forceNow = 0;     ///< mean of the two arms at this step (unit: N)
  Real crackTip = 0;     ///< x of the first unbroken interface bond (unit: m); NaN when none
  Real crackLength = 0;  ///< crack tip minus load line (unit: m)
  Real kinetic = 0;      ///< (unit: J)
  Real strain = 0;       ///< (unit: J)
  Real input = 0;        ///< work put in by the boundaries (unit: J)
  Real damping = 0;      ///< (unit: J)
  Real friction = 0;     ///< (unit: J)
  Real softening = 0;    ///< (unit: J)
  Real imbalance = 0;    ///< EnergyLedger::imbalance (unit: J)
  std::array<std::uint64_t, 3> interface { 0, 0, 0 };  ///< interface bonds intact, yielded, broken
};

/// The interface forces at one opening.
struct DcbProfile {
  Real opening = 0;   ///< (unit: m)
  Real crackTip = 0;  ///< (unit: m)
  Real force = 0;     ///< (unit: N)
  std::vector<InterfaceBondSample> bonds;
};

struct DcbOptions {
  Real targetOpening = 3e-3;          ///< stop at this opening (unit: m), > 0
  std::vector<Real> profileOpenings;  ///< openings for the interface forces (unit: m)
  int samples = 2000;                 ///< about this many samples up to the target
  /// The peak force is sought from this opening on (unit: m): the start at
  /// constant velocity is an impact, whose inertial force spike is no peak.
  Real peakFrom = 0;
  /// Smooth start (unit: s): over this time the pulled ends' velocity rises
  /// from zero to the prescribed one as (1 - cos(pi t / rampTime)) / 2, then
  /// stays constant; 0 = the prescribed velocity from the first step (an
  /// impact that sets the arms ringing in their bending modes).
  Real rampTime = 0;
  /// Called after each sample with the fraction done; may be empty.
  std::function<void(const DcbSample&, double)> onSample;
};

struct DcbResult {
  DcbGeometry geometry;
  std::vector<DcbSample> samples;
  std::vector<DcbProfile> profiles;
  Real peakForce = 0;    ///< largest sample force (unit: N)
  Real peakOpening = 0;  ///< opening at the peak (unit: m)
  std::size_t particleCount = 0;
  std::int64_t steps = 0;
  Real timeStep = 0;  ///< last time step (unit: s)
  double wallSeconds = 0;
  std::string status = "completed";
  std::vector<std::string> errors;  ///< empty when the run completed
  bool ok() const { return errors.empty(); }
};

/// Run the test on a world built from a DCB scenario (buildWorld).
DcbResult runDcb(World& w, const Loading& load, const DcbOptions& options);

/// The DEM record against beam theory.
struct DcbComparison {
  Real initialCrack = 0;  ///< a0: initial tip minus load line (unit: m)
  // Elastic branch (before any interface bond yields).
  Real compliance = 0;           ///< DEM: slope d(delta)/dP of the fit (unit: m/N)
  Real complianceSimple = 0;     ///< 2 a0^3 / (3 E I) (unit: m/N)
  Real complianceCorrected = 0;  ///< Kanninen (unit: m/N)
  Real fitIntercept = 0;         ///< force at zero opening of the fit P = k delta + c (unit: N)
  int elasticSamples = 0;
  // Peak.
  Real peakForce = 0;      ///< DEM (unit: N)
  Real peakOpening = 0;    ///< (unit: m)
  Real peakSimple = 0;     ///< sqrt(G b E I) / a0 (unit: N)
  Real peakCorrected = 0;  ///< sqrt(G b E I) / (a0 + 1/lambda) (unit: N)
  /// The largest force among the quasi-static samples (opening >=
  /// quasiStaticFrom, kinetic <= 1 % of strain energy): the peak of the
  /// static curve when the crack starts by a dynamic burst (unit: N).
  Real quasiStaticPeakForce = 0;
  Real quasiStaticPeakOpening = 0;  ///< (unit: m)
  // Propagation branch: samples with the crack grown by more than
  // `propagationStart` beyond a0, DEM force against P(delta). The force of a
  // crack that advances bond by bond carries a ripple; the errors are taken
  // on the forces averaged over bins of `propagationBin` of opening.
  Real propagationStart = 0;  ///< (unit: m)
  Real propagationBin = 0;    ///< (unit: m)
  int propagationSamples = 0;
  int propagationBins = 0;
  Real propagationFrom = 0;         ///< opening of the first sample on the branch (unit: m)
  Real propagationMeanError = 0;    ///< sum P_DEM / sum P_theory - 1 over the branch (no unit)
  Real propagationMaxError = 0;     ///< largest |bin mean P_DEM / bin mean P_theory - 1| (no unit)
  Real propagationRawMaxError = 0;  ///< largest |P_DEM / P_theory - 1| of one sample (no unit)
  Real finalCrackLength = 0;        ///< DEM at the end (unit: m)
  Real finalCrackLengthTheory = 0;  ///< beam theory at the final opening (unit: m)
  /// Energy dissipated by softening per unit of new crack area (unit: J/m^2):
  /// G if the crack runs as LEFM says (bonds yielding ahead of the tip add to it).
  Real dissipatedPerArea = 0;
  // Quasi-static check.
  Real maxKineticOverStrain = 0;   ///< over the samples with opening >= quasiStaticFrom
  Real quasiStaticFrom = 0;        ///< (unit: m)
  Real endImbalanceOverInput = 0;  ///< |imbalance| / input at the end (no unit)
};

/// Compare. `quasiStaticFrom` (unit: m) is the opening from which the
/// kinetic / strain ratio is checked (the start at constant velocity is never
/// quasi-static); `propagationStart` (unit: m) the crack growth from which
/// the propagation branch is judged, `propagationBin` (unit: m) the width of
/// its opening bins.
DcbComparison compareWithBeamTheory(const DcbResult& run, const DcbBeamTheory& theory,
                                    Real quasiStaticFrom, Real propagationStart,
                                    Real propagationBin = 0.1e-3);

}  // namespace debond
