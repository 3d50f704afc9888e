// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
#include "run/run_state.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

namespace debond {

namespace {

void put(std::ostream& o, Vec2 x) { o << ' ' << x.x << ' ' << x.y; }
void put(std::ostream& o, Vec3 x) { o << ' ' << x.x << ' ' << x.y << ' ' << x.z; }
bool get(std::istream& in, Vec2& x) {
  in >> x.x >> x.y;
  return in && std::isfinite(x.x) && std::isfinite(x.y);
}
bool get(std::istream& in, Vec3& x) {
  in >> x.x >> x.y >> x.z;
  return in && std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z);
}

}  // namespace

template <class V>
std::string RunStateT<V>::encode() const {
  std::ostringstream o;
  o.precision(17);
  o << step << ' ' << estimatedSteps << ' ' << recordEvery << ' ' << historyRows << ' ' << peakForce
    << ' ' << peakDisp << ' ' << matrixYieldAtFirstInterfaceYield << ' ' << nextPictureAt << ' '
    << vtuFrame << ' ' << shotFirstYield << ' ' << shotDebond << ' ' << wallSeconds << ' '
    << loading.bladeWall << ' ' << loading.speed << ' ' << loading.wall << '\n';
  auto list = [&](const std::vector<std::uint32_t>& v) {
    o << v.size();
    for (auto x : v) o << ' ' << x;
    o << '\n';
  };
  list(loading.driven);
  list(loading.held);
  o << start.size();
  for (auto x : start) put(o, x);
  o << '\n' << pictures.size() << '\n';
  for (const auto& p : pictures) o << p << '\n';
  o << "stepping_s " << steppingSeconds << '\n';
  if (!groups.empty()) o << "groups " << groups << '\n';
  return o.str();
}

template <class V>
std::string RunStateT<V>::decode(const std::string& text, std::size_t particles,
                                 std::size_t walls) {
  std::istringstream in(text);
  in >> step >> estimatedSteps >> recordEvery >> historyRows >> peakForce >> peakDisp >>
      matrixYieldAtFirstInterfaceYield >> nextPictureAt >> vtuFrame >> shotFirstYield >>
      shotDebond >> wallSeconds >> loading.bladeWall >> loading.speed >> loading.wall;
  if (!in) return "the counters on its first line are unreadable";
  if (step < 0 || estimatedSteps < 0 || recordEvery < 1 || historyRows < 0 || nextPictureAt < 0 ||
      vtuFrame < 0)
    return "a negative step, row or picture count (or a record interval below 1)";
  for (Real x : {peakForce, peakDisp, matrixYieldAtFirstInterfaceYield, loading.speed})
    if (!std::isfinite(x)) return "a peak force, displacement or speed that is not finite";
  if (!std::isfinite(wallSeconds) || wallSeconds < 0)
    return "a wall time that is negative or not finite";
  if (loading.bladeWall < -1 || loading.bladeWall >= int(walls))
    return fmt::format("blade wall {} of a world with {} walls", loading.bladeWall, walls);
  if (loading.wall < -1 || loading.wall >= int(walls))
    return fmt::format("loading wall {} of a world with {} walls", loading.wall, walls);
  // Each entry takes at least two characters (a separator and a digit).
  auto count = [&](std::size_t& n, const char* what) -> std::string {
    long long v = -1;
    in >> v;
    if (!in) return fmt::format("the {} count is unreadable", what);
    const auto left = in.eof() ? 0 : std::streamoff(text.size()) - std::streamoff(in.tellg());
    if (v < 0 || (v > 0 && std::streamoff(v) > left / 2))
      return fmt::format("the {} count is unreadable or larger than the rest of the text holds",
                         what);
    n = std::size_t(v);
    return {};
  };
  auto list = [&](std::vector<std::uint32_t>& v, const char* what) -> std::string {
    std::size_t n = 0;
    if (std::string e = count(n, what); !e.empty()) return e;
    v.resize(n);
    for (auto& x : v) {
      long long t = -1;
      in >> t;
      if (!in || t < 0 || std::uint64_t(t) >= particles)
        return fmt::format("a {} tag is unreadable or not one of the {} particles", what,
                           particles);
      x = std::uint32_t(t);
    }
    return {};
  };
  if (std::string e = list(loading.driven, "driven"); !e.empty()) return e;
  if (std::string e = list(loading.held, "held"); !e.empty()) return e;
  std::size_t n = 0;
  if (std::string e = count(n, "start position"); !e.empty()) return e;
  if (n != particles) return fmt::format("{} start positions for {} particles", n, particles);
  start.resize(n);
  for (auto& x : start)
    if (!get(in, x)) return "a start position is unreadable or not finite";
  if (std::string e = count(n, "picture"); !e.empty()) return e;
  pictures.resize(n);
  for (auto& p : pictures) {
    in >> p;
    if (!in || p.find('/') != std::string::npos || p == "." || p == "..")
      return "a picture name is unreadable or not a plain file name";
  }
  // Optional lines (absent from older checkpoints), each led by its name:
  // the stepping time so far, and the groups' densities after packing.
  std::string name;
  while (in >> name) {
    if (name == "stepping_s") {
      if (!(in >> steppingSeconds) || !std::isfinite(steppingSeconds) || steppingSeconds < 0)
        return "the stepping time is unreadable, negative or not finite";
    } else if (name == "groups") {
      std::getline(in >> std::ws, groups);
      if (!nlohmann::json::accept(groups)) return "the groups' line is not JSON";
    } else {
      return "unexpected text after the last picture";
    }
  }
  return {};
}

template struct RunStateT<Vec2>;
template struct RunStateT<Vec3>;

}  // namespace debond
