#pragma once
// Best-first search over action chains. Nodes live in a pool allocated once (max_nodes + 1)
// and point to their parent; the frontier is a binary heap of node indices ordered by value.
// The result is the best-valued node anywhere in the tree except the root, which is not an
// action (holding is the hold generator's, and only when it is safe); the root only when no
// action was generated.
#include <vector>

#include <fullback/kick_chain/chain_config.h>
#include <fullback/kick_chain/chain_types.h>
#include <fullback/kick_chain/evaluator.h>
#include <fullback/kick_chain/generators.h>
#include <fullback/sdk/world_view.h>

namespace fullback::kick_chain {

struct ChainNode {
  PredictState state;
  ChainAction action;  ///< the action leading here (unused for the root)
  int parent = -1;
  int depth = 0;
  double value = 0;
};

struct SearchStats {
  int nodes_evaluated = 0;  ///< children evaluated (the root not counted)
  int expansions = 0;
  int max_depth_reached = 0;
  bool node_limit_hit = false;
  bool time_limit_hit = false;
  double elapsed_ms = 0;
};

class ChainSearch {
 public:
  explicit ChainSearch(const ChainConfig& cfg);

  /// Searches from root within time_budget_ms of wall clock. Allocates nothing.
  void run(const Scene& sc, const PredictState& root) { run(sc, root, cfg_.time_budget_ms); }
  /// ... within `budget_ms`.
  void run(const Scene& sc, const PredictState& root, double budget_ms);

  /// The clock the time budget is read from, in ms on any fixed origin: `now_ms(context)`.
  /// The steady clock unless a test sets another.
  using ClockFn = double (*)(void* context);
  void set_clock(ClockFn now_ms, void* context) {
    clock_ = now_ms;
    clock_context_ = context;
  }

  int best() const { return best_; }
  double best_value() const { return pool_[static_cast<std::size_t>(best_)].value; }
  double root_value() const { return pool_[0].value; }
  const SearchStats& stats() const { return stats_; }
  int node_count() const { return used_; }
  const ChainNode& node(int i) const { return pool_[static_cast<std::size_t>(i)]; }
  /// Path from the root to node i.
  ChainPath path_to(int i) const;
  /// The first action of the best chain; nullptr when the root is best.
  const ChainAction* first_action() const;
  const ChainConfig& config() const { return cfg_; }

 private:
  ChainConfig cfg_;
  std::vector<ChainNode> pool_;
  std::vector<int> heap_;
  ActionBuffer scratch_;
  int used_ = 0;
  int best_ = 0;
  SearchStats stats_;
  ClockFn clock_ = &steady_clock_ms;
  void* clock_context_ = nullptr;

  static double steady_clock_ms(void*);
};

/// Scene building plus search: what the plugin runs once per kickable cycle.
class ChainPlanner {
 public:
  explicit ChainPlanner(const ChainConfig& cfg) : search_(cfg) {}
  /// False when the world is not usable (nothing searched). `restart_follow_up`: the holder took
  /// our restart last cycle and kicks on (the restart rules still apply).
  bool plan(const WorldView& w, bool restart_follow_up = false) {
    if (!build_scene(w, search_.config(), scene_, root_)) return false;
    scene_.restart = restart_follow_up || (!w.is_play_on() && w.is_our_set_play());
    // In synch mode nobody waits on the clock: the node budget decides, so a busy machine does
    // not make the search (and the team) weaker.
    const ChainConfig& cfg = search_.config();
    search_.run(scene_, root_, w.server_params().synch_mode ? cfg.synch_time_budget_ms : cfg.time_budget_ms);
    return true;
  }
  const ChainSearch& search() const { return search_; }
  ChainSearch& search() { return search_; }
  const Scene& scene() const { return scene_; }
  const PredictState& root() const { return root_; }

 private:
  static bool build_scene(const WorldView& w, const ChainConfig& cfg, Scene& sc, PredictState& root);
  ChainSearch search_;
  Scene scene_;
  PredictState root_;
};

}  // namespace fullback::kick_chain
