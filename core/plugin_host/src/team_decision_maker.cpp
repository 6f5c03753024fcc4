#include <fullback/plugin_host/team_decision_maker.h>

#include <sstream>

namespace fullback::host {

namespace {
// A team's players share one console: each line goes out in one write, so lines never interleave.
void write_line(std::ostream& log, const std::ostringstream& line) { log << line.str() << std::flush; }

PluginRegistry::Options registry_options(const TeamConfig& cfg) {
  PluginRegistry::Options o;
  o.search_dirs = cfg.plugin_paths;
  o.unload = cfg.unload_plugins;
  return o;
}
}  // namespace

TeamDecisionMaker::TeamDecisionMaker(const std::filesystem::path& team_file, std::ostream* log, int fixed_unum)
    : config_(load_team_config(team_file)), log_(log), registry_(registry_options(config_)) {
  if (fixed_unum > 0) {
    select(fixed_unum);
    return;
  }
  // Build every role once now, so any load or parameter error stops the player before it connects.
  for (const auto& p : config_.players) {
    if (checked_.count(p.role)) continue;
    checked_.emplace(p.role, std::make_unique<PluginDecisionMaker>(registry_, config_.roles.at(p.role), p.unum, log_));
  }
}

TeamDecisionMaker::~TeamDecisionMaker() = default;

void TeamDecisionMaker::select(int unum) {
  unum_ = unum;
  const RoleConfig& role = config_.role_of(unum);
  active_ = std::make_unique<PluginDecisionMaker>(registry_, role, unum, log_);
  active_->set_kick_observer(observer_.get());
  checked_.clear();
  if (!log_) return;
  std::ostringstream line;
  line << "[plugin] player " << unum << " runs role '" << role.name << "' of " << config_.file.string() << "\n";
  write_line(*log_, line);
}

void TeamDecisionMaker::decide(const agent::DecisionInput& in, CommandSet& out) {
  if (!active_) {
    const int unum = in.wm.self.unum;
    if (unum < 1 || unum > 11) return;  // number not known yet
    try {
      select(unum);
    } catch (const std::exception& e) {
      // Every role was built at start, so this is unexpected; keep playing with the fallbacks.
      if (log_) {
        std::ostringstream line;
        line << "[plugin] player " << unum << ": " << e.what() << "; using the built-in fallbacks\n";
        write_line(*log_, line);
      }
      active_ = std::make_unique<PluginDecisionMaker>(registry_, RoleConfig{}, unum, log_);
    }
  }
  active_->decide(in, out);
}

void TeamDecisionMaker::set_kick_observer(std::unique_ptr<KickObserver> o) {
  observer_ = std::move(o);
  if (active_) active_->set_kick_observer(observer_.get());
}

void TeamDecisionMaker::on_exit() {
  if (observer_) observer_->finish();
  if (!active_ || !log_) return;
  for (Slot s : {Slot::Move, Slot::Kick, Slot::View}) {
    const SlotStats& st = active_->stats(s);
    std::ostringstream line;
    line << "[plugin] player " << unum_ << " " << slot_name(s) << " slot: calls=" << st.calls << " exceptions=" << st.exceptions
         << " overruns=" << st.overruns << " fallbacks=" << st.fallbacks << " fwm_missing=" << st.fwm_missing
         << " max_ms=" << st.max_ms << "\n";
    write_line(*log_, line);
  }
}

}  // namespace fullback::host
