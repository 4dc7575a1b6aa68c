// The rules for the text a world or a sweep names things with, checked after YAML's escapes are
// applied (yaml-cpp 0.7 turns `\N` and `\_` into the single bytes 0x85 and 0xA0, which are not
// UTF-8): a name, a description, a strategy's or a parameter's name.
#pragma once

#include <cstddef>
#include <string>

namespace hunt {

// Length of the well-formed UTF-8 sequence at text[i] (RFC 3629: no overlongs, surrogates or
// code points past U+10FFFF), or 0.
size_t utf8_sequence_length(const std::string& text, size_t i);

// Why `text` is not UTF-8 text without control characters (U+0000-U+001F, DEL U+007F and
// U+0080-U+009F; with `lines`, tab and newline are allowed), or "" when it is. The problem
// names the offending byte's offset and says the rule.
std::string text_problem(const std::string& text, bool lines);

// Why `name` cannot name a strategy, or "": a plain word of 1 to 32 characters, letters, digits,
// '_', '-' and '.', starting with a letter or a digit (a state name, a command-line word, a
// column of nothing).
std::string strategy_name_problem(const std::string& name);

// Why `name` cannot name a strategy parameter, or "": a key of one step of a key path
// (team.params.NAME): letters, digits and '_', not starting with a digit, at most 64 bytes.
std::string param_name_problem(const std::string& name);

}  // namespace hunt
