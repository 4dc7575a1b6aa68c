// Each strategy's parameter table wires every catalog entry to its own struct member: the
// defaults the catalog shows are the struct's, and a key set in a world changes that member
// and no other.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "strategies/bcsla/bcsla_team.h"
#include "strategies/ddr/bounded.h"
#include "strategies/ddr/evaders.h"
#include "strategies/lilcs/lilcs_params.h"
#include "strategies/param_fields.h"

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
  const P q = hunt::schema::from_params(table, Params{{"d_safe", 9.0}});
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

TEST(ParamTables, AnglesStayInTheFilesDegrees) {
  // The struct keeps degrees, so the default reads back exactly and radians come from one
  // conversion (what a world giving the value explicitly gets).
  const auto b = hunt::bcsla::BcslaParams::from({});
  EXPECT_EQ(b.tau_deg, 10.0);
  EXPECT_EQ(b.tau(), hunt::deg2rad(10.0));
  const auto l = hunt::lilcs::LilcsParams::from({{"alpha_s_deg", 20.0}});
  EXPECT_EQ(l.alpha_s(), hunt::deg2rad(20.0));
}

}  // namespace
