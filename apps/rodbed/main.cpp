// rodbed: CFD-DEM of rod-like particles in gas-fluidised beds. Command-line entry point.
#include <cstdio>
#include <iostream>
#include <string_view>

#include <mpi.h>
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "rodbed/case/case_loader.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/core/version.hpp"
#include "rodbed/parallel/communicator.hpp"
#include "stop_signal.hpp"

namespace {

void add_common(CLI::App* sub, rodbed::app::CommonOptions& o, bool needs_case = true) {
  auto* c = sub->add_option("case", o.case_file, "Case file (YAML), e.g. cases/small_bed.yaml");
  if (needs_case) c->required();
  sub->add_option("--set", o.overrides,
                  "Override a case key, e.g. --set gas.inlet_velocity=2.0 (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  sub->add_option("--out", o.out_dir, "Output folder (default: runs/<case name>)");
  sub->add_flag("--quiet", o.quiet, "No progress display");
  sub->add_option("--threads", o.threads, "OpenMP threads (default: the case's, or all cores)");
}

// hypre is built on MPI; a serial run is one rank.
struct MpiSession {
  MpiSession(int& argc, char**& argv, bool wanted) noexcept : active(wanted) {
    if (active) MPI_Init(&argc, &argv);
  }
  ~MpiSession() {
    if (active) MPI_Finalize();
  }
  bool active;
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

}  // namespace

// Under mpirun every process runs the command; only the first speaks (progress, tables,
// errors), the others' standard output is silenced. Input errors and run failures are found
// alike on every process (the same input, or a verdict shared by the guards), so the first
// process reports them; anything else may have struck one process alone, which reports it and
// stops them all.
int report_failure(const char* what, const std::string& message, int code, bool shared) {
  const rodbed::Communicator world = rodbed::Communicator::world();
  if (world.size() == 1 || world.is_root()) {
    std::cerr << "rodbed: " << what << message << "\n";
  } else if (!shared) {
    std::cerr << "rodbed (process " << world.rank() << "): " << what << message << "\n";
  }
  if (!shared && world.size() > 1) MPI_Abort(MPI_COMM_WORLD, code);
  return code;
}

namespace {

int run_command_line(int argc, char** argv) {
  using namespace rodbed::app;
  // A sweep starts its points as child processes, under mpirun with --ranks; MPI initialised
  // here would hand its own environment to them, and mpirun does not start inside another MPI
  // job. A sweep is one process, so it never initialises MPI.
  const MpiSession mpi(argc, argv, !(argc > 1 && std::string_view(argv[1]) == "sweep"));
  if (!rodbed::Communicator::world().is_root()) std::cout.rdbuf(nullptr);
  CLI::App app{
      "rodbed: CFD-DEM simulation of rod-like (spherocylinder) particles in "
      "gas-fluidised beds"};
  app.set_version_flag("--version", std::string("rodbed ") + rodbed::kVersion);
  app.require_subcommand(1);

  CommonOptions common;
  InfoOptions info;
  RunOptions run;
  BenchOptions bench;
  SweepOptions sweep;
  AnalyseOptions analyse;
  DecomposeOptions decompose;

  auto* s_info = app.add_subcommand("info",
                                    "Print rod properties, contact times, DEM step, "
                                    "bed pressure drop and an Ergun U_mf estimate");
  add_common(s_info, common, false);
  s_info->add_flag("--json", info.json, "Print as JSON");
  s_info->add_flag("--schema", info.schema, "Print the case-file reference (Markdown)");

  auto* s_pack = app.add_subcommand("pack",
                                    "Pour the rods into the bed and let them settle; "
                                    "writes OUT/packed.h5");
  add_common(s_pack, common);

  auto* s_run = app.add_subcommand("run", "Run the coupled CFD-DEM simulation");
  add_common(s_run, common);
  s_run->add_option("--from", run.from, "Start (or continue) from this checkpoint");

  auto* s_bench = app.add_subcommand("bench", "Time DEM steps (no gas) on a packed bed");
  add_common(s_bench, common);
  s_bench->add_option("--from", bench.from, "Packed state (default: pack first, not timed)");
  s_bench->add_option("--steps", bench.steps, "DEM steps to time (at least 1)");
  s_bench->add_flag("--json", bench.json, "Last line: a JSON object with particle_steps_per_s");
  s_bench->add_flag("--agitated", bench.agitated,
                    "Give every rod a random velocity of about 1 m/s first");
  s_bench->add_flag("--shuffled", bench.shuffled,
                    "Store the rods in random order first (a well-mixed bed's memory order)");
  s_bench->add_flag("--no-reorder", bench.no_reorder,
                    "Keep the rods in their stored order (no cell-order reordering at rebuilds)");
  s_bench->add_flag("--coupled", bench.coupled, "Time whole coupled steps (gas + coupling + DEM)");

  auto* s_sweep = app.add_subcommand("sweep", "Run the case at several gas velocities");
  add_common(s_sweep, common);
  s_sweep->add_option("--velocities", sweep.velocities, "first:last:step in m/s, or a,b,c");
  s_sweep->add_option("--jobs", sweep.jobs, "Velocities run at the same time");
  s_sweep->add_option(
      "--ranks", sweep.ranks,
      "MPI processes per velocity (each point run as MPIEXEC -np RANKS rodbed run)");
  s_sweep->add_option("--mpiexec", sweep.mpiexec, "MPI launcher for --ranks above 1")
      ->capture_default_str();

  auto* s_decompose = app.add_subcommand(
      "decompose",
      "Cut a saved bed into one block per rank (equal z slabs and bisection by cost) and print "
      "the balance and halo traffic of each; steps nothing");
  add_common(s_decompose, common);
  s_decompose
      ->add_option("--from", decompose.from,
                   "Saved state (packed bed or checkpoint) whose rods and contacts give the cost")
      ->required();
  s_decompose->add_option("--ranks", decompose.ranks, "Rank counts, e.g. 2,4,8,64,512")
      ->delimiter(',')
      ->required();
  s_decompose->add_option(
      "--cut-from", decompose.cut_from,
      "Saved state (e.g. the packed bed a run started from) whose cost gives a stale cut, shown "
      "on --from's bed next to the re-cut");
  s_decompose->add_flag("--json", decompose.json, "Last line: a JSON object with the same numbers");
  s_decompose->footer(
      "Example: rodbed decompose cases/small_bed.yaml --from cases/packed/small_bed_seed1.h5 "
      "--ranks 2,4,8\n         rodbed decompose cases/small_bed.yaml --from run/checkpoint.h5 "
      "--cut-from cases/packed/small_bed_seed1.h5 --ranks 2,4,8\n"
      "The cost model, the cuts and the columns: docs/parallel.md");

  auto* s_analyse = app.add_subcommand("analyse", "Analyse a run folder (CSV + PNG)");
  s_analyse->add_option("run_dir", analyse.run_dir, "Output folder of a run")->required();
  s_analyse->add_flag("--quiet", common.quiet, "No progress display");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : rodbed::kExitBadInput;
  }
  try {
    // The case key's range and wording, so --threads and --set threads=N are refused alike.
    rodbed::check_key_range("(command line)", "--threads", "threads", common.threads);
    common.program = argv[0];
    if (*s_run || *s_pack || *s_sweep) install_stop_handlers();
    if (*s_info) return cmd_info(common, info);
    if (*s_pack) return cmd_pack(common);
    if (*s_run) return cmd_run(common, run);
    if (*s_bench) return cmd_bench(common, bench);
    if (*s_sweep) return cmd_sweep(common, sweep);
    if (*s_analyse) return cmd_analyse(common, analyse);
    if (*s_decompose) return cmd_decompose(common, decompose);
  } catch (const rodbed::InputError& e) {
    return report_failure("error: ", e.what(), rodbed::kExitBadInput, true);
  } catch (const rodbed::Interrupted& e) {
    return report_failure((std::string(signal_name(stop_signal())) + " received: ").c_str(),
                          e.what(), exit_code_for_signal(stop_signal()), true);
  } catch (const rodbed::RunError& e) {
    return report_failure("run failed: ", e.what(), rodbed::kExitRunFailure, true);
  } catch (const std::exception& e) {
    return report_failure("failed: ", e.what(), rodbed::kExitRunFailure, false);
  }
  return rodbed::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run_command_line(argc, argv);
  } catch (...) {  // only the set-up of the command line is left to fail here (out of memory)
    std::fputs("rodbed: failed: the command line could not be set up\n", stderr);
    return rodbed::kExitRunFailure;
  }
}
