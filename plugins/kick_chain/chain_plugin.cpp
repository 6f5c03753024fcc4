// kick plugin "chain" (fullback-kick-chain.so): best-first search over action chains of the
// ball holder (pass / dribble / hold / shoot, depth >= 2 on a predicted state with advancing
// opponents), then the chain's first action through the SDK skills. See docs/kick_chain.md.
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include <fullback/kick_chain/chain_config.h>
#include <fullback/kick_chain/chain_search.h>
#include <fullback/kick_chain/execute.h>
#include <fullback/kick_chain/generators.h>
#include <fullback/sdk/plugin.h>

namespace {

using namespace fullback;

class ChainKick final : public KickBehaviour {
 public:
  static constexpr const auto& kParams = kick_chain::kChainParamSpecs;

  ChainKick(const PluginContext&, const Params& p) : planner_(kick_chain::ChainConfig::from_params(p)) {}

  KickDecision decide(const WorldView& w, Actions& act) override {
    // The taker of our restart touching the ball again after a dash, before another player
    // has, is a free_kick_fault: while he still has it, he plays it on as a restart (a pass or
    // a shot, no dribble, no hold). The bar ends when someone else is at the ball, the ball has
    // been away from him for a while, play stops, or after kTakerMemory cycles.
    const bool restart_now = !w.is_play_on() && w.is_our_set_play();
    if (restart_now) {
      taker_since_ = w.time();
    } else if (taker_since_ >= 0 && (!w.is_play_on() || w.time() < last_time_ || w.time() - last_time_ > kTakerGap ||
                                     w.time() - taker_since_ > kTakerMemory || someone_else_at_ball(w))) {
      taker_since_ = -1;
    }
    const bool follow_up = !restart_now && taker_since_ >= 0;
    last_time_ = w.time();
    if (!planner_.plan(w, follow_up)) {
      underway_ = Underway{};
      return kick_chain::execute(planner_.scene(), planner_.search().config(), nullptr, w, act);
    }
    const auto& search = planner_.search();
    const kick_chain::ChainAction* first = search.first_action();
    kick_chain::ExecuteHints hints;
    hints.root = &planner_.root();
    hints.carry_len = kick_chain::carry_length(search.path_to(search.best()), planner_.root().ball);
    // The same kick as last cycle, whose plan needed more kicks: one kick fewer now, so that
    // parking the ball for a faster kick does not repeat forever.
    if (first && underway_.kicks > 1 && w.time() == underway_.time + 1 && first->kind == underway_.kind &&
        planner_.scene().mate_unum[static_cast<std::size_t>(first->to)] == underway_.to_unum &&
        first->target.dist(underway_.target) < 1.5)
      hints.max_kicks = underway_.kicks - 1;
    int kicks = 0;
    KickDecision d = kick_chain::execute(planner_.scene(), search.config(), first, w, act, hints, &kicks);
    underway_ = Underway{};
    if (first && kicks > 0) {
      underway_.time = w.time();
      underway_.kicks = kicks;
      underway_.kind = first->kind;
      underway_.to_unum = planner_.scene().mate_unum[static_cast<std::size_t>(first->to)];
      underway_.target = first->target;
    }
    if (trace_) trace(w, d);
    return d;
  }

 private:
  // One line per decision on stderr (FULLBACK_CHAIN_TRACE set): the label, the chosen chain, the
  // best direct shot's success and the opponents as the scene has them (x, y, cycles since seen), for reading a match's kicks next to its .rcg. Built first and
  // written at once: the eleven players of a team often share one log, and a line written in
  // pieces would interleave with theirs.
  void trace(const WorldView& w, const KickDecision& d) const {
    const auto& s = planner_.search();
    const auto p = s.path_to(s.best());
    const auto shot = kick_chain::best_shot(planner_.scene(), s.config(), planner_.root(), true);
    char line[1024];
    constexpr int kRoom = static_cast<int>(sizeof line) - 1;  // the newline's place
    int n = std::snprintf(line, kRoom, "CHAIN t=%d u=%d ball=%.1f,%.1f cat=%d desc=%s tgt=%.1f,%.1f spd=%.2f val=%.1f len=%d shot=%.2f nodes=%d%s path=",
                          w.time(), w.self().unum, w.ball().pos.x, w.ball().pos.y, static_cast<int>(d.category),
                          kick_description_name(d.description).data(), d.target.x, d.target.y, d.first_kick_speed,
                          s.best_value(), p.length, shot.success, s.stats().nodes_evaluated,
                          s.stats().time_limit_hit ? "(time)" : "");
    for (int i = 0; i < p.length && n >= 0 && n < kRoom; ++i) {
      const auto& a = *p.actions[static_cast<std::size_t>(i)];
      n += std::snprintf(line + n, static_cast<std::size_t>(kRoom - n), "%s%s(%.2f)", i ? "|" : "",
                         kick_chain::action_kind_name(a.kind), a.success);
    }
    // What the holder believed of the opponents: position and cycles since seen.
    const auto& sc = planner_.scene();
    const auto& root = planner_.root();
    for (int i = 0; i < sc.opp_count && n >= 0 && n < kRoom; ++i)
      n += std::snprintf(line + n, static_cast<std::size_t>(kRoom - n), "%s%.1f,%.1f,%d", i ? ";" : " opps=",
                         root.opps[static_cast<std::size_t>(i)].x, root.opps[static_cast<std::size_t>(i)].y,
                         sc.opp_pos_count[static_cast<std::size_t>(i)]);
    if (n < 0) return;
    n = std::min(n, kRoom - 1);  // snprintf counts what did not fit
    line[n++] = '\n';
    std::fwrite(line, 1, static_cast<std::size_t>(n), stderr);
  }

  // The pass or shot kicked last cycle and the kicks its plan still needed then.
  struct Underway {
    int time = -10;
    int kicks = 0;
    kick_chain::ActionKind kind = kick_chain::ActionKind::Hold;
    int to_unum = 0;
    Vec2 target;
  };

  // Another player within reach of the ball (a little more than kickable: a touch may fall
  // between two sights).
  static bool someone_else_at_ball(const WorldView& w) {
    for (const PlayerInfo& p : PlayerRange(w.state(), PlayerRange::Filter::All))
      if (p.pos_count <= 1 && w.at_ball(p, 0.3)) return true;
    return false;
  }

  static constexpr int kTakerGap = 5;       // cycles without the ball that end the bar
  static constexpr int kTakerMemory = 50;

  kick_chain::ChainPlanner planner_;
  Underway underway_;
  int last_time_ = -10;        // cycle of the last decision
  int taker_since_ = -1;       // cycle of our restart kick while self is barred from the ball (-1: not)
  bool trace_ = std::getenv("FULLBACK_CHAIN_TRACE") != nullptr;  // read once, at creation
};

}  // namespace

FULLBACK_PLUGIN(kick, "chain", ChainKick)
