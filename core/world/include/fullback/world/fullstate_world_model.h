#pragma once
// The fullstate world model (FWM): the exact state from (fullstate ...), converted into the
// own-team frame (fullstate coordinates are global and unmirrored; its score is own-first).
// Fills the same WorldState as the noisy model, with source == WorldSource::Fullstate.
#include <string_view>

#include <fullback/protocol/messages.h>
#include <fullback/sdk/world_state.h>
#include <fullback/world/referee_tracker.h>

namespace fullback::world {

class FullstateWorldModel {
 public:
  explicit FullstateWorldModel(const GameParams& params);
  void set_identity(Side side, int unum, bool goalie, std::string_view our_team_name);
  void update_fullstate(const protocol::FullstateMessage& fs);
  void update_hear(const protocol::HearMessage& hear);
  void prepare_decision();
  bool has_data() const { return has_data_; }   ///< true once a fullstate arrived
  const WorldState& state() const { return state_; }

 private:
  const GameParams* params_;
  WorldState state_;
  CardBook cards_;
  bool has_data_ = false;
  int last_time_ = -1;
  bool decision_done_ = false;
};

}  // namespace fullback::world
