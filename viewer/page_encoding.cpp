#include "viewer/page_encoding.h"

#include <nettle/base64.h>
#include <nettle/sha2.h>

namespace hunt {

std::string json_island(const nlohmann::json& j) {
  const std::string s = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string o;
  o.reserve(s.size() + s.size() / 64);
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '<')
      o += "\\u003c";
    else if (c == '>')
      o += "\\u003e";
    else if (c == '&')
      o += "\\u0026";
    else if (c == '\xE2' && i + 2 < s.size() && s[i + 1] == '\x80' &&
             (s[i + 2] == '\xA8' || s[i + 2] == '\xA9')) {
      o += s[i + 2] == '\xA8' ? "\\u2028" : "\\u2029";  // line terminators to old parsers
      i += 2;
    } else {
      o += c;
    }
  }
  return o;
}

std::string html_escape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      case '\'':
        o += "&#39;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string page_csp_meta(const std::vector<std::string>& scripts) {
  std::string sources;
  for (const std::string& text : scripts) {
    uint8_t digest[SHA256_DIGEST_SIZE];
    sha256_ctx ctx;
    sha256_init(&ctx);
    sha256_update(&ctx, text.size(), reinterpret_cast<const uint8_t*>(text.data()));
    sha256_digest(&ctx, sizeof digest, digest);
    char b64[BASE64_ENCODE_RAW_LENGTH(SHA256_DIGEST_SIZE) + 1] = {};
    base64_encode_raw(b64, sizeof digest, digest);
    sources += " 'sha256-" + std::string(b64) + "'";
  }
  // No source for anything else: no other script (inline handlers included), no request, no
  // frame, no form. The style is the page's own <style> and the style attributes of its SVG;
  // images are the figures beside the page.
  return "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src" +
         (sources.empty() ? std::string(" 'none'") : sources) +
         "; style-src 'unsafe-inline'; img-src 'self' file: data:; base-uri 'none'; form-action "
         "'none'\">";
}

}  // namespace hunt
