#include "python/src/render_frame.h"

#include <cstring>
#include <stdexcept>

#include "render/frames_recorder.h"
#include "python/src/episode.h"
#include "render/gl_backend.h"
#include "render/scene.h"

namespace py = pybind11;

namespace hunt::python {

pybind11::array_t<uint8_t> render_frame(const WorldSpec& spec, const Episode& episode,
                                        const LastTick* last, int width, int height,
                                        const std::vector<std::string>& overlays) {
  if (width < kMinFrameSide || width > kMaxFrameSide || height < kMinFrameSide ||
      height > kMaxFrameSide)
    throw py::value_error("size: each side must be within " + std::to_string(kMinFrameSide) + ".." +
                          std::to_string(kMaxFrameSide) + " pixels");
  std::string list;
  for (const auto& o : overlays) list += (list.empty() ? "" : ",") + o;
  render::SceneOptions opt;
  opt.width = width;
  opt.height = height;
  try {
    opt.overlays = render::parse_overlays(list);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
  const SimState& state = episode.state();
  render::SceneFrame f = scene_frame_from_state(spec, state, last ? last->view() : TickRecord{});
  if (episode.done()) f.outcome = episode.outcome();
  if (opt.overlays.sensors)
    for (size_t i = 0; i < f.agents.size(); ++i)
      f.agents[i].scan = episode.scan(static_cast<int>(i));
  render::Trails trails;
  if (opt.overlays.trails && last) {
    render::SceneFrame pts;
    const auto& paths = last->paths();
    size_t len = 0;
    for (const auto& p : paths) len = std::max(len, p.size());
    pts.agents.resize(paths.size());
    for (size_t k = 0; k < len; ++k) {
      for (size_t i = 0; i < paths.size(); ++i)
        pts.agents[i].pose.p = paths[i][std::min(k, paths[i].size() - 1)];
      trails.add(pts);
    }
  }
  const render::DrawList draw =
      render::draw_scene(spec, f, opt, opt.overlays.trails && last ? &trails : nullptr);
  const render::Image img = render::render_image(draw);
  py::array_t<uint8_t> out({py::ssize_t{img.height}, py::ssize_t{img.width}, py::ssize_t{3}});
  auto o = out.mutable_unchecked<3>();
  for (int y = 0; y < img.height; ++y) {
    const uint8_t* row = img.row(y);
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < 3; ++c) o(y, x, c) = row[x * 4 + c];
  }
  return out;
}

}  // namespace hunt::python
