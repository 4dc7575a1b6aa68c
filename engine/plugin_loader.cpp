// dlopen()s a plugin (include/hunt/plugin.h) and runs its registration, checking each step
// before the next so that every refusal says why and leaves nothing loaded or registered.
#include "hunt/plugin_loader.h"

#include <dlfcn.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <utility>

#include "engine/fnv1a.h"
#include "hunt/version.h"
#include "hunt/world_spec.h"
#include "strategies/registry.h"

namespace hunt {

namespace fs = std::filesystem;

namespace {

struct Loaded {
  PluginInfo info;
  void* handle = nullptr;  // never closed: the registry holds the plugin's factories
  // The file as hashed: a load of the same path with both unchanged skips the hash (a world's
  // `plugins:` is read again for every episode a sweep draws).
  uintmax_t size = 0;
  fs::file_time_type mtime;
};

struct Plugins {
  std::mutex mutex;  // one load at a time
  std::vector<Loaded> loaded;
};

Plugins& plugins() {
  static Plugins p;
  return p;
}

std::string file_hash(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw PluginError(p.string(), "cannot be read");
  Fnv1a h;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0)
    h.bytes(std::string_view(buf, static_cast<size_t>(in.gcount())));
  return h.hex();
}

// "libchase.so" → "chase".
std::string stem_name(const fs::path& p) {
  std::string n = p.filename().string();
  if (n.rfind("lib", 0) == 0 && n.size() > 3) n = n.substr(3);
  const size_t so = n.find(".so");
  if (so != std::string::npos && so > 0) n = n.substr(0, so);
  return n;
}

using TextFn = const char* (*)();
using AboutFn = const char* (*)(int);

// dlsym's answer for `name`, or null; the handle is the plugin's own (RTLD_LOCAL), so a symbol of
// another library never stands in for it.
void* symbol(void* handle, const char* name) {
  dlerror();
  void* s = dlsym(handle, name);
  return dlerror() ? nullptr : s;
}

// Closes the handle unless the load went through (a refused plugin leaves no code behind).
struct Handle {
  void* h = nullptr;
  ~Handle() {
    if (h) dlclose(h);
  }
};

}  // namespace

PluginError::PluginError(std::string path, std::string reason)
    : UsageError("plugin " + path + ": " + reason),
      path_(std::move(path)),
      reason_(std::move(reason)) {}

std::string PluginInfo::describe() const {
  return name + " " + version + " (" + path + ", file hash " + hash + ")";
}

PluginInfo load_plugin(const std::string& given) {
  Plugins& ps = plugins();
  const std::lock_guard<std::mutex> lock(ps.mutex);
  if (given.empty()) throw PluginError("''", "an empty path");
  std::error_code ec;
  const fs::path abs = fs::absolute(given, ec);
  if (ec || !fs::exists(abs, ec)) throw PluginError(given, "no such file");
  if (!fs::is_regular_file(abs, ec)) throw PluginError(given, "not a regular file");
  const fs::path path = fs::canonical(abs, ec);
  if (ec) throw PluginError(given, "cannot be resolved: " + ec.message());
  const uintmax_t size = fs::file_size(path, ec);
  const fs::file_time_type mtime = fs::last_write_time(path, ec);
  for (const Loaded& l : ps.loaded)
    if (l.info.path == path.string()) {
      if (l.size == size && l.mtime == mtime) return l.info;
      const std::string hash = file_hash(path);
      if (l.info.hash != hash)
        throw PluginError(path.string(),
                          "the file changed since this process loaded it (file hash " +
                              l.info.hash + " then, " + hash +
                              " now): a process keeps the code it loaded, so start a new one");
      return l.info;
    }

  const std::string hash = file_hash(path);
  Handle handle;
  // RTLD_NOW: a symbol the plugin needs and this hunt lacks is a refusal now, not a crash later.
  handle.h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle.h) {
    const char* e = dlerror();
    throw PluginError(path.string(),
                      std::string("not a loadable shared library: ") + (e ? e : "dlopen failed"));
  }
  const auto api = reinterpret_cast<TextFn>(symbol(handle.h, "hunt_plugin_api_version"));
  const auto registration = reinterpret_cast<TextFn>(symbol(handle.h, "hunt_plugin_register"));
  if (!api || !registration)
    throw PluginError(path.string(),
                      "not a hunt plugin: it exports no hunt_plugin_api_version and "
                      "hunt_plugin_register (a plugin ends with HUNT_PLUGIN(fn), "
                      "include/hunt/plugin.h)");
  const auto hunt_version = reinterpret_cast<TextFn>(symbol(handle.h, "hunt_plugin_hunt_version"));
  const auto about = reinterpret_cast<AboutFn>(symbol(handle.h, "hunt_plugin_about"));
  PluginInfo info;
  info.path = path.string();
  info.hash = hash;
  info.api_version = api() ? api() : "";
  info.hunt_version = hunt_version && hunt_version() ? hunt_version() : "unknown";
  if (info.api_version != HUNT_PLUGIN_API_VERSION)
    throw PluginError(path.string(), "built against hunt plugin API " + info.api_version +
                                         " (hunt " + info.hunt_version +
                                         "), and this hunt loads plugin API " +
                                         HUNT_PLUGIN_API_VERSION + " (hunt " + HUNT_VERSION +
                                         "): rebuild it against this hunt's headers");
  const char* name = about ? about(0) : nullptr;
  const char* version = about ? about(1) : nullptr;
  info.name = name && *name ? name : stem_name(path);
  info.version = version && *version ? version : "0";
  for (const Loaded& l : ps.loaded)
    if (l.info.name == info.name)
      throw PluginError(path.string(), "a plugin named '" + info.name + "' is loaded already (" +
                                           l.info.describe() + ")");

  const RegistryMark mark = registry_mark();
  const std::string previous = set_registration_origin(info.path);
  const char* error = registration();
  set_registration_origin(previous);
  const auto added = registered_since(mark);
  if (error || added.empty()) {
    registry_rollback(mark);
    throw PluginError(path.string(), error ? std::string("its registration failed: ") + error
                                           : "its registration registered no strategy");
  }
  for (const auto& [kind, n] : added)
    (kind == StrategyInfo::Kind::Team ? info.team_strategies : info.evader_strategies).push_back(n);
  ps.loaded.push_back({info, std::exchange(handle.h, nullptr), size, mtime});
  return info;
}

std::vector<PluginInfo> loaded_plugins() {
  Plugins& ps = plugins();
  const std::lock_guard<std::mutex> lock(ps.mutex);
  std::vector<PluginInfo> out;
  for (const Loaded& l : ps.loaded) out.push_back(l.info);
  return out;
}

std::optional<PluginInfo> plugin_of_strategy(StrategyInfo::Kind kind, const std::string& name) {
  const std::string origin = registration_origin(kind, name);
  if (origin.empty()) return std::nullopt;
  Plugins& ps = plugins();
  const std::lock_guard<std::mutex> lock(ps.mutex);
  for (const Loaded& l : ps.loaded)
    if (l.info.path == origin) return l.info;
  return std::nullopt;
}

std::vector<PluginInfo> plugins_of_world(const WorldSpec& spec) {
  std::vector<PluginInfo> out;
  for (auto&& p : {plugin_of_strategy(StrategyInfo::Kind::Team, spec.team.name),
                   plugin_of_strategy(StrategyInfo::Kind::Evader, spec.evader_strategy.name)})
    if (p && (out.empty() || out.front().path != p->path)) out.push_back(*p);
  return out;
}

}  // namespace hunt
