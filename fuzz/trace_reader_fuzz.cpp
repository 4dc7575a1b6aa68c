// The trace reader (what `hunt render DIR` and `hunt view` read) on an arbitrary trace.csv,
// every step turned into a scene frame of the first shipped world (greedy_arena): frames or a
// TraceError naming the line.
#include <fstream>

#include "recording/trace_reader.h"
#include "hunt/world_loader.h"
#include "fuzz/fuzz_support.h"
#include "strategies/catalog.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const hunt::WorldSpec spec = hunt::load_world_file(
      hunt_fuzz::source_dir() + "/worlds/greedy_arena.yaml", {}, hunt::strategy_catalog());
  static const std::string path = (hunt_fuzz::scratch_dir() / "trace.csv").string();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    hunt::TraceReader reader(path);
    std::vector<hunt::TraceRow> rows;
    while (reader.next_step(rows)) (void)hunt::scene_frame_from_rows(spec, rows);
  } catch (const hunt::TraceError&) {
  }
  return 0;
}
