// The names and parameter schemas of the strategies, so the world loader can reject
// unknown names and keys (with "did you mean") and fill in the papers' defaults, and
// check_world can check a world against them. The catalog is data: strategies/ provides it.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "hunt/problem.h"
#include "hunt/world_spec.h"

namespace hunt {

struct ParamInfo {
  enum class Type { Number, Integer, Bool };
  std::string name;
  double default_value = 0.0;
  Type type = Type::Number;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  // true: value must be > lo (else >= lo)
  bool hi_open = false;
  double multiple_of = 0.0;  // > 0: the value must be a whole multiple of this (Q: 4)
  std::string help;

  // x lies below or above the range (NaN lies outside both ways).
  bool below(double x) const { return lo_open ? !(x > lo) : !(x >= lo); }
  bool above(double x) const { return hi_open ? !(x < hi) : !(x <= hi); }
};

struct StrategyInfo {
  enum class Kind { Team, Evader };
  std::string name;
  Kind kind = Kind::Team;
  std::string summary;
  int min_robots = 1;
  int max_robots = std::numeric_limits<int>::max();
  // Hunting strategies (bcsla/lilcs) end with capture; the DDR paper's do not.
  bool capture_applies = true;
  // Kinematics the agents driven by this strategy must have.
  std::vector<Kinematics> kinematics{Kinematics::Step};
  std::vector<ParamInfo> params;
  // What this strategy needs of a world beyond its parameters' ranges (the DDR's goal band
  // within the robot's sensing range), as check_world's problems; empty: nothing more. Called
  // only for a world whose strategies and parameters are otherwise fine.
  std::function<std::vector<Problem>(const WorldSpec&)> check;

  const ParamInfo* param(const std::string& key) const {
    for (const auto& p : params)
      if (p.name == key) return &p;
    return nullptr;
  }
};

struct StrategyCatalog {
  std::vector<StrategyInfo> strategies;

  const StrategyInfo* find(StrategyInfo::Kind kind, const std::string& name) const {
    for (const auto& s : strategies)
      if (s.kind == kind && s.name == name) return &s;
    return nullptr;
  }
  std::vector<std::string> names(StrategyInfo::Kind kind) const {
    std::vector<std::string> out;
    for (const auto& s : strategies)
      if (s.kind == kind) out.push_back(s.name);
    return out;
  }
};

}  // namespace hunt
