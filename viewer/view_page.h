// `hunt view DIR`: one self-contained HTML page (view.html) to debug a saved run in a browser,
// or to browse a batch directory. Everything the page shows is inside it — the scene as SVG,
// the trace rows, the script and the style — so it opens from file:// and fetches nothing.
//
// The run page draws every kept step with render::draw_scene, the very draw list the PNG
// frames are made of, and turns it into SVG with the SVG backend's elements. The draw list's
// marks (render/draw_list.h) split it into parts: the static part (frame, grid, walls,
// obstacles) is stored once per view (a view that follows the agents at nearly every step
// stores it with the steps instead, when it changes); each step stores the agents
// and overlays (one <g> per agent and overlay, so the page can toggle overlays and pick
// agents), the header and, when it changes, the legend. Trails, which grow with the run, are
// the last step's trail polylines, stored once; each step stores how much of each is drawn.
// The evader's fan (a line per candidate direction, most of a step's bytes were it SVG) is
// stored as fan.csv's text of the step, and the page draws its lines from it.
// Steps are stored in chunks, each a zlib stream in base64 that the page inflates with the
// browser's DecompressionStream when it first needs one.
//
// The page's JavaScript and CSS live in viewer/assets/ and are embedded at build time
// (cmake/embed_assets.cmake makes view_assets.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hunt/world_spec.h"
#include "render/scene.h"
#include "viewer/page_encoding.h"

namespace hunt {

struct ViewSettings {
  int width = 800, height = 800;  // the scene's draw list size, px (--size)
  render::Overlays overlays;      // drawn, each a toggle on the page (--overlay)
  render::Overlays shown;         // toggled on when the page opens
  // Instead of `shown`: what frames show by default (trails, leader), and the rod where a
  // robot drives differentially.
  bool shown_auto = false;
  int every = 0;          // keep every K-th step (and the last); 0: automatic
  int max_kept = 10000;   // automatic `every`: at most this many kept steps
  int chunk_steps = 250;  // kept steps per compressed chunk
};

// A run directory with its world: DIR/world.yaml when it has one, else summary.json's
// world_file with `fallback_sets` (and `fallback_seed`), noted in `notes`.
struct RunDir {
  std::filesystem::path dir;
  WorldSpec spec;
  nlohmann::json summary;          // null when DIR has none (or it cannot be parsed)
  std::vector<std::string> notes;  // warnings worth printing
};

// Throws UsageError (exit 2) when DIR has no trace.csv or no world can be found for it, and
// InputError when the world does not load.
RunDir load_run_dir(const std::filesystem::path& dir,
                    const std::vector<std::string>& fallback_sets = {},
                    std::optional<uint64_t> fallback_seed = std::nullopt,
                    const std::vector<std::filesystem::path>& world_search = {});

struct RunPageStats {
  int steps = 0;  // steps in the trace
  int kept = 0;   // steps the page holds
  int every = 1;
  int chunks = 0;
  size_t bytes = 0;  // of the page
};

// The page of a run. Reads DIR/trace.csv twice (the whole trace is checked before anything is
// built). Throws UsageError on a malformed trace or one that does not match the world.
std::string run_page_html(const RunDir& run, const ViewSettings& settings,
                          RunPageStats* stats = nullptr);

// The parts of step `step`'s picture as the page stores them (static, agents and overlays,
// header, legend), from the draw list of `frame`: exposed for tests, which compare them with
// the SVG backend's output of draw_scene.
struct ScenePieces {
  std::string static_part, dynamic, header, legend;
  std::string obstacles;  // with ObstaclesApart::Keep: the obstacles, not in static_part
  std::optional<render::Rect> clip;
  // With fan_apart: the fan's lines, left out of `dynamic` (whose fan group is left empty,
  // for the page to fill from the step's directions).
  std::vector<render::PolylineItem> fan;
};
// Where the obstacles go: into the static part (Inline), apart into `obstacles` (Keep), or
// nowhere (Drop: a page that stored them once).
enum class ObstaclesApart { Inline, Keep, Drop };
// The page's dashed circles (a circles overlay's r_s, r_c: a polyline of up to 720 points each,
// most of a step's bytes) drawn once each, about the origin, as <defs> (svg: elements with ids
// hc0, hc1, ...); each step then places one with a <use>.
struct CircleDefs {
  std::map<std::string, int> index;  // element about the origin -> its number
  std::vector<std::string> svg;
};
ScenePieces scene_pieces(const render::DrawList& list,
                         ObstaclesApart obstacles = ObstaclesApart::Inline, bool fan_apart = false,
                         CircleDefs* circles = nullptr);

// Batch directories (results.csv and aggregate.csv).
struct BatchPageStats {
  int points = 0;           // rows of aggregate.csv
  int episodes_linked = 0;  // links to traces/p*_s*/view.html
};
std::string batch_page_html(const std::filesystem::path& dir, BatchPageStats* stats = nullptr);

// Helpers shared by the pages.
std::string base64(const std::string& bytes);
std::string zlib_compress(const std::string& text);
// The <head> both pages share (viewer/assets/head.html): the policy's <meta> (page_csp_meta),
// the title (HTML-escaped already) and the style.
std::string page_head(const std::string& csp_meta, const std::string& title_html);
// Fills the template's {{NAME}} placeholders.
std::string fill_template(std::string tpl,
                          const std::vector<std::pair<std::string, std::string>>& values);

}  // namespace hunt
