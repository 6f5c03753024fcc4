#include <fullback/plugin_host/plugin_decision_maker.h>

#include <chrono>
#include <exception>
#include <sstream>

#include <fullback/sdk/actions.h>

namespace fullback::host {

const Predictor* PlayerPluginContext::predictor(std::string_view name) const {
  auto it = predictors_.find(name);
  return it == predictors_.end() ? nullptr : it->second.get();
}

const WorldState* PlayerPluginContext::world(WorldSource source) const { return source == WorldSource::Fullstate ? fwm_ : wm_; }

void PlayerPluginContext::add_predictor(std::string name, PluginPtr<Predictor> p) {
  predictors_.insert_or_assign(std::move(name), std::move(p));
}

namespace {

template <class I>
PluginPtr<I> make_slot(PluginRegistry& reg, const PluginContext& ctx, const std::string& plugin, const SourcePos& pos,
                       const Params& params) {
  try {
    auto lib = reg.load(I::kKind, plugin);
    return reg.create<I>(lib, ctx, params);
  } catch (const PluginLoadError& e) {
    throw e.with_config_context(pos.str() + ": " + std::string(plugin_kind_name(I::kKind)) + " plugin '" + plugin + "'");
  }
}

// ---- built-in fallbacks: simple, safe decisions that never throw ----
void fallback_move(const WorldView& w, Actions& act) {
  if (!w.ball().pos_valid()) { act.turn(60.0); return; }
  if (w.self_nearest_to_ball()) act.go_to(w.ball().pos, 0.5, 100.0);
  else act.turn_to(w.ball().pos);
}

KickDecision fallback_kick(const WorldView& w) {
  KickDecision d;
  d.category = KickDecision::Category::Clear;
  d.description = KickDescription::Clear;
  d.target = w.their_goal();
  d.first_kick_dir = (d.target - w.ball().pos).dir_deg();
  d.first_kick_speed = w.server_params().ball_speed_max;
  return d;
}

ViewDecision fallback_view(const WorldView& w) {
  ViewDecision d;
  d.width = ViewWidth::Normal;
  if (w.ball().pos_valid()) {
    d.turn_neck = true;
    d.face_dir = (w.ball().pos - w.self().pos).dir_deg();
  }
  return d;
}

bool should_log(std::uint64_t n) { return n <= 3 || n % 100 == 0; }

}  // namespace

PluginDecisionMaker::PluginDecisionMaker(PluginRegistry& registry, const RoleConfig& role, int unum, std::ostream* log)
    : role_name_(role.name), unum_(unum), log_(log), context_(std::make_unique<PlayerPluginContext>(role.name, unum)) {
  for (const auto& pc : role.predictors) {
    auto p = make_slot<Predictor>(registry, *context_, pc.plugin, pc.plugin_pos, pc.params);
    if (pc.world) p->set_world(*pc.world);
    context_->add_predictor(pc.name, std::move(p));
  }
  for (Slot s : {Slot::Move, Slot::Kick, Slot::View}) {
    SlotRuntime& rt = slots_[static_cast<std::size_t>(s)];
    rt.slot = s;
    rt.share = s == Slot::View ? kDefaultViewShare : kDefaultBodyShare;
    const auto& cfg = role.slot(s);
    if (!cfg) continue;
    rt.world = cfg->world;
    rt.world_pos = cfg->world_pos;
    rt.plugin_name = cfg->plugin;
    if (cfg->budget_share > 0) rt.share = cfg->budget_share;
    switch (s) {
      case Slot::Move: move_ = make_slot<MoveBehaviour>(registry, *context_, cfg->plugin, cfg->plugin_pos, cfg->params); break;
      case Slot::Kick: kick_ = make_slot<KickBehaviour>(registry, *context_, cfg->plugin, cfg->plugin_pos, cfg->params); break;
      case Slot::View: view_ = make_slot<ViewBehaviour>(registry, *context_, cfg->plugin, cfg->plugin_pos, cfg->params); break;
    }
  }
}

PluginDecisionMaker::~PluginDecisionMaker() {
  // Behaviours may use predictors from the context: destroy them first, explicitly.
  view_.reset();
  kick_.reset();
  move_.reset();
  context_.reset();
}

void PluginDecisionMaker::report(Slot s, const std::string& what, std::uint64_t count) {
  if (!log_ || !should_log(count)) return;
  // One write, so the lines of a team's players (one shared console) never interleave.
  std::ostringstream line;
  line << "[plugin] player " << unum_ << " role '" << role_name_ << "' " << slot_name(s) << " slot: " << what << " ("
       << count << " so far)\n";
  *log_ << line.str() << std::flush;
}

const WorldState& PluginDecisionMaker::world_for(SlotRuntime& s, const agent::DecisionInput& in) {
  if (s.world != WorldSource::Fullstate) return in.wm;
  if (in.fwm) return *in.fwm;
  SlotStats& st = stats_[static_cast<std::size_t>(s.slot)];
  ++st.fwm_missing;
  report(s.slot,
         "asks for the fullstate world (" + s.world_pos.str() +
             ") but the server sends no fullstate (enable fullstate_l/fullstate_r); deciding on the noisy world",
         st.fwm_missing);
  return in.wm;
}

template <class Call>
bool PluginDecisionMaker::guarded(Slot slot, double budget_ms, Call&& call) {
  using Clock = std::chrono::steady_clock;
  SlotRuntime& rt = slots_[static_cast<std::size_t>(slot)];
  SlotStats& st = stats_[static_cast<std::size_t>(slot)];
  ++st.calls;
  std::string failure;
  const auto t0 = Clock::now();
  try {
    call();
  } catch (const std::exception& e) {
    failure = std::string("plugin '") + rt.plugin_name + "' threw: " + e.what();
  } catch (...) {
    failure = "plugin '" + rt.plugin_name + "' threw a non-standard exception";
  }
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  if (ms > st.max_ms) st.max_ms = ms;
  if (!failure.empty()) {
    ++st.exceptions;
    ++st.fallbacks;
    report(slot, failure + "; using the fallback", st.exceptions);
    return false;
  }
  const double limit = budget_ms * rt.share;
  if (budget_ms > 0 && ms > limit) {
    ++st.overruns;
    ++st.fallbacks;
    report(slot, "plugin '" + rt.plugin_name + "' took " + std::to_string(ms) + " ms, over its " + std::to_string(limit) +
                     " ms share; using the fallback",
           st.overruns);
    return false;
  }
  return true;
}

void PluginDecisionMaker::decide_kick(const agent::DecisionInput& in, CommandSet& out) {
  const WorldView w(world_for(slots_[static_cast<std::size_t>(Slot::Kick)], in));
  CommandSet scratch;
  Actions act(scratch, w);
  KickDecision d;
  bool ok = false;
  if (kick_) ok = guarded(Slot::Kick, in.budget_ms, [&] { d = kick_->decide(w, act); });
  else ++stats_[static_cast<std::size_t>(Slot::Kick)].fallbacks;
  if (ok) {
    apply_kick_decision(d, act);
    if (kick_observer_) kick_observer_->on_kick(in, w.state(), d);
  } else {
    scratch.clear();
    d = fallback_kick(w);
    apply_kick_decision(d, act);
  }
  out = scratch;
  last_kick_ = d;
  last_kick_fallback_ = !ok;
}

void PluginDecisionMaker::decide_move(const agent::DecisionInput& in, CommandSet& out) {
  const WorldView w(world_for(slots_[static_cast<std::size_t>(Slot::Move)], in));
  CommandSet scratch;
  Actions act(scratch, w);
  bool ok = false;
  if (move_) ok = guarded(Slot::Move, in.budget_ms, [&] { move_->decide(w, act); });
  else ++stats_[static_cast<std::size_t>(Slot::Move)].fallbacks;
  if (!ok) {
    scratch.clear();
    fallback_move(w, act);
  }
  out = scratch;
}

void PluginDecisionMaker::decide_view(const agent::DecisionInput& in, bool kicked, CommandSet& out) {
  const WorldView w(world_for(slots_[static_cast<std::size_t>(Slot::View)], in));
  Actions act(out, w);
  ViewDecision d;
  bool ok = false;
  const KickDecision* kick = kicked ? &last_kick_ : nullptr;  // this cycle's, set by decide_kick
  if (view_) ok = guarded(Slot::View, in.budget_ms, [&] { d = view_->decide(w, out, kick); });
  else ++stats_[static_cast<std::size_t>(Slot::View)].fallbacks;
  if (!ok) d = fallback_view(w);
  apply_view_decision(d, act);
}

void PluginDecisionMaker::decide(const agent::DecisionInput& in, CommandSet& out) {
  if (!in.wm.valid) return;  // nothing sensible to decide on yet
  // Behaviours reach this cycle's worlds through the context (for predictors of another world).
  struct Worlds {
    PlayerPluginContext& ctx;
    ~Worlds() { ctx.set_worlds(nullptr, nullptr); }
  } const worlds{*context_};
  context_->set_worlds(&in.wm, in.fwm);

  // Body: the kick slot when the ball is kickable (on the kick slot's world), else the move slot.
  const SlotRuntime& kick_rt = slots_[static_cast<std::size_t>(Slot::Kick)];
  const WorldState* kick_world_peek = (kick_rt.world == WorldSource::Fullstate && in.fwm) ? in.fwm : &in.wm;
  const bool kicked = kick_world_peek->self.kickable;
  if (kicked) decide_kick(in, out);
  else decide_move(in, out);
  // View: every cycle, after the body decision.
  decide_view(in, kicked, out);
}

}  // namespace fullback::host
