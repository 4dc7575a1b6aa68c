// Each strategy's parameter table wires every catalog entry to its own struct member: the
// defaults the catalog shows are the struct's, and a key set in a world changes that member
// and no other.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "engine/noise_model.h"
#include "strategies/bcsla/bcsla_team.h"
#include "strategies/catalog.h"
#include "strategies/ddr/bounded.h"
#include "strategies/ddr/evaders.h"
#include "strategies/direction_optimizer.h"
#include "strategies/greedy.h"
#include "strategies/lilcs/lilcs_params.h"
#include "strategies/param_fields.h"
#include "strategies/safety_motion.h"

namespace {

using hunt::ParamInfo;
using hunt::Params;

// An in-range value different from the default: the default plus one step toward the upper
// bound (or a half step down when at it), flipped for a bool.
double other_value(const ParamInfo& p) {
  if (p.type == ParamInfo::Type::Bool) return p.default_value != 0.0 ? 0.0 : 1.0;
  const double step = p.type == ParamInfo::Type::Integer
                          ? 1.0
                          : 0.25 * (p.default_value == 0.0 ? 1.0 : p.default_value);
  const double up = p.default_value + step;
  if (up < p.hi || (!p.hi_open && up == p.hi)) return up;
  return p.default_value - (p.type == ParamInfo::Type::Integer ? 1.0 : 0.5 * step);
}

template <class P>
void expect_wired(const hunt::schema::ParamTable<P>& table) {
  const P defaults{};
  std::set<std::string> names;
  for (const auto& f : table) {
    EXPECT_TRUE(names.insert(f.info.name).second) << f.info.name << " twice";
    EXPECT_EQ(f.get(defaults), f.info.default_value) << f.info.name;
  }
  for (const auto& f : table) {
    SCOPED_TRACE(f.info.name);
    const double v = other_value(f.info);
    ASSERT_NE(v, f.info.default_value);
    const P p = hunt::schema::from_params(table, Params{{f.info.name, v}});
    for (const auto& g : table)
      EXPECT_EQ(g.get(p), &g == &f ? v : g.info.default_value)
          << "setting " << f.info.name << " moved " << g.info.name;
  }
  // Keys the table does not name (the engine's) are left to their owners.
  const P q = hunt::schema::from_params(table, Params{{"no_such_key", 9.0}});
  for (const auto& g : table) EXPECT_EQ(g.get(q), g.info.default_value);
}

TEST(ParamTables, BcslaEntriesSetTheirOwnMembers) {
  expect_wired(hunt::bcsla::BcslaParams::table());
}
TEST(ParamTables, LilcsEntriesSetTheirOwnMembers) {
  expect_wired(hunt::lilcs::LilcsParams::table());
}
TEST(ParamTables, DdrBoundedEntriesSetTheirOwnMembers) {
  expect_wired(hunt::ddr::BoundedParams::table());
}

TEST(ParamTables, DdrEvaderEntriesSetTheirOwnMembers) {
  expect_wired(hunt::ddr::OptimalParams::table());
  expect_wired(hunt::ddr::AdversaryParams::table());
  expect_wired(hunt::ddr::RandomOmniParams::table());
}

TEST(ParamTables, EngineEntriesSetTheirOwnMembers) {
  expect_wired(hunt::GreedyParams::table());
  expect_wired(hunt::CaptureParams::table());
  expect_wired(hunt::SafetyParams::table());
  expect_wired(hunt::PlannerParams::table());
  expect_wired(hunt::NoiseModel::table());
}

// Every catalog entry of a strategy comes from one table: its default is that table's member's.
TEST(ParamTables, CatalogDefaultsAreTheTablesMembers) {
  using hunt::StrategyInfo;
  const auto& catalog = hunt::strategy_catalog();
  const auto def = [&](StrategyInfo::Kind k, const std::string& s, const std::string& p) {
    const StrategyInfo* info = catalog.find(k, s);
    EXPECT_NE(info, nullptr) << s;
    const ParamInfo* e = info ? info->param(p) : nullptr;
    EXPECT_NE(e, nullptr) << s << "." << p;
    return e ? e->default_value : -1.0;
  };
  const auto team = StrategyInfo::Kind::Team;
  const auto evader = StrategyInfo::Kind::Evader;
  const hunt::PlannerParams planner;
  for (const char* s : {"greedy", "bcsla", "lilcs"}) {
    EXPECT_EQ(def(team, s, "d_safe"), planner.d_safe) << s;
    EXPECT_EQ(def(team, s, "zeta_rmax_deg"), planner.zeta_rmax_deg) << s;
  }
  EXPECT_EQ(def(team, "greedy", "tau_deg"), hunt::GreedyParams{}.tau_deg);
  for (const char* s : {"bcsla", "lilcs"}) {
    EXPECT_EQ(def(team, s, "slip_sigma"), 0.0) << s;
    EXPECT_EQ(def(team, s, "sense_sigma"), 0.0) << s;
  }
  const hunt::SafetyParams safety;
  for (const char* s : {"safety-motion", "random"}) {
    EXPECT_EQ(def(evader, s, "Q"), safety.Q) << s;
    EXPECT_EQ(def(evader, s, "L_safe"), safety.L_safe) << s;
    EXPECT_EQ(def(evader, s, "tau_deg"), safety.tau_deg) << s;
  }
  const hunt::CaptureParams capture;
  EXPECT_EQ(def(evader, "static", "Q"), capture.Q);
  EXPECT_EQ(def(evader, "static", "L_safe"), capture.L_safe);
  EXPECT_EQ(catalog.find(evader, "static")->param("tau_deg"), nullptr);  // it never turns
}

// Each engine evader's catalog entry lists exactly its table, in the table's order.
TEST(ParamTables, EngineEvadersListTheirOwnTables) {
  using hunt::StrategyInfo;
  const auto names = [](const std::vector<ParamInfo>& params) {
    std::vector<std::string> out;
    for (const auto& p : params) out.push_back(p.name);
    return out;
  };
  const auto listed = [&](const std::string& s) {
    const StrategyInfo* info = hunt::strategy_catalog().find(StrategyInfo::Kind::Evader, s);
    return info ? names(info->params) : std::vector<std::string>{};
  };
  const auto safety = names(hunt::schema::schema_of(hunt::SafetyParams::table()));
  EXPECT_EQ(safety, (std::vector<std::string>{"Q", "L_safe", "tau_deg"}));
  EXPECT_EQ(listed("safety-motion"), safety);
  EXPECT_EQ(listed("random"), safety);
  EXPECT_EQ(listed("static"), names(hunt::schema::schema_of(hunt::CaptureParams::table())));
  EXPECT_EQ(listed("static"), (std::vector<std::string>{"Q", "L_safe"}));
}

TEST(ParamTables, AnglesStayInTheFilesDegrees) {
  // The struct keeps degrees, so the default reads back exactly and radians come from one
  // conversion (what a world giving the value explicitly gets).
  const auto b = hunt::bcsla::BcslaParams::from({});
  EXPECT_EQ(b.tau_deg, 10.0);
  EXPECT_EQ(b.tau(), hunt::deg2rad(10.0));
  const auto l = hunt::lilcs::LilcsParams::from({{"alpha_s_deg", 20.0}});
  EXPECT_EQ(l.alpha_s(), hunt::deg2rad(20.0));
  EXPECT_EQ(hunt::PlannerParams::from({}).zeta_rmax(), hunt::deg2rad(90.0));
  EXPECT_EQ(hunt::GreedyParams::from({{"tau_deg", 20.0}}).tau(), hunt::deg2rad(20.0));
}

}  // namespace
