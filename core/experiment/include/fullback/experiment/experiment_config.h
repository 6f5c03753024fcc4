#pragma once
// An experiment file (experiments/NAME.toml): arms, each a team under test, played against one
// opponent for a number of matches with sides alternating. Paths in the file are relative to it;
// commands may use {build} (the build tree: the directory above fullback-experiment's bin/) and
// the runner's {host} {port} {olcoach_port} {match} {logdir}. Format in docs/experiment.md.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fullback::experiment {

/// A broken experiment file: the message names the file, the field and the line.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The paper's numbers for an arm, shown beside ours (all optional).
struct PaperNumbers {
  std::optional<double> win_rate;           ///< percent
  std::optional<double> expected_win_rate;  ///< percent
  std::optional<double> goals_for;
  std::optional<double> goals_against;
  std::string source;                       ///< e.g. "Cyrus 2021 TDP, Table 1"
};

/// A team: a team file started with fullback-team, or a shell command.
struct TeamSpec {
  std::string label;         ///< name in reports ([[arm]] name / [opponent] label)
  std::string team_name;     ///< the name it connects with (checked against the game log)
  std::string command;       ///< the start command, placeholders not yet expanded
  bool fullstate = false;    ///< the server sends it fullstate (server::fullstate_l/_r for its side)
  std::vector<std::string> server_args;  ///< extra server options for its matches
  PaperNumbers paper;
};

struct ExperimentConfig {
  std::filesystem::path file;
  std::string name;
  std::string description;
  std::string server = "fullback-sim";   ///< "fullback-sim" (the build's), or a path / command name
  std::vector<std::string> server_args;  ///< for every match
  int matches = 100;                     ///< per arm
  int half_time_seconds = 300;
  int jobs = 2;
  int base_port = 17000;
  bool alternate_sides = true;
  bool synch_mode = true;
  double timeout_seconds = 1800;
  std::string out_dir;                   ///< default experiment-out/<name> (relative to the working directory)
  std::string baseline;                  ///< the arm the others are compared with (default: the first)
  TeamSpec opponent;
  std::vector<TeamSpec> arms;

  const TeamSpec& baseline_arm() const;
};

/// Reads and checks an experiment file; `build_dir` replaces {build}. Throws ConfigError.
ExperimentConfig load_experiment(const std::filesystem::path& file, const std::filesystem::path& build_dir);
/// The same from text (tests); relative paths resolve against `base_dir`.
ExperimentConfig parse_experiment(std::string_view text, const std::filesystem::path& source_name,
                                  const std::filesystem::path& base_dir, const std::filesystem::path& build_dir);

/// Replaces {build} in `text`.
std::string expand_build(std::string_view text, const std::filesystem::path& build_dir);

}  // namespace fullback::experiment
