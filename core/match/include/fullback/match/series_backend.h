#pragma once
// A series backend plays the matches of a series somewhere and hands back one MatchResult per
// match; the statistics and reports after it are the same for every backend. run_series()
// picks one from RunnerConfig::backend, so a command only needs to fill that in.
#include <memory>
#include <vector>

#include <fullback/match/match_runner.h>

namespace fullback::match {

class SeriesBackend {
 public:
  virtual ~SeriesBackend() = default;
  /// Plays matches 0..cfg.matches-1; calls progress (on the calling thread or under a lock,
  /// never concurrently) after each finished match. Results sorted by index, one per match.
  virtual std::vector<MatchResult> run(const RunnerConfig& cfg, const ProgressFn& progress) = 0;
};

/// This machine: cfg.jobs matches at once, slot k on ports cfg.base_port + 10 k.
class LocalBackend final : public SeriesBackend {
 public:
  std::vector<MatchResult> run(const RunnerConfig& cfg, const ProgressFn& progress) override;
};

/// A Slurm array job, one match per task (slurm_backend.h).
std::unique_ptr<SeriesBackend> make_backend(const BackendOptions& options);

}  // namespace fullback::match
