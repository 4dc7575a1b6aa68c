// Reading YAML input files safely: the bytes must be UTF-8 text (no NUL or control
// bytes), exactly one YAML document, and every failure is an InputError with a location.
// Shared by world files and sweep files. Internal to core/ (needs yaml-cpp).
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace hunt {

// Throws InputError at the first byte that is not UTF-8 text.
void check_text(const std::string& text, const std::string& source);
// check_text, then parse exactly one document; `what` names the kind of file in messages.
YAML::Node parse_yaml_text(const std::string& text, const std::string& source,
                           const std::string& what);
// The same for a value given on its own (`--set KEY=VALUE`'s): empty text is a null node.
YAML::Node parse_yaml_value(const std::string& text, const std::string& source,
                            const std::string& what);
// The whole file; InputError (1:1) when it is missing, unreadable, not a regular file
// (directory, FIFO, device) or over limits::kMaxInputBytes. Never blocks on a FIFO.
std::string read_text_file(const std::string& path, const std::string& what);

}  // namespace hunt
