#pragma once
// Applies hear messages to a WorldState: referee play modes, goals (score) and cards, and the
// list of messages heard this cycle. Shared by the noisy and the fullstate world model.
#include <array>

#include <fullback/protocol/messages.h>
#include <fullback/sdk/world_state.h>

namespace fullback::world {

struct CardBook {
  std::array<Card, 12> ours{};
  std::array<Card, 12> theirs{};
};

/// Updates play mode, score, cards and ws.heard from one hear message. `our_side` must be
/// Left or Right.
void apply_hear(WorldState& ws, CardBook& cards, const protocol::HearMessage& hear, Side our_side);

}  // namespace fullback::world
