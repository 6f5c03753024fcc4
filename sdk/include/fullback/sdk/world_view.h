#pragma once
// Read-only view a behaviour decides on. It does not own the WorldState; the runtime builds one
// per cycle over the noisy (WM) or the fullstate (FWM) model, and `source()` says which.
#include <cstddef>
#include <iterator>

#include <fullback/sdk/export.h>
#include <fullback/sdk/geom/vector2.h>
#include <fullback/sdk/world_state.h>

namespace fullback {

/// Players of one side (or all others) of a WorldState, iterated without copying.
class PlayerRange {
 public:
  enum class Filter : std::uint8_t { Teammates, Opponents, Unknown, All };

  class iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = PlayerInfo;
    using difference_type = std::ptrdiff_t;
    using pointer = const PlayerInfo*;
    using reference = const PlayerInfo&;

    iterator() = default;
    iterator(const PlayerRange* r, int i) : range_(r), i_(i) { skip(); }
    reference operator*() const { return range_->state_->players[static_cast<std::size_t>(i_)]; }
    pointer operator->() const { return &**this; }
    iterator& operator++() { ++i_; skip(); return *this; }
    iterator operator++(int) { iterator t = *this; ++*this; return t; }
    bool operator==(const iterator& o) const { return i_ == o.i_; }

   private:
    void skip() { while (i_ < range_->end_index() && !range_->accepts(range_->state_->players[static_cast<std::size_t>(i_)])) ++i_; }
    const PlayerRange* range_ = nullptr;
    int i_ = 0;
  };

  PlayerRange(const WorldState& s, Filter f) : state_(&s), filter_(f) {}
  iterator begin() const { return {this, 0}; }
  iterator end() const { return {this, end_index()}; }
  int size() const { int n = 0; for (auto it = begin(); it != end(); ++it) ++n; return n; }
  bool empty() const { return begin() == end(); }

 private:
  int end_index() const { return state_->player_count < kMaxPlayers ? state_->player_count : kMaxPlayers; }
  bool accepts(const PlayerInfo& p) const {
    switch (filter_) {
      case Filter::Teammates: return p.side != Side::Neutral && p.side == state_->self.side;
      case Filter::Opponents: return p.side != Side::Neutral && p.side != state_->self.side;
      case Filter::Unknown: return p.side == Side::Neutral;
      case Filter::All: return true;
    }
    return false;
  }
  const WorldState* state_;
  Filter filter_;
};

class FULLBACK_SDK_API WorldView {
 public:
  /// The state must outlive the view (the runtime keeps both for one cycle).
  explicit WorldView(const WorldState& s) : s_(&s) {}

  const WorldState& state() const { return *s_; }
  WorldSource source() const { return s_->source; }
  bool is_fullstate() const { return s_->source == WorldSource::Fullstate; }
  bool valid() const { return s_->valid; }
  int time() const { return s_->time; }

  const SelfInfo& self() const { return s_->self; }
  const BallInfo& ball() const { return s_->ball; }
  Side our_side() const { return s_->self.side; }
  bool kickable() const { return s_->self.kickable; }

  PlayerRange teammates() const { return {*s_, PlayerRange::Filter::Teammates}; }
  PlayerRange opponents() const { return {*s_, PlayerRange::Filter::Opponents}; }
  PlayerRange unknown_players() const { return {*s_, PlayerRange::Filter::Unknown}; }
  int teammate_count() const { return teammates().size(); }  ///< self not included
  int opponent_count() const { return opponents().size(); }

  /// Teammate / opponent with that shirt number, or nullptr when not known.
  const PlayerInfo* teammate(int unum) const;
  const PlayerInfo* opponent(int unum) const;
  const PlayerInfo* their_goalie() const;

  /// Nearest known teammate (self excluded) / opponent to a point; nullptr when none is known.
  const PlayerInfo* nearest_teammate_to(Vec2 p, double* dist = nullptr) const;
  const PlayerInfo* nearest_opponent_to(Vec2 p, double* dist = nullptr) const;
  /// True when no known teammate is closer to the ball than self (ties go to self).
  bool self_nearest_to_ball() const;
  /// `p` stands within his kickable area of the ball, + `slack` m (a touch may fall between
  /// two sights).
  bool at_ball(const PlayerInfo& p, double slack = 0.0) const;

  PlayMode play_mode() const { return s_->play_mode; }
  bool is_play_on() const { return s_->play_mode == PlayMode::PlayOn; }
  bool is_before_kick_off() const { return s_->play_mode == PlayMode::BeforeKickOff; }
  bool is_our_kick_off() const;
  bool is_their_kick_off() const;
  /// A stopped-ball restart (kick-off, kick-in, free kick, corner, goal kick, ...) for us / them.
  bool is_our_set_play() const;
  bool is_their_set_play() const;
  bool is_penalty_mode() const;

  Vec2 their_goal() const { return {52.5, 0.0}; }
  Vec2 our_goal() const { return {-52.5, 0.0}; }

  /// Game rules; the server defaults when the state carries none.
  const GameParams& game_params() const;
  const ServerParams& server_params() const { return game_params().server; }
  const PlayerParams& player_params() const { return game_params().player; }
  const PlayerType& player_type(int id) const { return game_params().type(id); }
  const PlayerType& self_type() const { return player_type(s_->self.type_id); }

 private:
  const WorldState* s_;
};

}  // namespace fullback
