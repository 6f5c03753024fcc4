#pragma once
// The DecisionMaker for `fullback-player --team-config FILE`: reads the team file, checks every
// role's plugins at start (so a broken configuration fails before connecting), and at the first
// cycle runs the role of the player's shirt number as the server assigned it (the launcher
// starts players in number order, goalie first, so that number is the configured one).
#include <map>
#include <memory>
#include <ostream>

#include <fullback/plugin_host/plugin_decision_maker.h>

namespace fullback::host {

class TeamDecisionMaker : public agent::DecisionMaker {
 public:
  /// Throws ConfigError or PluginLoadError. `fixed_unum` > 0 selects the role up front.
  TeamDecisionMaker(const std::filesystem::path& team_file, std::ostream* log, int fixed_unum = 0);
  ~TeamDecisionMaker() override;

  void decide(const agent::DecisionInput& in, CommandSet& out) override;
  void on_exit() override;

  const TeamConfig& config() const { return config_; }
  /// The running role's decision maker (nullptr before the number is known).
  const PluginDecisionMaker* active() const { return active_.get(); }
  /// Shown every kick decision of the running role's kick plugin (the dataset writer); finished
  /// when the player leaves.
  void set_kick_observer(std::unique_ptr<KickObserver> o);
  int unum() const { return unum_; }

 private:
  void select(int unum);
  TeamConfig config_;
  std::ostream* log_;
  PluginRegistry registry_;
  int unum_ = 0;
  std::map<std::string, std::unique_ptr<PluginDecisionMaker>> checked_;  ///< one per role, until selected
  std::unique_ptr<KickObserver> observer_;  // outlives active_ (declared first)
  std::unique_ptr<PluginDecisionMaker> active_;
};

}  // namespace fullback::host
