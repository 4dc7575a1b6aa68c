// The one results.csv reader (hunt stats, --resume, --merge, hunt figures, hunt view) on an
// arbitrary file, without and with a small sweep's schema, its table then aggregated as
// aggregate.csv is: a table, or a UsageError naming the place.
#include <string>

#include "experiments/point_aggregate.h"
#include "hunt/results_table.h"
#include "hunt/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  hunt::ResultsSchema schema;
  schema.sweep_fingerprint = "8650f1688e52d0e6";
  schema.points = 2;
  schema.seeds = {1, 2};
  schema.keys = [](size_t p) { return std::vector<std::string>{p == 0 ? "20" : "30"}; };
  const hunt::ResultsSchema* const schemas[] = {nullptr, &schema};
  for (const hunt::ResultsSchema* s : schemas) {
    try {
      const hunt::ResultsTable t = hunt::read_results_table(text, "results.csv", s);
      (void)hunt::aggregate_table_csv(t, hunt::aggregate_points(t));
    } catch (const hunt::UsageError&) {
    }
  }
  return 0;
}
