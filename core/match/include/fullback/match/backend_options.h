#pragma once
// Where a match series runs: on this machine (several matches at once on separate ports) or
// on a Slurm cluster (one array job, one match per task). Every command that plays series
// (fullback-match, fullback-dataset collect, fullback-experiment run) takes the same options:
// call parse_backend_option() in its argument loop and print backend_usage() in its --help.
#include <string>
#include <string_view>
#include <vector>

namespace fullback::match {

enum class BackendKind { Local, Slurm };

/// sbatch settings and how the runner waits for the tasks (docs/cluster.md).
struct SlurmOptions {
  std::string partition;                 ///< sbatch --partition; empty: the cluster's default
  std::string time_limit;                ///< sbatch --time per task (e.g. "00:30:00"); empty: default
  int cpus_per_task = 0;                 ///< sbatch --cpus-per-task; 0: the cluster's default
  std::vector<std::string> sbatch_args;  ///< further sbatch options, e.g. --account=X, --mem=4G
  int max_retries = 2;                   ///< a task that leaves no result is submitted again this often
  int max_parallel = 0;                  ///< array throttle (--array=...%N); 0: no limit
  int max_array_size = 1000;             ///< matches per array job (the cluster's MaxArraySize - 1)
  double poll_seconds = 5;               ///< how often squeue and the result files are looked at
  std::string job_name = "fullback-series";
  /// The program each task runs; empty: fullback-match-task next to the running executable.
  /// It must exist at this path on every node (docs/cluster.md).
  std::string task_binary;
  std::string sbatch = "sbatch";         ///< the Slurm client commands (tests substitute fakes)
  std::string squeue = "squeue";
  std::string scancel = "scancel";
};

struct BackendOptions {
  BackendKind kind = BackendKind::Local;
  SlurmOptions slurm;
};

std::string_view backend_name(BackendKind kind);

/// The --help lines for the options parse_backend_option() reads.
std::string_view backend_usage();

enum class OptionParse { NotMine, Ok, Error };

/// Reads one backend option at argv[i] (advancing i past its value): --backend local|slurm,
/// --backend-config FILE, --slurm-partition P, --slurm-time T, --slurm-cpus N, --slurm-arg ARG,
/// --slurm-retries N, --slurm-max-parallel N, --slurm-poll S, --task-binary PATH. Options apply
/// in the order given. On Error, `error` says which option and why.
OptionParse parse_backend_option(int argc, char** argv, int& i, BackendOptions& out, std::string& error);

/// Applies a TOML file's `backend = "local"|"slurm"` and its [slurm] table (keys: partition,
/// time, cpus_per_task, sbatch_args, max_retries, max_parallel, max_array_size, poll_seconds,
/// job_name, task_binary) to `out`. Returns an error naming the file and key, or "".
std::string load_backend_toml(const std::string& path, BackendOptions& out);

}  // namespace fullback::match
