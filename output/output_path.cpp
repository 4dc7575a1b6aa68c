#include "output/output_path.h"

#include "hunt/errors.h"

namespace hunt {

bool plain_path_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
         name.find('\0') == std::string::npos;
}

std::filesystem::path output_child(const std::filesystem::path& dir, const std::string& name,
                                   const std::string& what) {
  if (!plain_path_name(name))
    throw UsageError(what + " \"" + name + "\" cannot name a file inside " + dir.string() +
                     " (it must be one path component: no '/', not \".\" or \"..\")");
  return dir / name;
}

}  // namespace hunt
