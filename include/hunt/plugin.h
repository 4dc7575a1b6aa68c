// Writing a plugin: a shared library that registers strategies, loaded by every `hunt` command
// (`hunt --plugin PATH`, HUNT_PLUGINS, `plugins:` in world and sweep files), by hunt::load_plugin
// (include/hunt/plugin_loader.h), and by whatever loads a world or sweep file naming it in
// `plugins:`. docs/adding-a-strategy.md.
//
//   void register_chase() {
//     hunt::register_team_strategy(info, factory);   // include/hunt/registry.h
//   }
//   HUNT_PLUGIN(register_chase, "chase", "1.0")      // or HUNT_PLUGIN(register_chase)
//
// The macro exports the entry points the loader looks up: the plugin API and hunt version the
// plugin was compiled against (a plugin of another API is refused before any of its code runs),
// its name and version (default: the file's name without `lib` and `.so`, and "0"), and the
// registration, which runs `fn` and hands back what it threw as text (a throwing plugin is
// refused, and what it registered is taken back). A plugin's name, version and file hash are in
// every sweep fingerprint that uses its strategies, so `hunt batch --resume` and `--merge`
// refuse results of a changed plugin.
#pragma once

#include <exception>
#include <string>

#include "hunt/registry.h"
#include "hunt/version.h"

#define HUNT_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

namespace hunt::plugin_entry {

// What the registration threw, as text (null: it threw nothing). Inside the plugin, so that no
// exception crosses the C boundary of its entry point.
inline const char* run_registration(void (*fn)()) {
  static std::string error;
  try {
    fn();
    return nullptr;
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
    error = "it threw something that is not a std::exception";
  }
  return error.empty() ? "it threw an exception with an empty message" : error.c_str();
}

}  // namespace hunt::plugin_entry

// HUNT_PLUGIN(fn) or HUNT_PLUGIN(fn, "name") or HUNT_PLUGIN(fn, "name", "version").
#define HUNT_PLUGIN(fn, ...)                                                                   \
  HUNT_PLUGIN_EXPORT const char* hunt_plugin_api_version() { return HUNT_PLUGIN_API_VERSION; } \
  HUNT_PLUGIN_EXPORT const char* hunt_plugin_hunt_version() { return HUNT_VERSION; }           \
  HUNT_PLUGIN_EXPORT const char* hunt_plugin_about(int i) {                                    \
    static const char* const about[] = {__VA_ARGS__ __VA_OPT__(, ) nullptr, nullptr};          \
    static_assert(sizeof(about) / sizeof(about[0]) <= 4,                                       \
                  "HUNT_PLUGIN(fn, name, version): at most a name and a version");             \
    return i == 0 || i == 1 ? about[i] : nullptr;                                              \
  }                                                                                            \
  HUNT_PLUGIN_EXPORT const char* hunt_plugin_register() {                                      \
    return ::hunt::plugin_entry::run_registration(&fn);                                        \
  }
