// What a player's world model makes of (change_player_type ...) heard from the server: its own
// new type, its teammates' types (on the players it sees), and for opponents only that the
// type changed (unknown, -1). Uses the world tests' see builder.
#include <gtest/gtest.h>

#include <fullback/protocol/decoder.h>
#include <fullback/world/world_model.h>

#include "../world/see_builder.h"

namespace fullback::world {
namespace {

const PlayerInfo* find(const WorldState& s, Side side, int unum) {
  for (int i = 0; i < s.player_count; ++i)
    if (s.players[static_cast<std::size_t>(i)].side == side && s.players[static_cast<std::size_t>(i)].unum == unum)
      return &s.players[static_cast<std::size_t>(i)];
  return nullptr;
}

TEST(WorldPlayerTypes, OwnTeammateAndOpponentChangesFromServerMessages) {
  GameParams params;
  params.type_count = 18;
  for (int i = 0; i < 18; ++i) params.types[static_cast<std::size_t>(i)].id = i;
  WorldModel wm(params);
  wm.set_identity(Side::Left, 10, false, "Us");
  protocol::Decoder d;
  for (const char* m : {"(change_player_type 10 7)", "(change_player_type 5 12)", "(change_player_type 3)"}) {
    ASSERT_EQ(d.decode(m), protocol::MessageType::ChangePlayerType) << m;
    wm.update_change_player_type(d.change_player_type());
  }
  const test::TruePose p{{0.0, 0.0}, 0.0, 0.0};
  wm.update_sense_body(test::make_sense_body(1, p), CommandSet{});
  protocol::SeeMessage see = test::make_see(1, p);
  test::add_player(see, p, {8.0, 1.0}, "Us", 5);
  test::add_player(see, p, {6.0, -3.0}, "Them", 3);
  test::add_player(see, p, {9.0, 4.0}, "Us", 6);
  wm.update_see(see);
  wm.prepare_decision();
  const WorldState& s = wm.state();
  EXPECT_EQ(s.self.type_id, 7);
  EXPECT_EQ(params.type(s.self.type_id).id, 7);
  const PlayerInfo* mate = find(s, Side::Left, 5);
  const PlayerInfo* other = find(s, Side::Left, 6);
  const PlayerInfo* opp = find(s, Side::Right, 3);
  ASSERT_TRUE(mate && other && opp);
  EXPECT_EQ(mate->type_id, 12);
  EXPECT_EQ(other->type_id, 0);   // never changed: still the default type
  EXPECT_EQ(opp->type_id, -1);    // the server does not say which type
  EXPECT_EQ(params.type(opp->type_id).id, 0);  // and lookups fall back to the default type
  // Out-of-range numbers from a bad message change nothing.
  protocol::ChangePlayerTypeMessage bad;
  bad.unum = 12;
  bad.has_type = true;
  bad.type_id = 3;
  wm.update_change_player_type(bad);
  bad.unum = 10;
  bad.type_id = 99;  // kept, but the type lookup stays safe
  wm.update_change_player_type(bad);
  EXPECT_EQ(params.type(wm.state().self.type_id).id, 0);
}

}  // namespace
}  // namespace fullback::world
