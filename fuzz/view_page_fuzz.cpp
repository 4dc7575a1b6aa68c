// The run page of `hunt view` built from values the fuzzer chooses: summary.json fields (any
// JSON, or text), a robot state label in trace.csv, the world's name and description. Whatever
// they hold, the page either is refused as bad input (UsageError, InputError, TraceError) or has
// the DOM structure of the page of the clean run: the same tags with the same attribute names
// in the same order, in the HTML and in every markup fragment its data holds (the SVG of the
// statics, trails, clip and every inflated chunk). A value that became markup is a finding.
// Every value reaches the page through viewer/page_encoding.h; this holds it to that.
#include <zlib.h>

#include <filesystem>
#include <set>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/text_rules.h"
#include "fuzz/fuzz_support.h"
#include "hunt/errors.h"
#include "hunt/world_loader.h"
#include "hunt/write_run.h"
#include "recording/trace_reader.h"
#include "strategies/catalog.h"
#include "viewer/view_page.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

bool lower_is(const std::string& s, size_t at, const std::string& word) {
  if (at + word.size() > s.size()) return false;
  for (size_t k = 0; k < word.size(); ++k)
    if (std::tolower(static_cast<unsigned char>(s[at + k])) != word[k]) return false;
  return true;
}

bool name_char(char c) {
  return !(c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '/' || c == '>' ||
           c == '=');
}

// The tags of `html` as an HTML tokenizer meets them ("<name attr attr>", "</name>", comments),
// text and attribute values left out; the raw text of <script>, <style>, <title> and <textarea>
// skipped as the tokenizer does (the JSON islands' text collected in `islands`).
std::vector<std::string> skeleton(const std::string& html, std::vector<std::string>* islands) {
  std::vector<std::string> out;
  size_t i = 0;
  while ((i = html.find('<', i)) != std::string::npos) {
    const char next = i + 1 < html.size() ? html[i + 1] : '\0';
    if (html.compare(i, 4, "<!--") == 0) {
      const size_t end = html.find("-->", i + 4);
      out.push_back("<!---->");
      if (end == std::string::npos) break;
      i = end + 3;
      continue;
    }
    if (next == '!' || next == '?') {
      out.push_back(std::string("<") + next + ">");
      const size_t end = html.find('>', i);
      if (end == std::string::npos) break;
      i = end + 1;
      continue;
    }
    const bool closing = next == '/';
    size_t j = i + (closing ? 2 : 1);
    if (j >= html.size() || !std::isalpha(static_cast<unsigned char>(html[j]))) {
      ++i;  // a '<' that starts no tag is text
      continue;
    }
    std::string tag = closing ? "</" : "<", name;
    while (j < html.size() && name_char(html[j]))
      name += static_cast<char>(std::tolower(static_cast<unsigned char>(html[j++])));
    tag += name;
    std::string type_value;
    // Attributes: names kept, values (quoted or not) skipped.
    while (j < html.size() && html[j] != '>') {
      if (!name_char(html[j]) && html[j] != '=') {
        ++j;
        continue;
      }
      std::string attr;
      while (j < html.size() && name_char(html[j])) attr += html[j++];
      if (!attr.empty()) tag += " " + attr;
      if (j < html.size() && html[j] == '=') {
        ++j;
        std::string value;
        if (j < html.size() && (html[j] == '"' || html[j] == '\'')) {
          const char q = html[j++];
          const size_t end = html.find(q, j);
          if (end == std::string::npos) return out;
          value = html.substr(j, end - j);
          j = end + 1;
        } else {
          while (j < html.size() && html[j] != ' ' && html[j] != '>') value += html[j++];
        }
        if (attr == "type") type_value = value;
      }
    }
    out.push_back(tag + ">");
    i = j + 1;
    if (!closing &&
        (name == "script" || name == "style" || name == "title" || name == "textarea")) {
      size_t end = i;
      while ((end = html.find("</", end)) != std::string::npos && !lower_is(html, end + 2, name))
        ++end;
      if (end == std::string::npos) break;
      if (name == "script" && type_value == "application/json" && islands)
        islands->push_back(html.substr(i, end - i));
      i = end;
    }
  }
  return out;
}

std::string base64_decode(const std::string& in) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  int bits = 0, acc = 0;
  for (char c : in) {
    const int v = value(c);
    if (v < 0) continue;
    acc = (acc << 6) | v;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xFF);
    }
  }
  return out;
}

std::string inflate_zlib(const std::string& in) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) throw std::runtime_error("inflateInit");
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  z.avail_in = static_cast<uInt>(in.size());
  std::string out;
  char buf[65536];
  int rc = Z_OK;
  while (rc == Z_OK) {
    z.next_out = reinterpret_cast<Bytef*>(buf);
    z.avail_out = sizeof buf;
    rc = inflate(&z, Z_NO_FLUSH);
    out.append(buf, sizeof buf - z.avail_out);
  }
  inflateEnd(&z);
  if (rc != Z_STREAM_END) throw std::runtime_error("a chunk is not a zlib stream");
  return out;
}

// The keys of a page's data whose values are markup (the clean page's strings that start with
// '<': SVG the page inserts as such); every other string is data, which the page's script
// writes as text.
using Keys = std::set<std::string>;

// The skeletons of the markup fragments of a page's data, in order (chunks inflated); with
// `learn`, the keys holding markup are added to `markup` first.
void fragments(const json& j, const std::string& key, Keys& markup, bool learn,
               std::vector<std::string>& out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) fragments(v, k, markup, learn, out);
  } else if (j.is_array()) {
    for (const auto& v : j) fragments(v, key, markup, learn, out);
  } else if (j.is_string()) {
    const std::string& s = j.get_ref<const std::string&>();
    if (key == "chunks") {
      fragments(json::parse(inflate_zlib(base64_decode(s))), "", markup, learn, out);
      return;
    }
    if (learn && !s.empty() && s[0] == '<') markup.insert(key);
    if (!markup.count(key)) return;
    std::string joined;
    for (const std::string& t : skeleton(s, nullptr)) joined += t;
    out.push_back(key + ": " + joined);
  }
}

std::vector<std::string> page_structure(const std::string& page, Keys& markup, bool learn) {
  std::vector<std::string> islands;
  std::vector<std::string> out = skeleton(page, &islands);
  for (const std::string& island : islands) fragments(json::parse(island), "", markup, learn, out);
  return out;
}

struct CleanRun {
  fs::path dir;
  std::string trace;
  json summary;
  std::vector<std::string> structure;
  Keys markup;
};

const CleanRun& clean_run() {
  static const CleanRun run = [] {
    CleanRun r;
    r.dir = hunt_fuzz::scratch_dir() / "run";
    hunt::WorldSpec spec =
        hunt::load_world_file(hunt_fuzz::source_dir() + "/worlds/greedy_open.yaml",
                              {"max_steps=12"}, hunt::strategy_catalog());
    hunt::write_run(spec, r.dir.string(), false);
    r.trace = hunt_fuzz::slurp(r.dir / "trace.csv");
    r.summary = json::parse(hunt_fuzz::slurp(r.dir / "summary.json"));
    const hunt::RunDir loaded = hunt::load_run_dir(r.dir);
    r.structure = page_structure(hunt::run_page_html(loaded, hunt::ViewSettings{}), r.markup, true);
    return r;
  }();
  return run;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

bool utf8(const std::string& s) {
  for (size_t i = 0; i < s.size();) {
    const size_t n = hunt::utf8_sequence_length(s, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const CleanRun& clean = clean_run();
  // Fields split at NUL bytes: [which summary key][value] / state label / name / description.
  std::vector<std::string> f(1);
  for (size_t i = 0; i < size && f.size() <= 5; ++i) {
    if (data[i] == 0)
      f.emplace_back();
    else
      f.back() += static_cast<char>(data[i]);
  }
  f.resize(5);
  for (std::string& s : f)
    if (s.size() > 48) s.resize(48);  // short: a long header would wrap into more <text> lines
  static const char* const keys[] = {"outcome",    "capture_step",  "steps",           "seed",
                                     "world",      "strategy",      "evader_strategy", "world_file",
                                     "robots",     "failed_robots", "max_steps",       "dt",
                                     "team_params"};
  json summary = clean.summary;
  if (!f[0].empty() && utf8(f[0].substr(1))) {
    const std::string key = keys[static_cast<unsigned char>(f[0][0]) % std::size(keys)];
    const std::string value = f[0].substr(1);
    json parsed = json::parse(value, nullptr, false);
    summary[key] = parsed.is_discarded() ? json(value) : parsed;
  }
  std::string trace = clean.trace;
  const std::string& label = f[1];
  if (!label.empty() && utf8(label) && label.find_first_of(",\"\r\n") == std::string::npos &&
      label != "start" && label != "flee") {
    for (size_t at = 0; (at = trace.find(",search,", at)) != std::string::npos;
         at += label.size() + 2)
      trace.replace(at, 8, "," + label + ",");
  }
  const fs::path dir = hunt_fuzz::scratch_dir() / "fuzzed";
  fs::create_directories(dir);
  fs::copy_file(clean.dir / "world.yaml", dir / "world.yaml", fs::copy_options::overwrite_existing);
  write(dir / "summary.json", summary.dump());
  write(dir / "trace.csv", trace);
  std::string page;
  try {
    hunt::RunDir run = hunt::load_run_dir(dir);
    if (hunt::name_problem(f[2]).empty()) run.spec.name = f[2];
    if (hunt::text_problem(f[3], true).empty()) run.spec.description = f[3];
    page = hunt::run_page_html(run, hunt::ViewSettings{});
  } catch (const hunt::UsageError&) {
    return 0;
  } catch (const hunt::InputError&) {
    return 0;
  } catch (const hunt::TraceError&) {
    return 0;
  }
  Keys markup = clean.markup;
  const std::vector<std::string> got = page_structure(page, markup, false);
  if (got != clean.structure) {
    size_t k = 0;
    while (k < got.size() && k < clean.structure.size() && got[k] == clean.structure[k]) ++k;
    std::fprintf(stderr, "page structure differs at element %zu: '%s', clean '%s'\n", k,
                 k < got.size() ? got[k].substr(0, 300).c_str() : "(end)",
                 k < clean.structure.size() ? clean.structure[k].substr(0, 300).c_str() : "(end)");
    std::abort();
  }
  return 0;
}
