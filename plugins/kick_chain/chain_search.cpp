#include <fullback/kick_chain/chain_search.h>

#include <algorithm>
#include <chrono>

#include <fullback/kick_chain/scene.h>

namespace fullback::kick_chain {

bool ChainPlanner::build_scene(const WorldView& w, const ChainConfig& cfg, Scene& sc, PredictState& root) {
  return kick_chain::build_scene(w, cfg, sc, root);
}

ChainSearch::ChainSearch(const ChainConfig& cfg) : cfg_(cfg) {
  cfg_.max_depth = std::clamp(cfg_.max_depth, 1, kMaxDepth);
  pool_.resize(static_cast<std::size_t>(cfg_.max_nodes) + 1);
  heap_.reserve(static_cast<std::size_t>(cfg_.max_nodes) + 1);
}

ChainPath ChainSearch::path_to(int i) const {
  ChainPath p;
  const int depth = pool_[static_cast<std::size_t>(i)].depth;
  p.length = depth;
  for (int k = depth - 1; k >= 0; --k) {
    p.actions[static_cast<std::size_t>(k)] = &pool_[static_cast<std::size_t>(i)].action;
    i = pool_[static_cast<std::size_t>(i)].parent;
  }
  return p;
}

const ChainAction* ChainSearch::first_action() const {
  if (best_ == 0) return nullptr;
  int i = best_;
  while (pool_[static_cast<std::size_t>(i)].depth > 1) i = pool_[static_cast<std::size_t>(i)].parent;
  return &pool_[static_cast<std::size_t>(i)].action;
}

double ChainSearch::steady_clock_ms(void*) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void ChainSearch::run(const Scene& sc, const PredictState& root, double budget_ms) {
  const double start = clock_(clock_context_);
  const double deadline = start + budget_ms;
  stats_ = SearchStats{};
  heap_.clear();
  const auto by_value = [this](int a, int b) {
    const double va = pool_[static_cast<std::size_t>(a)].value, vb = pool_[static_cast<std::size_t>(b)].value;
    return va < vb || (va == vb && a > b);
  };

  ChainNode& r = pool_[0];
  r.state = root;
  r.action = ChainAction{};
  r.parent = -1;
  r.depth = 0;
  r.value = evaluate(sc, cfg_, root, ChainPath{});
  used_ = 1;
  best_ = 0;
  heap_.push_back(0);

  const int capacity = static_cast<int>(pool_.size());
  bool stop = false;
  while (!heap_.empty() && !stop) {
    std::pop_heap(heap_.begin(), heap_.end(), by_value);
    const int parent = heap_.back();
    heap_.pop_back();
    const ChainNode& pn = pool_[static_cast<std::size_t>(parent)];
    if (pn.depth >= cfg_.max_depth || pn.action.final) continue;
    if (clock_(clock_context_) >= deadline) {
      stats_.time_limit_hit = true;
      break;
    }
    ++stats_.expansions;
    scratch_.clear();
    generate_all(sc, cfg_, pn.state, pn.depth + 1, scratch_);
    ChainPath path = path_to(parent);
    for (int k = 0; k < scratch_.size(); ++k) {
      if (used_ >= capacity) {
        stats_.node_limit_hit = true;
        stop = true;
        break;
      }
      if ((k & 7) == 7 && clock_(clock_context_) >= deadline) {
        stats_.time_limit_hit = true;
        stop = true;
        break;
      }
      const int ci = used_++;
      ChainNode& c = pool_[static_cast<std::size_t>(ci)];
      const ChainNode& p = pool_[static_cast<std::size_t>(parent)];  // pool never reallocates
      c.action = scratch_[k];
      apply_action(sc, cfg_, p.state, c.action, c.state);
      c.parent = parent;
      c.depth = p.depth + 1;
      path.actions[static_cast<std::size_t>(c.depth - 1)] = &c.action;
      path.length = c.depth;
      c.value = evaluate(sc, cfg_, c.state, path);
      ++stats_.nodes_evaluated;
      stats_.max_depth_reached = std::max(stats_.max_depth_reached, c.depth);
      // The root (doing nothing) is not an action: any generated action beats it, so a pressed
      // holder plays its best option instead of standing still (hold is the hold generator's).
      if (best_ == 0 || c.value > pool_[static_cast<std::size_t>(best_)].value) best_ = ci;
      if (c.depth < cfg_.max_depth && !c.action.final) {
        heap_.push_back(ci);
        std::push_heap(heap_.begin(), heap_.end(), by_value);
      }
    }
  }
  stats_.elapsed_ms = clock_(clock_context_) - start;
}

}  // namespace fullback::kick_chain
