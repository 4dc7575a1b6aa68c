// A strategy's parameter table: each entry ties a catalog parameter (name, range, help) to a
// member of the strategy's parameter struct, whose initializer is the one default. The
// catalog schema (validation, `hunt strategies`, resolved worlds) and the struct's from()
// are both read off the table, so they cannot disagree. Members hold values in the file's
// units (degrees stay degrees), so a default reads back bit for bit.
#pragma once

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "hunt/strategy_catalog.h"
#include "hunt/world_spec.h"
#include "strategies/param_schema.h"

namespace hunt::schema {

template <class P>
struct ParamField {
  ParamInfo info;
  std::function<void(P&, double)> set;
  std::function<double(const P&)> get;  // the member in the file's terms (bools 0/1)
};

template <class P>
using ParamTable = std::vector<ParamField<P>>;

// A real-valued member; `info` is the catalog entry without its default (taken from P{}).
template <class P>
ParamField<P> field(double P::*m, ParamInfo info) {
  info.default_value = P{}.*m;
  return {std::move(info), [m](P& p, double v) { p.*m = v; }, [m](const P& p) { return p.*m; }};
}
template <class P>
ParamField<P> field(int P::*m, ParamInfo info) {
  info.default_value = static_cast<double>(P{}.*m);
  return {std::move(info), [m](P& p, double v) { p.*m = static_cast<int>(std::lround(v)); },
          [m](const P& p) { return static_cast<double>(p.*m); }};
}
template <class P>
ParamField<P> field(bool P::*m, ParamInfo info) {
  info.default_value = P{}.*m ? 1.0 : 0.0;
  return {std::move(info), [m](P& p, double v) { p.*m = v != 0.0; },
          [m](const P& p) { return p.*m ? 1.0 : 0.0; }};
}

// A base struct's table as entries of a struct derived from it (the same entries and defaults:
// a Derived{} holds a Base{}).
template <class Derived, class Base>
ParamTable<Derived> base_fields(const ParamTable<Base>& table) {
  static_assert(std::is_base_of_v<Base, Derived>);
  ParamTable<Derived> out;
  for (const auto& f : table)
    out.push_back({f.info, [set = f.set](Derived& p, double v) { set(p, v); },
                   [get = f.get](const Derived& p) { return get(p); }});
  return out;
}

template <class P>
std::vector<ParamInfo> schema_of(const ParamTable<P>& table) {
  std::vector<ParamInfo> out;
  out.reserve(table.size());
  for (const auto& f : table) out.push_back(f.info);
  return out;
}

// The catalog entry named `name` (with its default): for a family listing another struct's
// parameters among its own, in its own order. Throws std::out_of_range for a name not there.
template <class P>
ParamInfo schema_entry(const ParamTable<P>& table, const std::string& name) {
  for (const auto& f : table)
    if (f.info.name == name) return f.info;
  throw std::out_of_range("no parameter '" + name + "' in the table");
}

// The struct from a strategy's parameter map: every key the table names and the map has;
// the others keep their defaults. Keys the table does not name (the engine's) are ignored.
template <class P>
P from_params(const ParamTable<P>& table, const Params& params) {
  P out;
  for (const auto& f : table) {
    const auto it = params.find(f.info.name);
    if (it != params.end()) f.set(out, it->second);
  }
  return out;
}

}  // namespace hunt::schema
