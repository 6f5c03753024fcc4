#pragma once
// Plays a series as Slurm array jobs, one match per task: the runner writes the series
// (OUT/slurm/series.toml) and a task script, submits with sbatch, and every task runs
// fullback-match-task on its node (server and both teams there, on free local ports), which
// writes OUT/match_N/ as the local backend would plus OUT/match_N/result.toml. The runner
// polls squeue and the result files, reports progress as results appear, submits tasks that
// ended without a result again (SlurmOptions::max_retries) and turns a task that never
// produced one into an invalid match whose reason quotes the task's log (docs/cluster.md).
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <fullback/match/series_backend.h>

namespace fullback::match {

class SlurmBackend final : public SeriesBackend {
 public:
  explicit SlurmBackend(SlurmOptions options) : opt_(std::move(options)) {}
  std::vector<MatchResult> run(const RunnerConfig& cfg, const ProgressFn& progress) override;

 private:
  SlurmOptions opt_;
};

/// Match `index` of batch series `series`.
struct BatchMatch {
  std::size_t series = 0;
  int index = 0;
};

/// Matches of one or more series played as one set of array jobs: an experiment's arms are
/// series of their own (other commands, other folders) and go to the cluster together. Each
/// match writes to its series' out_dir/match_<index>/ as in a series of its own.
struct MatchBatch {
  std::vector<RunnerConfig> series;
  std::vector<BatchMatch> matches;
  std::filesystem::path work_dir;  ///< task script, submission lists, logs; on the shared folder
};

/// Called on the calling thread as each match of a batch finishes (matches[item]).
using MatchDoneFn = std::function<void(std::size_t item, const MatchResult& result)>;

/// Plays a batch on Slurm as SlurmBackend does a series; results in the batch's order, each with
/// its index in its series. The task logs are work_dir/logs/match_<item>.log.
std::vector<MatchResult> run_slurm_batch(const SlurmOptions& options, const MatchBatch& batch, const MatchDoneFn& done);

/// The sbatch command line (shell-quoted) for an array of `tasks` tasks running `script` with
/// its arguments; the array's task k logs to `log_pattern` (sbatch's %A/%a placeholders).
std::string sbatch_command(const SlurmOptions& opt, int tasks, const std::string& chdir, const std::string& log_pattern,
                           const std::vector<std::string>& script_and_args);

/// Reads sbatch --parsable output ("1234" or "1234;cluster"); -1 when there is no job id.
long parse_job_id(const std::string& sbatch_output);

/// Single-quotes a word for /bin/sh.
std::string shell_quote(const std::string& word);

/// fullback-match-task next to the running program (/proc/self/exe), or "" when unknown.
std::string default_task_binary();

}  // namespace fullback::match
