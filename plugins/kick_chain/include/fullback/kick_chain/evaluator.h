#pragma once
// The evaluator: a pure function of a predicted state and the path of actions that led to it.
#include <array>

#include <fullback/kick_chain/chain_config.h>
#include <fullback/kick_chain/chain_types.h>

namespace fullback::kick_chain {

inline constexpr int kMaxDepth = 6;

/// The actions from the root to a node, first action first.
struct ChainPath {
  std::array<const ChainAction*, kMaxDepth> actions{};
  int length = 0;
  const ChainAction* last() const { return length > 0 ? actions[static_cast<std::size_t>(length - 1)] : nullptr; }
};

/// Value of reaching `s` by `path` (higher is better). Reads only its arguments.
double evaluate(const Scene& sc, const ChainConfig& cfg, const PredictState& s, const ChainPath& path);

}  // namespace fullback::kick_chain
