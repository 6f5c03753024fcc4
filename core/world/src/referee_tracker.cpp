#include <fullback/world/referee_tracker.h>

#include <charconv>

namespace fullback::world {
namespace {

bool starts_with(std::string_view s, std::string_view p) { return s.size() >= p.size() && s.substr(0, p.size()) == p; }

int parse_int(std::string_view s) {
  int v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc{} ? v : -1;
}

HeardMessage::From map_sender(protocol::HearMessage::Sender s, Side our_side) {
  using S = protocol::HearMessage::Sender;
  switch (s) {
    case S::Referee: return HeardMessage::From::Referee;
    case S::Self: return HeardMessage::From::Self;
    case S::Teammate: return HeardMessage::From::Teammate;
    case S::Opponent: return HeardMessage::From::Opponent;
    case S::Coach: return HeardMessage::From::Coach;
    case S::OnlineCoachLeft:
      return our_side == Side::Left ? HeardMessage::From::OnlineCoachOurs : HeardMessage::From::OnlineCoachTheirs;
    case S::OnlineCoachRight:
      return our_side == Side::Right ? HeardMessage::From::OnlineCoachOurs : HeardMessage::From::OnlineCoachTheirs;
    case S::Unknown: break;
  }
  return HeardMessage::From::Referee;
}

}  // namespace

void apply_hear(WorldState& ws, CardBook& cards, const protocol::HearMessage& hear, Side our_side) {
  using S = protocol::HearMessage::Sender;
  if (hear.sender == S::Unknown) return;
  if (ws.heard_count < kMaxHeard) {
    HeardMessage& h = ws.heard[static_cast<std::size_t>(ws.heard_count++)];
    h.from = map_sender(hear.sender, our_side);
    h.time = hear.time;
    h.unum = hear.unum;
    h.dir = hear.has_dir ? hear.dir : 0.0;
    h.text.assign(hear.text);
  }
  if (hear.sender != S::Referee) return;
  const std::string_view t = hear.text;
  if (hear.has_play_mode) {
    ws.play_mode = hear.play_mode;
    ws.last_referee_mode = hear.play_mode;
  }
  // goal_l_<N> / goal_r_<N>: N is that team's new score.
  if (starts_with(t, "goal_l_") || starts_with(t, "goal_r_")) {
    const Side scorer = t[5] == 'l' ? Side::Left : Side::Right;
    const int n = parse_int(t.substr(7));
    if (n >= 0) {
      if (scorer == our_side) ws.our_score = n;
      else ws.their_score = n;
    }
    ws.play_mode = scorer == Side::Left ? PlayMode::Goal_l : PlayMode::Goal_r;
    return;
  }
  const bool yellow = starts_with(t, "yellow_card_");
  const bool red = starts_with(t, "red_card_");
  if (yellow || red) {
    const std::string_view rest = t.substr(yellow ? 12 : 9);  // "l_5"
    if (rest.size() >= 3) {
      const Side s = rest[0] == 'l' ? Side::Left : Side::Right;
      const int unum = parse_int(rest.substr(2));
      if (unum >= 1 && unum <= 11) {
        auto& book = s == our_side ? cards.ours : cards.theirs;
        book[static_cast<std::size_t>(unum)] = red ? Card::Red : Card::Yellow;
      }
    }
  }
}

}  // namespace fullback::world
