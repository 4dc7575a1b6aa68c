#include "io/yaml_document.h"

#include "output/regular_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <optional>
#include <sstream>
#include <vector>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "engine/text_rules.h"
#include "hunt/limits.h"
#include "hunt/world_loader.h"

namespace hunt {

namespace {

struct TextPos {
  int line = 1, col = 1;
};

TextPos position_of(const std::string& text, size_t offset) {
  TextPos p;
  for (size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.col = 1;
    } else {
      ++p.col;
    }
  }
  return p;
}

std::string hex_byte(unsigned char c) {
  const char* digits = "0123456789abcdef";
  return std::string("0x") + digits[c >> 4] + digits[c & 15];
}

// Rejects what is not UTF-8 text: bad sequences, NUL and other control bytes (YAML
// allows only tab, LF and CR among them).
void check_text_impl(const std::string& text, const std::string& source) {
  if (text.size() >= 2 &&
      ((text[0] == '\xFF' && text[1] == '\xFE') || (text[0] == '\xFE' && text[1] == '\xFF')))
    throw InputError(source, 1, 1, "", "not UTF-8 text (looks like UTF-16; save it as UTF-8)");
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const size_t len = utf8_sequence_length(text, i);
    auto fail = [&](const std::string& problem) {
      const TextPos p = position_of(text, i);
      throw InputError(source, p.line, p.col, "", problem);
    };
    if (len == 0) fail("not UTF-8 text: invalid byte " + hex_byte(c));
    if (c == 0) fail("not text: contains a NUL byte");
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F)
      fail("not text: control character " + hex_byte(c));
    i += len;
  }
}

// Records where each document of a stream starts (its first node), so that a stream can be
// walked one document at a time without YAML::LoadAll.
class DocumentStart : public YAML::EventHandler {
 public:
  std::optional<YAML::Mark> mark;
  void OnDocumentStart(const YAML::Mark&) override {}  // the '---', not the document's node
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { note(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { note(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    note(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    note(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    note(m);
  }
  void OnMapEnd() override {}

 private:
  void note(const YAML::Mark& m) {
    if (!mark) mark = m;
  }
};

[[noreturn]] void fail_at(const std::string& source, const YAML::Mark& m,
                          const std::string& problem) {
  throw InputError(source, m.is_null() ? 1 : m.line + 1, m.is_null() ? 1 : m.column + 1, "",
                   problem);
}

YAML::Node parse_document_impl(const std::string& text, const std::string& source,
                               const std::string& what, bool allow_empty) {
  try {
    // Not YAML::LoadAll: yaml-cpp 0.7 (Debian 12) loops forever, allocating, on a stream
    // whose next token starts no node (a stray ',' say): each call returns an empty
    // document without consuming it. So walk the documents here, at most three (one is all a
    // file may hold), and stop where a document starts where the previous one did.
    std::istringstream in(text);
    YAML::Parser parser(in);
    std::vector<YAML::Mark> starts;  // each document's first event, at most three
    for (int k = 0; k < 3; ++k) {
      DocumentStart d;
      if (!parser.HandleNextDocument(d)) break;
      const YAML::Mark m = d.mark.value_or(YAML::Mark::null_mark());
      if (!starts.empty() && m.pos == starts.back().pos)
        fail_at(source, m, "not valid YAML: this token starts no YAML node");
      starts.push_back(m);
    }
    if (starts.empty()) {
      if (allow_empty) return YAML::Node();
      throw InputError(source, 1, 1, "", "the file is empty (no YAML document)");
    }
    if (starts.size() > 1)
      fail_at(source, starts[1],
              "more than one YAML document ('---'); a " + what + " holds exactly one");
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(source, e.mark.line + 1, e.mark.column + 1, "",
                     "not valid YAML: nesting is too deep");
  } catch (const YAML::Exception& e) {
    const int line = e.mark.is_null() ? 1 : e.mark.line + 1;
    const int col = e.mark.is_null() ? 1 : e.mark.column + 1;
    throw InputError(source, line, col, "", "not valid YAML: " + e.msg);
  }
}

}  // namespace

void check_text(const std::string& text, const std::string& source) {
  check_text_impl(text, source);
}

YAML::Node parse_yaml_text(const std::string& text, const std::string& source,
                           const std::string& what) {
  check_text(text, source);
  return parse_document_impl(text, source, what, false);
}

YAML::Node parse_yaml_value(const std::string& text, const std::string& source,
                            const std::string& what) {
  check_text(text, source);
  return parse_document_impl(text, source, what, true);
}

std::string read_text_file(const std::string& path, const std::string& what) {
  // Only a regular file of bounded size (output/regular_file.h: never blocks on a FIFO nor
  // reads a device), its refusal said as this file's InputError.
  std::string problem;
  std::string text = read_regular_file(path, limits::kMaxInputBytes, problem);
  if (problem.empty()) return text;
  if (problem.rfind("cannot be opened", 0) == 0)
    throw InputError(path, 1, 1, "", "cannot open the " + what + " (missing or unreadable)");
  if (problem.find(" limit") != std::string::npos)
    problem += " for a " + what + " (kMaxInputBytes)";
  else
    problem += ", not a " + what;
  throw InputError(path, 1, 1, "", problem);
}

}  // namespace hunt
