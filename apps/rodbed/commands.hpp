// The subcommands of the rodbed program; each lives in its own cmd_*.cpp and returns an exit
// code (0 ok, 1 failure during a run, 2 bad input).
#pragma once

#include <string>
#include <vector>

namespace rodbed::app {

struct CommonOptions {
  std::string program;  // argv[0], for the commands printed to continue
  std::string case_file;
  std::vector<std::string> overrides;  // --set key.path=value
  std::string out_dir;
  bool quiet = false;
  int threads = 0;  // 0: from the case or OpenMP
};

struct InfoOptions {
  bool json = false;
  bool schema = false;
};
struct RunOptions {
  std::string from;  // checkpoint to start or continue from
};
struct BenchOptions {
  std::string from;
  long long steps = 20000;
  bool json = false;
  bool agitated = false;
  bool shuffled = false;
  bool no_reorder = false;
  bool coupled = false;
};
struct SweepOptions {
  std::string velocities = "0.2:2.6:0.2";
  int jobs = 1;
  int ranks = 1;                  // processes per point (each point under MPIEXEC when > 1)
  std::string mpiexec = "mpirun";  // the MPI launcher for points of several processes
};
struct AnalyseOptions {
  std::string run_dir;
};
struct DecomposeOptions {
  std::string from;        // the saved bed whose rods and contacts give the cost
  std::string cut_from;    // if set, also the bisection of this bed's cost, evaluated on FROM
  std::vector<int> ranks;  // rank counts to cut it for
  bool json = false;
};

int cmd_info(const CommonOptions& common, const InfoOptions& opts);
int cmd_pack(const CommonOptions& common);
int cmd_run(const CommonOptions& common, const RunOptions& opts);
int cmd_bench(const CommonOptions& common, const BenchOptions& opts);
int cmd_sweep(const CommonOptions& common, const SweepOptions& opts);
int cmd_analyse(const CommonOptions& common, const AnalyseOptions& opts);
int cmd_decompose(const CommonOptions& common, const DecomposeOptions& opts);

}  // namespace rodbed::app
