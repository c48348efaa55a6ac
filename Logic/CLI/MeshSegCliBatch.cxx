#include "MeshSegCliBatch.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>
#include <vector>

namespace meshseg::cli {

namespace {

/// <build>/python: the package folder beside bin/, where the build puts the `meshseg` package.
std::filesystem::path PythonPackageFolder()
{
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error)
    throw std::runtime_error("batch: cannot find this program's folder (/proc/self/exe)");
  return executable.parent_path().parent_path() / "python";
}

/// Replaces this process by `python3 -m meshseg.batch ARGS` (so that Ctrl+C and the exit status
/// are the runner's own).
[[noreturn]] void RunPythonRunner(const std::vector<std::string>& args)
{
  const std::filesystem::path folder = PythonPackageFolder();
  if (!std::filesystem::exists(folder / "meshseg" / "batch" / "runner.py"))
    throw std::runtime_error("batch: the meshseg Python package is not built (" + folder.string() +
                             "; configure with MESHSEG_BUILD_PYTHON=ON)");
  const char* old = std::getenv("PYTHONPATH");
  const std::string path = folder.string() + (old && *old ? ":" + std::string(old) : "");
  ::setenv("PYTHONPATH", path.c_str(), 1);
  std::vector<std::string> words = { MESHSEG_PYTHON_EXECUTABLE, "-m", "meshseg.batch" };
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& word : words)
    argv.push_back(word.data());
  argv.push_back(nullptr);
  ::execv(argv[0], argv.data());
  throw std::runtime_error("batch: cannot start " + std::string(MESHSEG_PYTHON_EXECUTABLE) + ": " + std::strerror(errno));
}

} // namespace

void AddBatchSubcommand(std::map<std::string, Subcommand>& commands)
{
  commands["batch"] = {
    "batch MANIFEST.json --out DIR [--scheduler ADDRESS] [--workers N] [--retries K]",
    "Run recorded work over many studies on Dask (docs/batch.md): each study of the manifest (a volume or a\n"
    "4D sequence, a start mesh or a segmentation, an optional reference) gets its steps (track, replay,\n"
    "detect_edges, export, compare), one task per study (or per item of a sequence, \"tasks\": \"items\").\n"
    "The manifest is checked before anything runs. Every output is written under a temporary name, checked\n"
    "and renamed; DIR/report.json and DIR/report.md list each study's status, outputs (sha256), metrics\n"
    "and seconds. Running the same manifest again skips the studies whose outputs are complete.\n"
    "Options:\n"
    "  --scheduler ADDRESS  submit to a running Dask scheduler (e.g. one dask-jobqueue started on Slurm)\n"
    "  --workers N          worker processes of the local cluster (default: the cores; 0: in this process)\n"
    "  --retries K          times a task whose worker died is run again on another worker (2)\n"
    "  --threads T          threads of each task's tracking and propagation (default: cores / workers)\n"
    "  --quiet              no progress bar\n"
    "Exit status: 0 all studies complete, 1 a study failed, 2 a bad manifest or usage, 130 interrupted.",
    RunPythonRunner
  };
}

} // namespace meshseg::cli
