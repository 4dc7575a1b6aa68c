// The one encoder of every value a page (hunt view's run and batch pages, hunt figures'
// index) writes: nothing read from a file (a summary, a trace, a world, a results.csv) reaches
// a page except through these, so no value can become markup or script there.
//
// - json_island: JSON for a <script type="application/json"> data island, with '<', '>', '&',
//   U+2028 and U+2029 written as \u escapes (they occur only inside JSON strings, where the
//   escape means the same): no "</script>", "<!--" or line terminator can end or change it.
// - html_escape: HTML text and quoted attribute values ('&', '<', '>', '"', '\'').
// - page_csp_meta: a Content-Security-Policy <meta> that lets run only the page's own inline
//   scripts (by their SHA-256), so markup that got in anyway (an <img onerror>) runs nothing.
//   The SVG backend escapes its own text (render/svg_backend.cpp) and the page's script writes
//   file content with textContent or its esc().
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hunt {

std::string json_island(const nlohmann::json& j);
std::string html_escape(const std::string& s);
// `scripts`: the exact text between each inline <script> and </script> of the page.
std::string page_csp_meta(const std::vector<std::string>& scripts);

}  // namespace hunt
