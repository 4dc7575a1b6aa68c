#include "engine/summary.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <nlohmann/json.hpp>

#include "engine/number_format.h"
#include "hunt/plugin_loader.h"
#include "hunt/registry.h"
#include "engine/trajectory_fingerprint.h"

namespace hunt {

namespace {
// Parameters as the strategy's catalog entry declares them (true/false, whole numbers), so
// summary.json says `"catch_exit": false` where the world says `catch_exit: false`.
nlohmann::ordered_json params_json(const Params& p, StrategyInfo::Kind kind,
                                   const std::string& strategy) {
  const StrategyInfo* info = strategy_catalog().find(kind, strategy);
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [k, v] : p) {
    switch (param_form(v, info ? info->param(k) : nullptr)) {
      case ParamForm::Bool:
        j[k] = v != 0.0;
        break;
      case ParamForm::Integer:
        j[k] = static_cast<long long>(v);
        break;
      case ParamForm::Number:
        j[k] = v;
        break;
    }
  }
  return j;
}

// nlohmann's dump(2), but every double in its shortest round-trip text (fmt_double: 0.3, 2,
// 1e-300), as in the CSV files; nlohmann writes 2.0 and may spend a digit more than needed.
// Strings, keys and layout are nlohmann's own.
void dump(const nlohmann::ordered_json& j, int depth, std::string& out) {
  const std::string in(2 * (depth + 1), ' ');
  if (j.is_object() && !j.empty()) {
    out += "{\n";
    bool first = true;
    for (const auto& [k, v] : j.items()) {
      out += first ? "" : ",\n";
      first = false;
      out += in + nlohmann::ordered_json(k).dump() + ": ";
      dump(v, depth + 1, out);
    }
    out += "\n" + std::string(2 * depth, ' ') + "}";
  } else if (j.is_array() && !j.empty()) {
    out += "[\n";
    for (size_t i = 0; i < j.size(); ++i) {
      out += (i ? ",\n" : "") + in;
      dump(j[i], depth + 1, out);
    }
    out += "\n" + std::string(2 * depth, ' ') + "]";
  } else if (j.is_number_float() && std::isfinite(j.get<double>())) {
    append_double(out, j.get<double>());
  } else {
    out += j.dump();  // null, booleans, integers, strings, {}, []; a non-finite number as null
  }
}

// A summary block's facts into `j`: null, whole numbers for integer facts, else numbers.
void put_facts(nlohmann::ordered_json& j, const SummaryBlock& block) {
  for (const auto& v : block.values) {
    if (v.null)
      j[v.key] = nullptr;
    else if (v.integer)
      j[v.key] = static_cast<long long>(std::llround(v.value));
    else
      j[v.key] = v.value;
  }
}
}  // namespace

std::string summary_json(const WorldSpec& spec, const EpisodeResult& r, bool with_timing) {
  nlohmann::ordered_json j;
  j["world"] = spec.name;
  j["strategy"] = spec.team.name;
  j["evader_strategy"] = spec.evader_strategy.name;
  j["seed"] = spec.seed;
  // What randomize drew for this seed, as written into the world (world.yaml holds it).
  if (!spec.drawn.empty()) {
    nlohmann::ordered_json d = nlohmann::ordered_json::object();
    for (const auto& v : spec.drawn) {
      if (v.numeric)
        d[v.key] = v.value;
      else
        d[v.key] = v.text;
    }
    j["random"] = d;
  }
  j["outcome"] = to_string(r.outcome);
  j["captured"] = r.outcome == Outcome::Captured;
  j["steps"] = r.steps;
  if (r.capture_step)
    j["capture_step"] = *r.capture_step;
  else
    j["capture_step"] = nullptr;
  if (r.first_seen)
    j["first_seen"] = *r.first_seen;
  else
    j["first_seen"] = nullptr;  // no robot ever saw the evader
  j["robots"] = r.robots;
  j["failed_robots"] = r.failed_robots;
  // Scripted teleports and when they happened (a robot on the target delays one).
  if (!r.teleports.empty()) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const auto& t : r.teleports) {
      nlohmann::ordered_json e = nlohmann::ordered_json::object();
      e["at"] = t.at;
      e["target"] = {t.target.x(), t.target.y()};
      if (t.applied_at)
        e["applied_at"] = *t.applied_at;
      else
        e["applied_at"] = nullptr;
      list.push_back(e);
    }
    j["teleports"] = list;
  }
  j["collisions"] = r.collisions;
  if (std::isfinite(r.min_clearance))
    j["min_clearance"] = r.min_clearance;
  else
    j["min_clearance"] = nullptr;  // nothing ever came within sensing range
  if (r.fingerprint) j["fingerprint"] = fingerprint_hex(*r.fingerprint);
  if (with_timing)
    j["wall_seconds"] = r.wall_seconds;
  else
    j["wall_seconds"] = nullptr;
  j["max_steps"] = spec.max_steps;
  j["dt"] = spec.dt;
  j["world_file"] = spec.source;
  if (r.block) {
    nlohmann::ordered_json b = nlohmann::ordered_json::object();
    put_facts(b, *r.block);
    j[r.block->name] = b;
  }
  // Who makes the capture (engine/capture_block.h): every hunting world, null facts unless
  // captured.
  if (r.capture) {
    nlohmann::ordered_json b = nlohmann::ordered_json::object();
    put_facts(b, *r.capture);
    j[r.capture->name] = b;
  }
  // The world's narrative judged on this run (engine/narratives.h): its facts, then why.
  if (r.narrative) {
    nlohmann::ordered_json b = nlohmann::ordered_json::object();
    b["name"] = spec.narrative;
    put_facts(b, *r.narrative);
    b["why"] = r.narrative_why;
    j[r.narrative->name] = b;
  }
  j["team_params"] = params_json(spec.team.params, StrategyInfo::Kind::Team, spec.team.name);
  j["evader_params"] = params_json(spec.evader_strategy.params, StrategyInfo::Kind::Evader,
                                   spec.evader_strategy.name);
  // Where the strategies came from when a plugin registered them: enough for `hunt check` to
  // name the plugin a re-run needs, and to tell a rebuilt one (its file hash) apart.
  if (const std::vector<PluginInfo> plugins = plugins_of_world(spec); !plugins.empty()) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const PluginInfo& p : plugins) {
      nlohmann::ordered_json e = nlohmann::ordered_json::object();
      e["name"] = p.name;
      e["version"] = p.version;
      e["file"] = p.path;
      e["hash"] = p.hash;
      for (const auto& [kind, what] : {std::pair{StrategyInfo::Kind::Team, "team_strategy"},
                                       std::pair{StrategyInfo::Kind::Evader, "evader_strategy"}}) {
        const std::string& name =
            kind == StrategyInfo::Kind::Team ? spec.team.name : spec.evader_strategy.name;
        const auto& names =
            kind == StrategyInfo::Kind::Team ? p.team_strategies : p.evader_strategies;
        if (std::find(names.begin(), names.end(), name) != names.end()) e[what] = name;
      }
      list.push_back(e);
    }
    j["plugins"] = list;
  }
  std::string out;
  dump(j, 0, out);
  return out + "\n";
}

}  // namespace hunt
