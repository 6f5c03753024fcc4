#pragma once
// The DecisionMaker the player loop calls when a team file is given: it runs the role's slots.
// Ball kickable: the kick slot, else the move slot; then the view slot, every cycle. Each slot
// decides on the world it is configured for (WM or FWM). A slot call that throws, or overruns its
// share of the cycle budget, is logged and counted, and the slot's built-in fallback decides
// instead; the player keeps playing.
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <fullback/agent/decision_maker.h>
#include <fullback/plugin_host/kick_observer.h>
#include <fullback/plugin_host/plugin_registry.h>
#include <fullback/team_config/team_config.h>

namespace fullback::host {

struct SlotStats {
  std::uint64_t calls = 0;        ///< plugin calls made
  std::uint64_t exceptions = 0;   ///< calls that threw
  std::uint64_t overruns = 0;     ///< calls over the slot's budget
  std::uint64_t fallbacks = 0;    ///< cycles decided by the built-in fallback (incl. no plugin)
  std::uint64_t fwm_missing = 0;  ///< cycles that asked for the FWM without one (decided on the WM)
  double max_ms = 0;              ///< slowest call seen
};

/// The PluginContext of one player: its role, number and predictors.
class PlayerPluginContext : public PluginContext {
 public:
  PlayerPluginContext(std::string role, int unum) : role_(std::move(role)), unum_(unum) {}
  std::string_view role() const override { return role_; }
  int unum() const override { return unum_; }
  const Predictor* predictor(std::string_view name) const override;
  const WorldState* world(WorldSource source) const override;
  void add_predictor(std::string name, PluginPtr<Predictor> p);
  /// The worlds of the decision being run (nullptr, nullptr after it).
  void set_worlds(const WorldState* wm, const WorldState* fwm) { wm_ = wm; fwm_ = fwm; }

 private:
  std::string role_;
  int unum_;
  const WorldState* wm_ = nullptr;
  const WorldState* fwm_ = nullptr;
  std::map<std::string, PluginPtr<Predictor>, std::less<>> predictors_;
};

class PluginDecisionMaker : public agent::DecisionMaker {
 public:
  /// Loads and creates the role's plugins. Throws PluginLoadError (with the config position).
  PluginDecisionMaker(PluginRegistry& registry, const RoleConfig& role, int unum, std::ostream* log);
  ~PluginDecisionMaker() override;

  void decide(const agent::DecisionInput& in, CommandSet& out) override;

  const SlotStats& stats(Slot s) const { return stats_[static_cast<std::size_t>(s)]; }
  /// The last kick decision (plugin or fallback), as logged.
  const KickDecision& last_kick() const { return last_kick_; }
  /// True when the last kick came from the host's fallback, not from the kick plugin.
  bool last_kick_was_fallback() const { return last_kick_fallback_; }
  /// Shown every kick the plugin decides (not the fallback's); nullptr: none. Not owned.
  void set_kick_observer(KickObserver* o) { kick_observer_ = o; }
  const PlayerPluginContext& context() const { return *context_; }

  /// Default shares of the cycle budget when a slot sets none.
  static constexpr double kDefaultBodyShare = 0.6;
  static constexpr double kDefaultViewShare = 0.3;

 private:
  struct SlotRuntime {
    Slot slot;
    WorldSource world = WorldSource::Noisy;
    SourcePos world_pos;
    std::string plugin_name;
    double share = 0;
  };
  const WorldState& world_for(SlotRuntime& s, const agent::DecisionInput& in);
  /// Runs one plugin call (into a scratch command set); false when it threw or overran its
  /// share of `budget_ms`, and the caller's fallback decides.
  template <class Call>
  bool guarded(Slot slot, double budget_ms, Call&& call);
  /// The body decision: the kick slot (ball kickable) or the move slot, then the view slot.
  void decide_kick(const agent::DecisionInput& in, CommandSet& out);
  void decide_move(const agent::DecisionInput& in, CommandSet& out);
  void decide_view(const agent::DecisionInput& in, bool kicked, CommandSet& out);
  void report(Slot s, const std::string& what, std::uint64_t count);

  std::string role_name_;
  int unum_;
  std::ostream* log_;
  std::array<SlotRuntime, 3> slots_;
  std::array<SlotStats, 3> stats_{};
  KickDecision last_kick_;
  bool last_kick_fallback_ = false;
  KickObserver* kick_observer_ = nullptr;
  // Declaration order is destruction order reversed: behaviours go first, then the context
  // (and its predictors), each object releasing its library share after its destructor ran.
  std::unique_ptr<PlayerPluginContext> context_;
  PluginPtr<MoveBehaviour> move_;
  PluginPtr<KickBehaviour> kick_;
  PluginPtr<ViewBehaviour> view_;
};

}  // namespace fullback::host
