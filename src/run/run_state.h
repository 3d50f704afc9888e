// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The run driver's own state: counters, the peak, the pictures taken, the
// loading record and the start positions. It is stored as text in each
// checkpoint beside the world and checked item by item when read back.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/vec2.h"
#include "core/vec3.h"
#include "setup/build_world.h"

namespace debond {

/// Everything the run driver carries from step to step besides the world; it
/// is stored in the checkpoint beside the world. `V` is the position type of
/// the world's dimension (Vec2 for World, Vec3 for World3).
template <class V>
struct RunStateT {
  std::int64_t step = 0;
  std::int64_t estimatedSteps = 0;  ///< from the first dt; sets the history interval
  std::int64_t recordEvery = 1;
  std::int64_t historyRows = 0;
  Real peakForce = 0, peakDisp = 0;
  Real matrixYieldAtFirstInterfaceYield = 0;
  int nextPictureAt = 0;
  int vtuFrame = 0;
  bool shotFirstYield = false, shotDebond = false;
  double wallSeconds = 0;      ///< wall time of the earlier parts of a resumed run
  double steppingSeconds = 0;  ///< time inside the step itself, all parts of the run
  Loading loading;
  std::vector<V> start;  ///< particle positions at the start, by tag
  std::vector<std::string> pictures;
  std::string groups;  ///< the groups' densities after packing, as one line of JSON

  /// The state as the text of a checkpoint's run-state record.
  std::string encode() const;

  /// Parse the text of encode(); an empty string on success, else what is
  /// wrong. Every count is checked against what the rest of the text could
  /// hold, every tag against the world's `particles` and the blade against
  /// its `walls`, before anything is sized by it.
  std::string decode(const std::string& text, std::size_t particles, std::size_t walls);
};

using RunState = RunStateT<Vec2>;
using RunState3 = RunStateT<Vec3>;
extern template struct RunStateT<Vec2>;
extern template struct RunStateT<Vec3>;

}  // namespace debond
