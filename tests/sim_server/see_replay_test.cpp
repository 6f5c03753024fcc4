// Rebuilds the match state from recorded fullstate messages and compares our see message of
// the same cycle with the real server's (match/synch_fullstate_l10.txt, left player 10).
#include <gtest/gtest.h>

#include <charconv>

#include <fullback/sim/server/init_parser.h>
#include <fullback/sim/server/sensors.h>

#include "fixture_util.h"

namespace fullback::sim::server {
namespace {

double num(std::string_view w) {
  double v = 0;
  std::from_chars(w.data(), w.data() + w.size(), v);
  return v;
}

/// Parses a v18/v19 fullstate into a MatchState; returns the receiver's index (l10 here).
bool state_from_fullstate(const std::string& msg, MatchState& st, ViewWidth& width) {
  std::vector<std::string_view> t(4096);
  std::size_t n = 0;
  if (!tokenize_sexp(msg, t.data(), t.size(), n)) return false;
  st = MatchState{};
  st.time = static_cast<int>(num(t[2]));
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (t[i] == "vmode") width = parse_view_width(t[i + 2]).value_or(ViewWidth::Normal);
    if (t[i] == "pmode") st.play_mode = parse_play_mode(t[i + 1]).value_or(PlayMode::PlayOn);
    if (t[i] == "score" && t[i + 1] != "(") st.score = {static_cast<int>(num(t[i + 1])), static_cast<int>(num(t[i + 2]))};
    if (t[i] == "(" && t[i + 1] == "(" && t[i + 2] == "b" && t[i + 3] == ")") {
      st.ball.pos = {num(t[i + 4]), num(t[i + 5])};
      st.ball.vel = {num(t[i + 6]), num(t[i + 7])};
    }
    if (t[i] == "(" && t[i + 1] == "(" && t[i + 2] == "p") {
      const Side side = t[i + 3] == "l" ? Side::Left : Side::Right;
      const int unum = static_cast<int>(num(t[i + 4]));
      std::size_t k = i + 5;
      Player& p = st.player(side, unum);
      p.side = side;
      p.unum = unum;
      p.enabled = true;
      if (t[k] == "g") { p.goalie = true; ++k; }
      p.type = static_cast<int>(num(t[k++]));
      ++k;  // ")"
      p.pos = {num(t[k]), num(t[k + 1])};
      p.vel = {num(t[k + 2]), num(t[k + 3])};
      p.body = num(t[k + 4]);
      p.neck = num(t[k + 5]);
      k += 6;
      if (t[k] != "(") {  // pointing: dist, dir (radians, relative to the head)
        const double d = num(t[k]), a = num(t[k + 1]) * 180.0 / M_PI + p.body + p.neck;
        p.arm_timer = 0;
        p.arm_target = p.pos + Vec2::polar(d, a);
        k += 2;
      }
      // (focus_point d dir) (stamina ...) flags
      p.focus_dist = num(t[k + 2]);
      p.focus_dir = num(t[k + 3]);
      std::size_t j = k + 5;  // "(" "stamina" S E R C ")"
      p.stamina = num(t[j + 2]);
      p.effort = num(t[j + 3]);
      p.recovery = num(t[j + 4]);
      p.capacity = num(t[j + 5]);
      for (j += 7; j < n && t[j] != ")"; ++j) {
        if (t[j] == "t") p.tackle_cycles = 1;
        if (t[j] == "k") p.kick_cycles = 1;
        if (t[j] == "f") p.foul_cycles = 1;
        if (t[j] == "y") p.card = Card::Yellow;
        if (t[j] == "r") p.card = Card::Red;
      }
    }
  }
  return true;
}

/// The receiver's counters from "(count k d t c m tn cv s cf)".
void counts_from_fullstate(const std::string& msg, CommandCounters& c) {
  const auto b = msg.find("(count ");
  std::vector<double> v;
  const char* p = msg.c_str() + b + 7;
  for (int i = 0; i < 9; ++i) {
    char* end = nullptr;
    v.push_back(std::strtod(p, &end));
    p = end;
  }
  c.kick = int(v[0]); c.dash = int(v[1]); c.turn = int(v[2]); c.catch_ = int(v[3]); c.move = int(v[4]);
  c.turn_neck = int(v[5]); c.change_view = int(v[6]); c.say = int(v[7]); c.change_focus = int(v[8]);
}

std::vector<std::string> words(const std::string& item) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : item) {
    if (c == ' ' || c == '(' || c == ')') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

std::string object_name(const std::string& item) { return item.substr(0, item.find(')') + 1); }

TEST(SeeReplay, OursMatchesTheRealServerForRecordedStates) {
  const auto lines = testing::read_transcript("match_fullstate_see_pairs.txt");
  ASSERT_GE(lines.size(), 80u);
  GameParams gp;
  gp.type_count = 18;
  std::size_t messages = 0, objects = 0, same_name_dist_dir = 0, player_fields = 0, same_player_fields = 0;
  std::size_t changes = 0, same_changes = 0;
  std::mt19937 rng(5);
  for (std::size_t i = 0; i + 1 < lines.size(); i += 2) {
    ASSERT_EQ(lines[i].text.rfind("(fullstate", 0), 0u);
    MatchState st;
    ViewWidth width = ViewWidth::Normal;
    ASSERT_TRUE(state_from_fullstate(lines[i].text, st, width));
    const int self = player_index(Side::Left, 10);
    st.players[self].view_width = width;
    SensorExtras ex;
    ex.version = 18;
    TextBuffer out;
    write_see(out, st, gp, self, ex, TeamNames{"HeliosL", "HeliosR"}, rng);
    const auto ours = testing::top_level_items(out.view());
    const auto theirs = testing::top_level_items(lines[i + 1].text);
    ++messages;
    // The same objects in the same order. A player's name can differ where the number was
    // hidden at random (20-40 m), so compare the kind of object and the name of landmarks.
    ASSERT_EQ(ours.size(), theirs.size()) << out.view() << "\n" << lines[i + 1].text;
    for (std::size_t k = 0; k < ours.size(); ++k) {
      const auto a = words(ours[k]), b = words(theirs[k]);
      ++objects;
      const bool player = a[0] == "p";
      if (!player) { EXPECT_EQ(object_name(ours[k]), object_name(theirs[k])); }
      // Numbers after the name: dist, dir, [distchg dirchg [body head]] ...
      const std::size_t na = object_name(ours[k]).size(), nb = object_name(theirs[k]).size();
      const auto va = words(ours[k].substr(na)), vb = words(theirs[k].substr(nb));
      ASSERT_GE(va.size(), 2u);
      ASSERT_GE(vb.size(), 2u);
      if (std::abs(num(va[0]) - num(vb[0])) < 1e-9 && va[1] == vb[1]) {
        ++same_name_dist_dir;
      } else {
        ADD_FAILURE() << ours[k] << " vs " << theirs[k];
      }
      if (va.size() >= 4 && vb.size() >= 4 && words(ours[k])[0] != "l") {
        ++changes;
        if (va[2] == vb[2] && va[3] == vb[3]) {
          ++same_changes;
        } else {
          ADD_FAILURE() << ours[k] << " vs " << theirs[k];
        }
      }
      if (player && object_name(ours[k]) == object_name(theirs[k]) && va.size() >= 6 && vb.size() >= 6) {
        ++player_fields;
        if (va[4] == vb[4] && va[5] == vb[5] && va.size() == vb.size()) {
          ++same_player_fields;
        } else {
          ADD_FAILURE() << ours[k] << " vs " << theirs[k];
        }
      }
    }
  }
  EXPECT_GE(messages, 40u);
  EXPECT_GT(objects, 1500u);
  EXPECT_GT(player_fields, 50u);
  EXPECT_GT(changes, 100u);
  // Allow the rare ln-rounding boundary that the 6-digit fullstate cannot resolve.
  EXPECT_GE(same_name_dist_dir * 1000, objects * 998);
  EXPECT_EQ(same_player_fields, player_fields);
  EXPECT_GE(same_changes * 100, changes * 99);
}

TEST(FullstateReplay, ReprintingARecordedStateGivesTheSameText) {
  const auto lines = testing::read_transcript("match_sense_body_fullstate_pairs.txt");
  ASSERT_GE(lines.size(), 100u);
  GameParams gp;
  gp.type_count = 18;
  int compared = 0;
  for (const auto& l : lines) {
    if (l.text.rfind("(fullstate", 0) != 0) continue;
    if (l.text.find("(arm (movable 0) (expires 0) (target 0 0)") == std::string::npos) continue;
    MatchState st;
    ViewWidth width = ViewWidth::Normal;
    ASSERT_TRUE(state_from_fullstate(l.text, st, width));
    bool pointing = false;
    for (const auto& p : st.players) pointing = pointing || (p.enabled && p.arm_timer == 0);
    if (pointing) continue;
    const int self = player_index(Side::Left, 10);
    st.players[self].view_width = width;
    counts_from_fullstate(l.text, st.players[self].counts);
    // The arm count is not part of fullstate's (count ...); take it from the message.
    const auto ac = l.text.find("(target 0 0) (count ");
    st.players[self].counts.point_to = std::atoi(l.text.c_str() + ac + 20);
    TextBuffer out;
    write_fullstate(out, st, gp, self);
    EXPECT_EQ(std::string(out.view()), l.text);
    ++compared;
  }
  EXPECT_GE(compared, 40);
}

TEST(SenseBodyReplay, SameValuesAsTheRealServer) {
  const auto lines = testing::read_transcript("match_sense_body_fullstate_pairs.txt");
  GameParams gp;
  gp.type_count = 18;
  int compared = 0, exact = 0;
  for (std::size_t i = 0; i + 1 < lines.size(); i += 2) {
    const std::string& sb = lines[i].text;
    const std::string& fs = lines[i + 1].text;
    ASSERT_EQ(sb.rfind("(sense_body", 0), 0u);
    MatchState st;
    ViewWidth width = ViewWidth::Normal;
    ASSERT_TRUE(state_from_fullstate(fs, st, width));
    const int self = player_index(Side::Left, 10);
    Player& p = st.players[self];
    p.view_width = width;
    counts_from_fullstate(fs, p.counts);
    // What fullstate does not carry is taken from the recorded sense_body itself.
    p.counts.point_to = std::atoi(sb.c_str() + sb.find(") (count ") + 9);
    p.tackle_cycles = std::atoi(sb.c_str() + sb.find("(tackle (expires ") + 17);
    p.counts.tackle = std::atoi(sb.c_str() + sb.find(") (count ", sb.find("(tackle (expires ")) + 9);
    p.collided_ball = sb.find("(collision (ball)") != std::string::npos;
    p.collided_player = sb.find("(player)") != std::string::npos;
    p.foul_cycles = std::atoi(sb.c_str() + sb.find("(charged ") + 9);
    SensorExtras ex;
    const auto ft = sb.find("(focus (target ");
    if (sb.compare(ft + 15, 4, "none") != 0) {
      ex.attention_side = sb[ft + 15] == 'l' ? Side::Left : Side::Right;
      ex.attention_unum = std::atoi(sb.c_str() + ft + 17);
    }
    ex.attention_count = std::atoi(sb.c_str() + sb.find(") (count ", ft) + 9);
    TextBuffer out;
    write_sense_body(out, st, gp, self, ex);
    const auto a = words(std::string(out.view())), b = words(sb);
    ASSERT_EQ(a.size(), b.size()) << out.view() << "\n" << sb;
    bool same = true;
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (a[k] == b[k]) continue;
      same = false;
      // Directions at whole degrees may truncate to the neighbouring integer (docs/protocol.md 6.2).
      const bool angle = k > 0 && (b[k - 1] == "head_angle" || (k > 1 && b[k - 2] == "speed"));
      EXPECT_TRUE(angle && std::abs(num(a[k]) - num(b[k])) <= 1.0) << b[k - 1] << ": " << a[k] << " vs " << b[k]
                                                                    << "\n" << out.view() << "\n" << sb;
    }
    ++compared;
    exact += same ? 1 : 0;
  }
  EXPECT_GE(compared, 50);
  EXPECT_GE(exact * 10, compared * 5);  // most are exact; the rest differ by 1 degree at integers
}

}  // namespace
}  // namespace fullback::sim::server
