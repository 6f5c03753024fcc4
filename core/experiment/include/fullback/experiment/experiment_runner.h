#pragma once
// Plays an experiment: every arm against the opponent, sides alternating, several matches at once
// (each through fullback::match::run_series on its own port range), and keeps each finished match
// as <out>/<arm>/match_K/result.txt. A re-run reads those and plays only the missing ones (and
// those played with another half time or server).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <fullback/experiment/experiment_config.h>
#include <fullback/experiment/match_record.h>
#include <fullback/match/backend_options.h>

namespace fullback::experiment {

/// One match of the plan.
struct PlannedMatch {
  int arm = 0;               ///< index into ExperimentConfig::arms
  int index = 0;             ///< 0-based match number within the arm
  bool arm_on_right = false; ///< sides alternate: odd matches put the arm on the right
  std::filesystem::path dir; ///< <out>/<arm label>/match_<index>
};

/// Every match of every arm, match 0 of each arm first, then match 1, ... (so a run cut short
/// leaves the arms equally far).
std::vector<PlannedMatch> plan_matches(const ExperimentConfig& c);

/// The folder an arm's matches go to (its label, with characters unsafe in paths replaced).
std::filesystem::path arm_dir(const ExperimentConfig& c, int arm);

/// The server command: "fullback-sim" means the build tree's (<build>/apps/sim/fullback-sim).
std::string resolve_server(const std::string& server, const std::filesystem::path& build_dir);

/// The stored record of a planned match when it exists and was played with these options.
std::optional<MatchRecord> stored_record(const ExperimentConfig& c, const PlannedMatch& m, const std::string& server);

/// The fullback-match configuration of one planned match (the arm as the left command when it
/// plays on the left, else the opponent), with fullstate on the sides that asked for it.
struct MatchSetup {
  std::string left_cmd, right_cmd, left_name, right_name;
  std::vector<std::string> server_args;
};
MatchSetup setup_for(const ExperimentConfig& c, const PlannedMatch& m);

struct RunProgress {
  int played = 0;      ///< matches this run finished
  int to_play = 0;     ///< matches this run plays
  int reused = 0;      ///< stored records reused
  const PlannedMatch* last = nullptr;
  const MatchRecord* last_record = nullptr;
};
using RunProgressFn = std::function<void(const RunProgress&)>;

struct RunOptions {
  std::filesystem::path build_dir;
  bool keep_game_logs = false;  ///< the .rcg files are large; the record keeps what the report needs
  /// Local: `jobs` matches at once here. Slurm: every missing match in one batch of array jobs
  /// (docs/cluster.md), the experiment's folder on a shared file system.
  match::BackendOptions backend;
};

/// Plays the missing matches and returns every arm's records (stored and new), in match order.
std::vector<std::vector<MatchRecord>> run_experiment(const ExperimentConfig& c, const RunOptions& o,
                                                     const RunProgressFn& progress);
/// Reads the stored records only (the report of what has been played so far).
std::vector<std::vector<MatchRecord>> stored_records(const ExperimentConfig& c, const RunOptions& o);

}  // namespace fullback::experiment
