#include "engine/text_rules.h"

#include <cctype>

namespace hunt {

namespace {

std::string hex_byte(unsigned char c) {
  const char* digits = "0123456789abcdef";
  return std::string("0x") + digits[c >> 4] + digits[c & 15];
}

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

}  // namespace

size_t utf8_sequence_length(const std::string& text, size_t i) {
  auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  size_t len;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    len = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    len = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    len = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + len > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (size_t k = 2; k < len; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return len;
}

std::string text_problem(const std::string& text, bool lines) {
  const std::string rule =
      std::string(
          " (the rule: UTF-8 text without control characters U+0000-U+001F, U+007F-U+009F") +
      (lines ? ", tab and newline allowed)" : ")");
  for (size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const std::string at = " at byte " + std::to_string(i);
    const size_t len = utf8_sequence_length(text, i);
    if (len == 0)
      return "is not UTF-8: byte " + hex_byte(c) + at + rule +
             "; YAML's escapes \\N and \\_ are read as such single bytes (write a no-break space "
             "as \\u00A0)";
    const bool c0 = c < 0x20 || c == 0x7F;
    const bool c1 = len == 2 && c == 0xC2 && static_cast<unsigned char>(text[i + 1]) < 0xA0;
    if ((c0 && !(lines && (c == '\t' || c == '\n'))) || c1) {
      const unsigned code = c1 ? static_cast<unsigned char>(text[i + 1]) : c;
      const char* digits = "0123456789ABCDEF";
      const std::string u = std::string("U+00") + digits[code >> 4] + digits[code & 15];
      return (code == 0 ? "contains NUL" : "contains the control character " + u) + at + rule;
    }
    i += len;
  }
  return "";
}

std::string strategy_name_problem(const std::string& name) {
  if (name.empty() || name.size() > 32) return "a strategy name has 1 to 32 characters";
  if (!std::isalnum(static_cast<unsigned char>(name[0])))
    return "'" + name + "': a strategy name starts with a letter or digit";
  for (const char c : name)
    if (!(word_char(c) || c == '-' || c == '.'))
      return "'" + name + "': a strategy name holds letters, digits, '_', '-' and '.' only";
  return "";
}

std::string param_name_problem(const std::string& name) {
  if (name.empty() || name.size() > 64) return "a parameter name has 1 to 64 characters";
  if (std::isdigit(static_cast<unsigned char>(name[0])))
    return "'" + name + "': a parameter name does not start with a digit";
  for (const char c : name)
    if (!word_char(c)) return "'" + name + "': a parameter name holds letters, digits and '_' only";
  return "";
}

}  // namespace hunt
