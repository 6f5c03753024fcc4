#pragma once
// Team and role configuration, read from TOML. A team file names the team, the server, the
// eleven players and their roles, where plugins are found and how to log. A role says which
// plugin fills each slot (move, kick, view), with its parameter table and the world it decides
// on, plus named predictors. Every error names file:line:column. Only reading: loading the
// plugins a role names is the plugin host's (core/plugin_host), whose namespace this shares.
#include <filesystem>
#include <map>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fullback/sdk/plugin_params.h>
#include <fullback/sdk/world_state.h>

namespace fullback::host {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Slot : std::uint8_t { Move, Kick, View };
std::string_view slot_name(Slot s);

struct SlotConfig {
  std::string plugin;          ///< name ("starter_kick") or path to a .so
  SourcePos plugin_pos;        ///< where `plugin = ...` was written
  WorldSource world = WorldSource::Noisy;
  SourcePos world_pos;         ///< where the world was chosen (the slot or the team's [worlds])
  double budget_share = 0.0;   ///< share of the cycle budget; 0 = the slot's default
  Params params;               ///< the slot's [<slot>.params] table
};

struct PredictorConfig {
  std::string name;            ///< what behaviours ask the PluginContext for
  std::string plugin;
  SourcePos plugin_pos;
  std::optional<WorldSource> world;  ///< `world =`; empty: the world its model was made for
  SourcePos world_pos;
  Params params;               ///< the table's other keys (`weights = ...`) and its [params] table
};

struct RoleConfig {
  std::string name;
  SourcePos pos;
  bool goalie = false;
  std::optional<SlotConfig> move, kick, view;  ///< empty: the host's built-in fallback
  std::vector<PredictorConfig> predictors;
  const std::optional<SlotConfig>& slot(Slot s) const { return s == Slot::Move ? move : s == Slot::Kick ? kick : view; }
};

struct PlayerConfig {
  int unum = 0;
  std::string role;
  SourcePos pos;
};

/// What a role's players want from their heterogeneous type (read by the online coach).
enum class CoachWant : std::uint8_t {
  Speed,    ///< the fastest real top speed (forwards, wings)
  Stamina,  ///< the best stamina-per-metre / kick-reach trade-off (defenders, midfielders)
  Default,  ///< type 0 (the goalie)
};

/// The optional [coach] section: whether fullback-team starts the online coach, and how the
/// coach gives player types to roles. Absent keys keep these defaults.
struct CoachConfig {
  bool enabled = true;                       ///< fullback-team starts fullback-coach
  SourcePos pos;                             ///< the [coach] table (empty when absent)
  std::map<std::string, CoachWant> wants;    ///< role name -> want ([coach.wants]); unlisted: goalie
                                             ///< roles Default, the others Stamina
  std::vector<int> order;                    ///< shirt numbers that choose first; the rest by number
  double speed_tolerance = 0.01;             ///< top speeds this close (m/cycle) count as equal
  double stamina_weight = 1.0;               ///< the Stamina want's score: stamina per metre,
  double kick_weight = 0.5;                  ///< kickable area
  double speed_weight = 1.0;                 ///< and real top speed (each normalised over the types)
  bool substitute_tired = true;              ///< substitute tired players at goals / half time
  double tired_distance = 1500.0;            ///< metres run since the last change that count as tired
  int substitute_from_cycle = 3000;          ///< no tired substitutions before this cycle
};

/// The optional [dataset] section: each player writes a row per kick decision of its kick
/// plugin (docs/dataset.md). fullback-player's --dataset-* options override it.
struct DatasetConfig {
  bool enabled = false;
  SourcePos pos;                 ///< the [dataset] table (empty when absent)
  std::filesystem::path dir;     ///< resolved against the team file
  bool truth = false;            ///< also the features on the fullstate world, in a .truth.npy beside
  int flush_rows = 64;           ///< rows buffered before they are written
  int match = 0;                 ///< the match number written in every row
};

struct TeamConfig {
  std::filesystem::path file;
  std::string team_name = "Fullback";
  std::string host = "127.0.0.1";
  int port = 6000;
  int coach_port = 6002;
  int protocol_version = 19;
  std::vector<PlayerConfig> players;               ///< eleven, by unum
  std::map<std::string, RoleConfig> roles;
  std::vector<std::filesystem::path> plugin_paths;  ///< resolved against the team file
  bool unload_plugins = false;
  std::filesystem::path log_dir;                    ///< resolved; empty = no log files
  std::string log_level = "info";
  CoachConfig coach;
  DatasetConfig dataset;

  const PlayerConfig& player(int unum) const;
  const RoleConfig& role_of(int unum) const;
  /// The goalie first, then the others by number (the order the launcher starts them).
  std::vector<int> start_order() const;
};

/// Reads and validates a team file (and the role files it names). Throws ConfigError.
TeamConfig load_team_config(const std::filesystem::path& file);
/// Reads one role file on its own (for tests and tools). Throws ConfigError.
RoleConfig load_role_file(const std::filesystem::path& file, std::string role_name);

}  // namespace fullback::host
