// Runs the benchmarks, then prints hunt's overhead over the bare Box2D loop as ratios
// (BM_HuntTick/N ÷ BM_BareBox2dTick/N, and BM_PhysicsTick/N ÷ BM_BareBox2dTick/N), and the
// batch speed-up of --jobs 2 over --jobs 1 (BM_Fig7Batch), and the trace's share of a run's
// tick time (BM_TraceShare).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>

namespace {

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs)
      if (r.run_type == Run::RT_Iteration || r.aggregate_name == "median") {
        times_[r.run_name.str()] = r.GetAdjustedRealTime();
        cpu_[r.run_name.str()] = r.GetAdjustedCPUTime();
      }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    const auto j1 = times_.find("BM_Fig7Batch/1/iterations:1/real_time"),
               j2 = times_.find("BM_Fig7Batch/2/iterations:1/real_time");
    if (j1 != times_.end() && j2 != times_.end())
      std::printf("speed-up hunt batch --jobs 2 over --jobs 1 (Fig. 7 slice) = %.2f\n",
                  j1->second / j2->second);
    // CPU time: the process's own, which another process on the machine slows less.
    const auto t0 = cpu_.find("BM_TraceShare/0"), t1 = cpu_.find("BM_TraceShare/1");
    if (t0 != cpu_.end() && t1 != cpu_.end())
      std::printf("trace writing's share of a run's CPU time (bcsla_sim2_env1) = %.1f %%\n",
                  100.0 * (t1->second - t0->second) / t1->second);
    for (const char* n : {"5", "50", "500"}) {
      const auto bare = times_.find(std::string("BM_BareBox2dTick/") + n);
      if (bare == times_.end()) continue;
      for (const char* what : {"BM_HuntTick/", "BM_HuntTickSearch/", "BM_PhysicsTick/"}) {
        const auto t = times_.find(std::string(what) + n);
        if (t != times_.end())
          std::printf("ratio %s%s / BM_BareBox2dTick/%s = %.2f\n", what, n, n,
                      t->second / bare->second);
      }
    }
  }

 private:
  std::map<std::string, double> times_, cpu_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
