// main() of the benchmarks: runs them, then prints for every group "GROUP/teleomap" the ratio
// peer time / teleomap time for each peer "GROUP/<peer>" of the same run (e.g. fk/lingxi5/kdl).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>

namespace {

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.iterations == 0) continue;
      times_[run.benchmark_name()] = run.GetAdjustedRealTime();
    }
  }
  void printRatios() const {
    std::printf("\nRatios in this run (peer time / teleomap time; > 1 means teleomap is faster):\n");
    for (const auto& [name, t] : times_) {
      const auto slash = name.rfind('/');
      if (slash == std::string::npos || name.substr(slash + 1) != "teleomap") continue;
      const std::string group = name.substr(0, slash);
      for (const auto& [peer, tp] : times_) {
        if (peer.rfind(group + "/", 0) == 0 && peer != name && peer.find('/', group.size() + 1) == std::string::npos) {
          std::printf("  %-40s %-12s %8.2fx  (%.1f ns vs %.1f ns)\n", group.c_str(),
                      peer.substr(group.size() + 1).c_str(), tp / t, tp, t);
        }
      }
    }
  }

 private:
  std::map<std::string, double> times_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.printRatios();
  benchmark::Shutdown();
  return 0;
}
