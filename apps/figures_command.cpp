// `hunt figures [--out DIR] [--only ID,...] [--list] [--worlds DIR]`: every implemented figure
// of the registry (figures/) as DIR/ID.png and DIR/ID.svg from the same draw list, and
// DIR/index.html showing every figure present in DIR with its caption.
#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <stdexcept>

#include "output/atomic_file.h"
#include "output/interrupts.h"
#include "engine/did_you_mean.h"
#include "experiments/batch.h"
#include "apps/commands.h"
#include "viewer/page_encoding.h"
#include "render/text.h"
#include "figures/figure.h"
#include "figures/shipped_worlds.h"
#include "output/output_lock.h"
#include "output/output_path.h"
#include "output/output_dir.h"
#include "hunt/world_loader.h"
#include "render/gl_backend.h"
#include "render/png_writer.h"
#include "render/svg_backend.h"

namespace hunt {

namespace fs = std::filesystem;

namespace {

fs::path find_worlds(const std::string& given) {
  if (!given.empty()) {
    if (!fs::is_directory(given)) throw UsageError("--worlds " + given + ": not a directory");
    return given;
  }
  const fs::path found = figures::default_worlds();
  if (found.empty())
    throw UsageError(
        "no shipped worlds found: pass --worlds DIR (a source tree's worlds/, or an installed "
        "PREFIX/share/hunt/worlds) or set HUNT_WORLDS");
  return found;
}

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The text markup of render/text.h as HTML: x_1 → x<sub>1</sub>, x_{ab}, x^2. In captions a
// one-character sub/superscript must end the word (so file names like bcsla_sim2_env1.yaml
// stay as they are); a longer one takes braces.
std::string markup_html(const std::string& s) {
  std::string o;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const bool group = i + 1 < s.size() && s[i + 1] == '{';
    const bool single = i + 1 < s.size() && s[i + 1] != ' ' &&
                        ((static_cast<unsigned char>(s[i + 1]) & 0x80) || i + 2 >= s.size() ||
                         !word_char(s[i + 2]));
    if (c == '\\' && i + 1 < s.size()) {
      o += html_escape(std::string(1, s[++i]));
    } else if ((c == '_' || c == '^') && (group || single)) {
      const char* tag = c == '_' ? "sub" : "sup";
      std::string body;
      if (s[i + 1] == '{') {
        const size_t j = s.find('}', i + 2);
        body = s.substr(i + 2, (j == std::string::npos ? s.size() : j) - (i + 2));
        i = j == std::string::npos ? s.size() : j;
      } else {
        // One character (a whole UTF-8 sequence).
        size_t j = i + 2;
        while (j < s.size() && (static_cast<unsigned char>(s[j]) & 0xc0) == 0x80) ++j;
        body = s.substr(i + 1, j - (i + 1));
        i = j - 1;
      }
      o += std::string("<") + tag + ">" + html_escape(body) + "</" + tag + ">";
    } else {
      o += html_escape(std::string(1, c));
    }
  }
  return o;
}

std::string index_html(const fs::path& out) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n" +
      page_csp_meta({}) +  // no script at all
      "\n"
      "<title>hunt — reproduced figures</title>\n<style>\n"
      "body{font-family:'DejaVu Sans',sans-serif;max-width:1100px;margin:2em auto;padding:0 "
      "1em;color:#222}\n"
      "figure{margin:2.5em 0;border-top:1px solid #ddd;padding-top:1em}\n"
      "img{max-width:100%;height:auto;border:1px solid #eee}\n"
      "figcaption{margin-top:.5em;line-height:1.4}\ncode{font-size:1.05em}\n"
      "</style>\n</head>\n<body>\n<h1>hunt — reproduced figures</h1>\n"
      "<p>Written by <code>hunt figures</code>. Each figure is a PNG (OpenGL) and an SVG drawn "
      "from the same draw list.</p>\n";
  for (const auto& f : figures::registry().all()) {
    if (!fs::exists(out / (f.id + ".png"))) continue;
    const std::string id = html_escape(f.id);  // every value through the page encoder
    h += "<figure id=\"" + id + "\">\n<img src=\"" + id + ".png\" alt=\"" + id + "\">\n";
    h += "<figcaption><b>" + id + "</b> — " + markup_html(f.caption) + " (<a href=\"" + id +
         ".svg\">SVG</a>)</figcaption>\n</figure>\n";
  }
  h += "</body>\n</html>\n";
  return h;
}

}  // namespace

int figures_command(const FiguresOptions& o) {
  const auto& reg = figures::registry();
  if (o.list) {
    for (const auto& f : reg.all()) std::cout << f.id << "  " << f.caption << "\n";
    return 0;
  }
  std::vector<const figures::Figure*> chosen;
  if (o.only.empty()) {
    for (const auto& f : reg.all()) chosen.push_back(&f);
  } else {
    std::vector<std::string> ids;
    for (const auto& f : reg.all()) ids.push_back(f.id);
    std::set<std::string> seen;
    size_t i = 0;
    while (i <= o.only.size()) {
      size_t j = o.only.find(',', i);
      if (j == std::string::npos) j = o.only.size();
      const std::string id = o.only.substr(i, j - i);
      i = j + 1;
      if (id.empty() || !seen.insert(id).second) continue;
      const figures::Figure* f = reg.find(id);
      if (!f) {
        const std::string near = did_you_mean(id, ids);
        throw UsageError("--only: no figure '" + id + "'" +
                         (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                         "; `hunt figures --list` names them");
      }
      chosen.push_back(f);
    }
  }
  const fs::path out(o.out);
  figures::Context ctx;
  ctx.worlds = find_worlds(o.worlds);
  fs::path worlds_dir = ctx.worlds.lexically_normal();
  if (!worlds_dir.has_filename()) worlds_dir = worlds_dir.parent_path();  // "worlds/"
  ctx.sweeps = o.sweeps.empty() ? worlds_dir.parent_path() / "sweeps" : fs::path(o.sweeps);
  if (!o.sweeps.empty() && !fs::is_directory(ctx.sweeps))
    throw UsageError("--sweeps " + o.sweeps + ": not a directory");
  ctx.results = o.results.empty() ? out / "batch" : fs::path(o.results);
  ctx.jobs = o.jobs;
  ctx.quiet = o.quiet;
  // A sweep still to run stops on Ctrl-C as `hunt batch` does (its rows kept for next time).
  static StopFlags stop;  // static: the kept handlers may still set it on the way out
  StopSignalScope signals(stop);
  ctx.stop = &stop;
  // Bad input is reported before anything is written: every sweep a chosen figure plots
  // must load, with every grid point's world, and results already there must be its own.
  for (const figures::Figure* f : chosen)
    for (const auto& stem : f->sweeps) {
      const std::string file = (ctx.sweeps / (stem + ".yaml")).string();
      validate_sweep_file(file, sweep_results_dir(ctx.results, file).string());
    }
  render::default_font();  // a missing font: exit 2 before anything is written
  OutputDir out_dir = OutputDir::open(out, /*create=*/true);
  const OutputLock lock = OutputLock::acquire(out_dir);  // one `hunt figures` per --out
  out_dir.attach(lock);
  for (const figures::Figure* f : chosen)
    for (const char* ext : {".png", ".svg"}) out_dir.require_file_slot(f->id + ext);
  out_dir.require_file_slot("index.html");
  for (const figures::Figure* f : chosen) {
    std::optional<render::DrawList> made;
    try {
      made = f->make(ctx);
    } catch (const std::out_of_range& e) {
      // A robot or a step the figure's world lacks: a file of --worlds that is not the shipped
      // world of that name (the figure's own checks name the file where they can).
      throw UsageError(f->id + ": the worlds in " + ctx.worlds.string() +
                       " are not the shipped ones this figure plots (" + e.what() + ")");
    } catch (const figures::Interrupted& e) {
      std::cerr << "hunt figures: " << f->id << ": " << e.what() << "\n";
      write_file_atomic(out_dir, "index.html", index_html(out));
      signals.keep();  // exiting: a further Ctrl-C must not cut the last writes
      return 130;
    }
    const render::DrawList& list = *made;
    render::Image img;
    render::GlRenderer::instance().render(list, img);
    // Through AtomicFile: a temporary made with O_EXCL, never a planted symlink followed.
    const std::vector<uint8_t> png = render::encode_png(img);
    AtomicFile png_file(out_dir, output_child(out, f->id + ".png", "figure id").filename());
    png_file.write(reinterpret_cast<const char*>(png.data()), png.size());
    png_file.commit();
    write_file_atomic(out_dir, output_child(out, f->id + ".svg", "figure id").filename(),
                      render::to_svg(list));
    std::cout << (out / (f->id + ".png")).string() << "  " << (out / (f->id + ".svg")).string()
              << "\n";
  }
  write_file_atomic(out_dir, "index.html", index_html(out));
  std::cout << (out / "index.html").string() << "\n";
  return 0;
}

}  // namespace hunt
