// The world loader's entry points (include/hunt/world_loader.h): a world file or text, read
// through a WorldTemplate (io/world_template.cpp) and not drawn.
#include "hunt/world_loader.h"

#include "io/yaml_document.h"

namespace hunt {

WorldSpec load_world_text(const std::string& text, const std::string& source,
                          const std::vector<std::string>& overrides,
                          const StrategyCatalog& catalog) {
  return WorldTemplate::from_text(text, source, overrides, catalog).base();
}

WorldSpec load_world_file(const std::string& path, const std::vector<std::string>& overrides,
                          const StrategyCatalog& catalog) {
  return load_world_text(read_text_file(path, "world file"), path, overrides, catalog);
}

}  // namespace hunt
