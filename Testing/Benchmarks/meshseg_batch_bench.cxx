// `meshseg batch` as users run it (the command, its local Dask cluster of worker processes) over a
// generated cohort: 24 time series of 10 points, Track Mesh of a 20480-triangle mesh from the first
// point to the other nine, the meshes exported and checked. BM_BatchTrackMesh/1 and /2 run it on one
// and two workers with one thread per task (the workers are the only parallelism); the baseline
// BM_ShellLoopTrack is what the runner replaces: `meshseg track --threads 1` study after study.
// Counters from the runner's report: each study's own seconds (inside its task: loading, tracking,
// writing) and the runner's overhead per study (scheduling, serialisation, the output checks), both
// without the cluster's start and close, which are counted on their own.

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

constexpr int Studies = 24;
constexpr int TimePoints = 10;

void Run(const std::string& command)
{
  if (std::system(command.c_str()) != 0)
    throw std::runtime_error("failed: " + command);
}

/// The cohort, made once per process in a temporary folder.
const fs::path& Cohort()
{
  static const fs::path folder = [] {
    const fs::path path = fs::temp_directory_path() / ("meshseg-batch-bench-" + std::to_string(::getpid()));
    Run("PYTHONPATH=" MESHSEG_PYTHON_DIR " " MESHSEG_PYTHON " " MESHSEG_COHORT_SCRIPT " " + path.string() +
        " --tracking --studies " + std::to_string(Studies) + " --items " + std::to_string(TimePoints) + " > /dev/null");
    return path;
  }();
  return folder;
}

nlohmann::json ReadJson(const fs::path& path)
{
  std::ifstream file(path);
  return nlohmann::json::parse(file);
}

void BM_BatchTrackMesh(benchmark::State& state)
{
  const int workers = static_cast<int>(state.range(0));
  const fs::path out = Cohort() / ("out-" + std::to_string(workers));
  nlohmann::json report;
  for (auto _ : state)
  {
    state.PauseTiming();
    fs::remove_all(out);
    state.ResumeTiming();
    Run(std::string(MESHSEG_CLI) + " batch " + (Cohort() / "manifest.json").string() + " --out " + out.string() +
        " --workers " + std::to_string(workers) + " --threads 1 --quiet > /dev/null");
    state.PauseTiming();
    report = ReadJson(out / "report.json");
    state.ResumeTiming();
  }
  if (report["counts"]["complete"] != Studies)
    state.SkipWithError("not every study completed");
  double own = 0.0, checks = 0.0;
  for (const auto& study : report["studies"])
    for (const auto& task : study["tasks"])
    {
      own += task["seconds"]["total"].get<double>() - task["checks_seconds"].get<double>();
      checks += task["checks_seconds"].get<double>();
    }
  const auto& executor = report["executor"];
  const double tasks = executor["tasks_seconds"].get<double>();
  // On one worker the studies run one after another: what their tasks' wall time has beyond their
  // own work is the runner's (with two, the wall time also holds the idle end of the run).
  const double overhead = (tasks * workers - own) / Studies;
  state.counters["study_own_s"] = own / Studies;
  state.counters["overhead_per_study_s"] = overhead;
  state.counters["overhead_pct"] = 100.0 * overhead / (own / Studies);
  state.counters["checks_per_study_s"] = checks / Studies;
  state.counters["cluster_start_s"] = executor["start_seconds"].get<double>();
  state.counters["cluster_close_s"] = executor["close_seconds"].get<double>();
}
BENCHMARK(BM_BatchTrackMesh)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

void BM_ShellLoopTrack(benchmark::State& state)
{
  const fs::path out = Cohort() / "out-loop";
  for (auto _ : state)
  {
    state.PauseTiming();
    fs::remove_all(out);
    state.ResumeTiming();
    for (int study = 0; study < Studies; ++study)
    {
      const std::string id = "study" + std::string(study < 10 ? "0" : "") + std::to_string(study);
      Run(std::string(MESHSEG_CLI) + " track --sequence " + (Cohort() / (id + "_4d.nrrd")).string() + " --mesh " +
          (Cohort() / (id + "_start.vtk")).string() + " --out " + (out / id).string() + " --threads 1 > /dev/null");
    }
  }
}
BENCHMARK(BM_ShellLoopTrack)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

} // namespace

BENCHMARK_MAIN();
