// Decoded values checked field by field against messages copied from the recorded traffic
// (tests/data/protocol) and the examples of docs/protocol.md.
#include <gtest/gtest.h>

#include <string>

#include <fullback/protocol/decoder.h>

#include "transcript.h"

namespace fullback::protocol {
namespace {

TEST(DecodeSee, RecordedPlayerSee) {
  // match_synch_fullstate_l10.txt, second see of cycle 0.
  const std::string msg =
      R"((see 0 ((f c) 47.5 51) ((f c t) 30.3 6) ((f c b) 76.7 67) ((f r t) 82.3 2) ((g r) 90 24) )"
      R"(((f t 0) 30 -4 0 0) ((f t l 10) 20.1 -6 0 0) ((F) 2 -90) ((f b l 20) 76.7 83) ((f l b 30) 99.1 70) )"
      R"(((b) 49.4 51) ((p "HeliosL" 2) 33.1 81 0 0 -2 -2) ((p "HeliosL") 40.4 83) ((P) 3 180) )"
      R"(((p "HeliosR" 1 goalie) 33.1 0 0 0 0 0) ((l r) 67.4 90)))";
  Decoder d;
  ASSERT_EQ(d.decode(msg), MessageType::See) << d.last_error();
  const SeeMessage& s = d.see();
  EXPECT_EQ(s.time, 0);
  ASSERT_EQ(s.landmark_count, 10);
  EXPECT_EQ(s.landmarks[0].id, 0);
  EXPECT_DOUBLE_EQ(s.landmarks[0].dist, 47.5);
  EXPECT_DOUBLE_EQ(s.landmarks[0].dir, 51);
  EXPECT_FALSE(s.landmarks[0].has_change);
  EXPECT_EQ(s.landmarks[1].id, 1);
  EXPECT_EQ(s.landmarks[2].id, 2);
  EXPECT_EQ(s.landmarks[3].id, 3);
  EXPECT_EQ(s.landmarks[4].id, 8);
  EXPECT_TRUE(s.landmarks[4].goal);
  EXPECT_EQ(s.landmarks[5].id, 19);
  EXPECT_TRUE(s.landmarks[5].has_change);
  EXPECT_EQ(s.landmarks[6].id, 25);
  EXPECT_DOUBLE_EQ(s.landmarks[6].dist, 20.1);
  EXPECT_DOUBLE_EQ(s.landmarks[6].dir, -6);
  EXPECT_EQ(s.landmarks[7].id, kLandmarkUnknown);
  EXPECT_TRUE(s.landmarks[7].close);
  EXPECT_DOUBLE_EQ(s.landmarks[7].dist, 2);
  EXPECT_DOUBLE_EQ(s.landmarks[7].dir, -90);
  EXPECT_EQ(s.landmarks[8].id, 37);
  EXPECT_EQ(s.landmarks[9].id, 54);
  ASSERT_TRUE(s.has_ball);
  EXPECT_FALSE(s.ball.close);
  EXPECT_DOUBLE_EQ(s.ball.dist, 49.4);
  EXPECT_FALSE(s.ball.has_change);
  ASSERT_EQ(s.player_count, 4);
  EXPECT_EQ(s.players[0].team, "HeliosL");
  EXPECT_EQ(s.players[0].unum, 2);
  EXPECT_TRUE(s.players[0].has_change);
  EXPECT_TRUE(s.players[0].has_body);
  EXPECT_DOUBLE_EQ(s.players[0].body, -2);
  EXPECT_DOUBLE_EQ(s.players[0].head, -2);
  EXPECT_FALSE(s.players[0].pointing);
  EXPECT_EQ(s.players[1].team, "HeliosL");
  EXPECT_EQ(s.players[1].unum, 0);
  EXPECT_FALSE(s.players[1].has_body);
  EXPECT_DOUBLE_EQ(s.players[1].dist, 40.4);
  EXPECT_TRUE(s.players[2].close);
  EXPECT_TRUE(s.players[2].team.empty());
  EXPECT_DOUBLE_EQ(s.players[2].dir, 180);
  EXPECT_TRUE(s.players[3].goalie);
  EXPECT_EQ(s.players[3].unum, 1);
  ASSERT_EQ(s.line_count, 1);
  EXPECT_EQ(s.lines[0].id, LineId::Right);
  EXPECT_DOUBLE_EQ(s.lines[0].dist, 67.4);
  EXPECT_DOUBLE_EQ(s.lines[0].dir, 90);
}

TEST(DecodeSee, PointingTacklingKickingAndChanges) {
  Decoder d;
  ASSERT_EQ(d.decode(R"((see 12 ((p "TeamA") 40.4 0 96 t) ((p "HeliosL" 7) 24.5 18 -0 0.2 179 -147 k) )"
                     R"(((p "TeamB" 3) 5.5 -10 0.11 -2.3 45 50 -30 t) ((B) 0.5 -120) ((p) 60.3 -48)))"),
            MessageType::See)
      << d.last_error();
  const SeeMessage& s = d.see();
  ASSERT_EQ(s.player_count, 4);
  EXPECT_TRUE(s.players[0].pointing);
  EXPECT_DOUBLE_EQ(s.players[0].point_dir, 96);
  EXPECT_TRUE(s.players[0].tackling);
  EXPECT_FALSE(s.players[0].has_change);
  EXPECT_TRUE(s.players[1].kicking);
  EXPECT_FALSE(s.players[1].pointing);
  EXPECT_DOUBLE_EQ(s.players[1].dist_change, -0.0);
  EXPECT_DOUBLE_EQ(s.players[1].dir_change, 0.2);
  EXPECT_DOUBLE_EQ(s.players[1].body, 179);
  EXPECT_DOUBLE_EQ(s.players[1].head, -147);
  EXPECT_TRUE(s.players[2].pointing);
  EXPECT_DOUBLE_EQ(s.players[2].point_dir, -30);
  EXPECT_DOUBLE_EQ(s.players[2].dist_change, 0.11);
  EXPECT_DOUBLE_EQ(s.players[2].dir_change, -2.3);
  EXPECT_TRUE(s.players[2].tackling);
  EXPECT_TRUE(s.players[3].team.empty());
  EXPECT_FALSE(s.players[3].close);
  ASSERT_TRUE(s.has_ball);
  EXPECT_TRUE(s.ball.close);
  EXPECT_DOUBLE_EQ(s.ball.dir, -120);
}

TEST(DecodeSee, OldProtocolLongNames) {
  // v19_reconnect_3_never_connected_unum.txt: protocol-3 names.
  Decoder d;
  ASSERT_EQ(d.decode("(see 0 ((flag c t) 15.3 11 0 0) ((goal r) 76.7 28) ((flag p r t) 53.5 18) "
                     "((player ProtoL 1) 12.2 0 0 0))"),
            MessageType::See)
      << d.last_error();
  const SeeMessage& s = d.see();
  ASSERT_EQ(s.landmark_count, 3);
  EXPECT_EQ(s.landmarks[0].id, 1);
  EXPECT_EQ(s.landmarks[1].id, 8);
  EXPECT_EQ(s.landmarks[2].id, 15);
  ASSERT_EQ(s.player_count, 1);
  EXPECT_EQ(s.players[0].team, "ProtoL");
  EXPECT_EQ(s.players[0].unum, 1);
}

TEST(DecodeSee, EveryLandmarkNameMapsToItsId) {
  // Round trip over the table: "(see 1 ((<name>) 10 0))" must give id i.
  const char* names[kLandmarkCount] = {
      "f c", "f c t", "f c b", "f r t", "f r b", "f l t", "f l b", "f g r b", "g r", "f g r t", "f g l b",
      "g l", "f g l t", "f p r b", "f p r c", "f p r t", "f p l b", "f p l c", "f p l t", "f t 0",
      "f t r 10", "f t r 20", "f t r 30", "f t r 40", "f t r 50", "f t l 10", "f t l 20", "f t l 30",
      "f t l 40", "f t l 50", "f b 0", "f b r 10", "f b r 20", "f b r 30", "f b r 40", "f b r 50",
      "f b l 10", "f b l 20", "f b l 30", "f b l 40", "f b l 50", "f r 0", "f r t 10", "f r t 20",
      "f r t 30", "f r b 10", "f r b 20", "f r b 30", "f l 0", "f l t 10", "f l t 20", "f l t 30",
      "f l b 10", "f l b 20", "f l b 30"};
  Decoder d;
  for (int i = 0; i < kLandmarkCount; ++i) {
    const std::string msg = std::string("(see 1 ((") + names[i] + ") 10 0))";
    ASSERT_EQ(d.decode(msg), MessageType::See) << msg << ": " << d.last_error();
    ASSERT_EQ(d.see().landmark_count, 1);
    EXPECT_EQ(d.see().landmarks[0].id, i) << names[i];
  }
  for (const char* bad : {"(see 1 ((f t r 60) 10 0))", "(see 1 ((f r t 40) 10 0))", "(see 1 ((f x) 10 0))",
                          "(see 1 ((f c t b q) 10 0))", "(see 1 ((g x) 10 0))"})
    EXPECT_EQ(d.decode(bad), MessageType::Malformed) << bad;
}

TEST(DecodeSenseBody, RecordedCounters) {
  // match_normal_nofullstate_l10.txt, cycle 253.
  Decoder d;
  ASSERT_EQ(d.decode("(sense_body 253 (view_mode high narrow) (stamina 6203.37 0.923285 126466) (speed 0.03 -130) "
                     "(head_angle -45) (kick 19) (dash 151) (turn 154) (say 37) (turn_neck 326) (catch 0) (move 2) "
                     "(change_view 24) (change_focus 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) "
                     "(focus (target l 4) (count 283)) (tackle (expires 0) (count 0)) (collision (ball)) "
                     "(foul (charged 0) (card none)) (focus_point 0 0))"),
            MessageType::SenseBody)
      << d.last_error();
  const SenseBodyMessage& s = d.sense_body();
  EXPECT_EQ(s.time, 253);
  EXPECT_EQ(s.view_quality, ViewQuality::High);
  EXPECT_EQ(s.view_width, ViewWidth::Narrow);
  EXPECT_DOUBLE_EQ(s.stamina, 6203.37);
  EXPECT_DOUBLE_EQ(s.effort, 0.923285);
  EXPECT_DOUBLE_EQ(s.capacity, 126466);
  EXPECT_DOUBLE_EQ(s.speed, 0.03);
  EXPECT_DOUBLE_EQ(s.speed_dir, -130);
  EXPECT_DOUBLE_EQ(s.neck, -45);
  EXPECT_EQ(s.kick_count, 19);
  EXPECT_EQ(s.dash_count, 151);
  EXPECT_EQ(s.turn_count, 154);
  EXPECT_EQ(s.say_count, 37);
  EXPECT_EQ(s.turn_neck_count, 326);
  EXPECT_EQ(s.catch_count, 0);
  EXPECT_EQ(s.move_count, 2);
  EXPECT_EQ(s.change_view_count, 24);
  EXPECT_EQ(s.focus_side, Side::Left);
  EXPECT_EQ(s.focus_unum, 4);
  EXPECT_EQ(s.focus_count, 283);
  EXPECT_TRUE(s.collision_ball);
  EXPECT_FALSE(s.collision_player);
  EXPECT_FALSE(s.collision_post);
  EXPECT_EQ(s.card, Card::None);
}

TEST(DecodeSenseBody, ArmTackleFoulFocusPoint) {
  Decoder d;
  ASSERT_EQ(d.decode("(sense_body 77 (view_mode low wide) (stamina 100.5 0.6 0) (speed 1.2 44) (head_angle 29) "
                     "(kick 1) (dash 2) (turn 3) (say 4) (turn_neck 5) (catch 6) (move 7) (change_view 8) "
                     "(change_focus 9) (arm (movable 3) (expires 17) (target 10.2 -35) (count 2)) "
                     "(focus (target r 11) (count 1)) (tackle (expires 8) (count 4)) "
                     "(collision (player) (post)) (foul (charged 5) (card yellow)) (focus_point 12.5 -30.25))"),
            MessageType::SenseBody)
      << d.last_error();
  const SenseBodyMessage& s = d.sense_body();
  EXPECT_EQ(s.view_quality, ViewQuality::Low);
  EXPECT_EQ(s.view_width, ViewWidth::Wide);
  EXPECT_EQ(s.catch_count, 6);
  EXPECT_EQ(s.change_focus_count, 9);
  EXPECT_EQ(s.arm_movable, 3);
  EXPECT_EQ(s.arm_expires, 17);
  EXPECT_DOUBLE_EQ(s.arm_target_dist, 10.2);
  EXPECT_DOUBLE_EQ(s.arm_target_dir, -35);
  EXPECT_EQ(s.arm_count, 2);
  EXPECT_EQ(s.focus_side, Side::Right);
  EXPECT_EQ(s.focus_unum, 11);
  EXPECT_EQ(s.tackle_expires, 8);
  EXPECT_EQ(s.tackle_count, 4);
  EXPECT_FALSE(s.collision_ball);
  EXPECT_TRUE(s.collision_player);
  EXPECT_TRUE(s.collision_post);
  EXPECT_EQ(s.foul_charged, 5);
  EXPECT_EQ(s.card, Card::Yellow);
  EXPECT_DOUBLE_EQ(s.focus_dist, 12.5);
  EXPECT_DOUBLE_EQ(s.focus_dir, -30.25);
  // The next message resets what it does not mention.
  ASSERT_EQ(d.decode("(sense_body 0 (view_mode high normal) (stamina 8000 1) (speed 0) (kick 0) (dash 0) (turn 0) "
                     "(say 0))"),
            MessageType::SenseBody)
      << d.last_error();
  EXPECT_EQ(d.sense_body().card, Card::None);
  EXPECT_EQ(d.sense_body().focus_side, Side::Neutral);
  EXPECT_DOUBLE_EQ(d.sense_body().stamina, 8000);
}

TEST(DecodeFullstate, RecordedPlayers) {
  Decoder d;
  ASSERT_EQ(d.decode("(fullstate 271 (pmode goalie_catch_ball_l) (vmode high narrow) (count 5 196 140 0 2 343 33 82 0) "
                     "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (score 1 0) "
                     "((b) -45.2 3.1 1.66212e-05 -0.0299691) "
                     "((p l 1 g 0) -49 0 0 0 -174.444 0 (focus_point 0 0) (stamina 8000 1 1 130600)) "
                     "((p l 10 8) -12.6015 25.7069 1.66212e-05 6.07183e-06 -5.81208 -90 (focus_point 0 0) "
                     "(stamina 6190.92 0.88403 1 116505) k) "
                     "((p r 7 5) 40.8544 13.2524 -0.00102586 0.0010545 -140.669 60 (focus_point 0 0) "
                     "(stamina 5013.21 0.832043 1 123640) f) "
                     "((p r 9 0) 1 2 0 0 88.2898 0 10 0.349066 (focus_point 5 -12) (stamina 8000 0.9 0.95 130000) t y))"),
            MessageType::Fullstate)
      << d.last_error();
  const FullstateMessage& f = d.fullstate();
  EXPECT_EQ(f.time, 271);
  EXPECT_EQ(f.play_mode, PlayMode::GoalieCatchBall_l);
  EXPECT_EQ(f.view_width, ViewWidth::Narrow);
  EXPECT_EQ(f.kick_count, 5);
  EXPECT_EQ(f.dash_count, 196);
  EXPECT_EQ(f.turn_count, 140);
  EXPECT_EQ(f.catch_count, 0);
  EXPECT_EQ(f.move_count, 2);
  EXPECT_EQ(f.turn_neck_count, 343);
  EXPECT_EQ(f.change_view_count, 33);
  EXPECT_EQ(f.say_count, 82);
  EXPECT_EQ(f.our_score, 1);
  EXPECT_EQ(f.their_score, 0);
  EXPECT_DOUBLE_EQ(f.ball_x, -45.2);
  EXPECT_DOUBLE_EQ(f.ball_vx, 1.66212e-05);
  EXPECT_DOUBLE_EQ(f.ball_vy, -0.0299691);
  ASSERT_EQ(f.player_count, 4);
  const FullstatePlayer& g = f.players[0];
  EXPECT_EQ(g.side, Side::Left);
  EXPECT_EQ(g.unum, 1);
  EXPECT_TRUE(g.goalie);
  EXPECT_EQ(g.type_id, 0);
  EXPECT_DOUBLE_EQ(g.x, -49);
  EXPECT_DOUBLE_EQ(g.body, -174.444);
  EXPECT_DOUBLE_EQ(g.capacity, 130600);
  const FullstatePlayer& p = f.players[1];
  EXPECT_EQ(p.unum, 10);
  EXPECT_FALSE(p.goalie);
  EXPECT_EQ(p.type_id, 8);
  EXPECT_DOUBLE_EQ(p.x, -12.6015);
  EXPECT_DOUBLE_EQ(p.y, 25.7069);
  EXPECT_DOUBLE_EQ(p.vx, 1.66212e-05);
  EXPECT_DOUBLE_EQ(p.vy, 6.07183e-06);
  EXPECT_DOUBLE_EQ(p.body, -5.81208);
  EXPECT_DOUBLE_EQ(p.neck, -90);
  EXPECT_DOUBLE_EQ(p.stamina, 6190.92);
  EXPECT_DOUBLE_EQ(p.effort, 0.88403);
  EXPECT_DOUBLE_EQ(p.recovery, 1);
  EXPECT_DOUBLE_EQ(p.capacity, 116505);
  EXPECT_TRUE(p.kicking);
  EXPECT_FALSE(p.tackling);
  EXPECT_FALSE(p.pointing);
  EXPECT_EQ(f.players[2].side, Side::Right);
  EXPECT_TRUE(f.players[2].charged);
  const FullstatePlayer& q = f.players[3];
  EXPECT_TRUE(q.pointing);
  EXPECT_DOUBLE_EQ(q.arm_dist, 10);
  EXPECT_DOUBLE_EQ(q.arm_dir_rad, 0.349066);
  EXPECT_DOUBLE_EQ(q.focus_dist, 5);
  EXPECT_DOUBLE_EQ(q.focus_dir, -12);
  EXPECT_TRUE(q.tackling);
  EXPECT_EQ(q.card, Card::Yellow);
}

TEST(DecodeHear, AllForms) {
  using S = HearMessage::Sender;
  Decoder d;
  ASSERT_EQ(d.decode(R"((hear 500 -49 our 11 "RlPbpMJ(>8"))"), MessageType::Hear) << d.last_error();
  EXPECT_EQ(d.hear().time, 500);
  EXPECT_EQ(d.hear().sender, S::Teammate);
  EXPECT_TRUE(d.hear().has_dir);
  EXPECT_DOUBLE_EQ(d.hear().dir, -49);
  EXPECT_EQ(d.hear().unum, 11);
  EXPECT_EQ(d.hear().text, "RlPbpMJ(>8");
  EXPECT_FALSE(d.hear().partial);

  ASSERT_EQ(d.decode(R"((hear 3 12 opp "a b)c"))"), MessageType::Hear);
  EXPECT_EQ(d.hear().sender, S::Opponent);
  EXPECT_EQ(d.hear().text, "a b)c");

  ASSERT_EQ(d.decode("(hear 3 our 5)"), MessageType::Hear);
  EXPECT_EQ(d.hear().sender, S::Teammate);
  EXPECT_TRUE(d.hear().partial);
  EXPECT_EQ(d.hear().unum, 5);
  EXPECT_FALSE(d.hear().has_dir);

  ASSERT_EQ(d.decode("(hear 3 opp)"), MessageType::Hear);
  EXPECT_EQ(d.hear().sender, S::Opponent);
  EXPECT_TRUE(d.hear().partial);

  ASSERT_EQ(d.decode(R"((hear 0 self "hello"))"), MessageType::Hear);
  EXPECT_EQ(d.hear().sender, S::Self);
  EXPECT_EQ(d.hear().text, "hello");

  ASSERT_EQ(d.decode(R"((hear 7 coach "hi there"))"), MessageType::Hear);
  EXPECT_EQ(d.hear().sender, S::Coach);
  EXPECT_EQ(d.hear().text, "hi there");

  ASSERT_EQ(d.decode("(hear 44 referee goal_l_1)"), MessageType::Hear);
  EXPECT_EQ(d.hear().sender, S::Referee);
  EXPECT_TRUE(d.hear().has_play_mode);
  EXPECT_EQ(d.hear().play_mode, PlayMode::Goal_l);
  EXPECT_EQ(d.hear().text, "goal_l_1");

  ASSERT_EQ(d.decode("(hear 44 referee kick_off_r)"), MessageType::Hear);
  EXPECT_EQ(d.hear().play_mode, PlayMode::KickOff_r);

  ASSERT_EQ(d.decode("(hear 50 referee yellow_card_r_4)"), MessageType::Hear);
  EXPECT_FALSE(d.hear().has_play_mode);

  ASSERT_EQ(d.decode("(hear referee 0 play_on)"), MessageType::Hear);  // trainer form
  EXPECT_EQ(d.hear().sender, S::Referee);
  EXPECT_EQ(d.hear().play_mode, PlayMode::PlayOn);

  ASSERT_EQ(d.decode(R"((hear 0 online_coach_left (freeform "hi")))"), MessageType::Hear);
  EXPECT_EQ(d.hear().sender, S::OnlineCoachLeft);
  EXPECT_EQ(d.hear().text, R"((freeform "hi"))");

  ASSERT_EQ(d.decode("(hear 0 online_coach_right (unsupported_clang))"), MessageType::Hear);
  EXPECT_EQ(d.hear().sender, S::OnlineCoachRight);

  ASSERT_EQ(d.decode(R"((hear 12 (p "HeliosL" 1 goalie) "wQUv PgYsH"))"), MessageType::Hear);
  EXPECT_EQ(d.hear().sender, S::Unknown);
  EXPECT_EQ(d.hear().team, "HeliosL");
  EXPECT_EQ(d.hear().unum, 1);
  EXPECT_TRUE(d.hear().goalie);
  EXPECT_EQ(d.hear().text, "wQUv PgYsH");
}

TEST(DecodeSmall, InitReconnectReplies) {
  Decoder d;
  ASSERT_EQ(d.decode("(init l 1 before_kick_off)"), MessageType::Init);
  EXPECT_EQ(d.init().side, Side::Left);
  EXPECT_EQ(d.init().unum, 1);
  EXPECT_EQ(d.init().play_mode, PlayMode::BeforeKickOff);
  EXPECT_FALSE(d.init().ok_form);
  ASSERT_EQ(d.decode("(init r 11 play_on)"), MessageType::Init);
  EXPECT_EQ(d.init().side, Side::Right);
  EXPECT_EQ(d.init().play_mode, PlayMode::PlayOn);
  ASSERT_EQ(d.decode("(init l ok)"), MessageType::Init);
  EXPECT_TRUE(d.init().ok_form);
  EXPECT_EQ(d.init().side, Side::Left);
  ASSERT_EQ(d.decode("(init ok)"), MessageType::Init);
  EXPECT_TRUE(d.init().ok_form);
  EXPECT_EQ(d.init().side, Side::Neutral);
  ASSERT_EQ(d.decode("(reconnect l play_on)"), MessageType::Reconnect);
  EXPECT_EQ(d.init().side, Side::Left);
  EXPECT_EQ(d.init().play_mode, PlayMode::PlayOn);

  ASSERT_EQ(d.decode("(error illegal_command_form)"), MessageType::Error);
  EXPECT_EQ(d.reply().what, "illegal_command_form");
  EXPECT_EQ(d.reply().rest, "");
  ASSERT_EQ(d.decode("(error no team with name Foo)"), MessageType::Error);
  EXPECT_EQ(d.reply().what, "no");
  EXPECT_EQ(d.reply().rest, "team with name Foo");
  ASSERT_EQ(d.decode("(warning message_not_null_terminated)"), MessageType::Warning);
  EXPECT_EQ(d.reply().what, "message_not_null_terminated");
  ASSERT_EQ(d.decode("(ok clang (ver 7 8))"), MessageType::Ok);
  EXPECT_EQ(d.reply().what, "clang");
  EXPECT_EQ(d.reply().rest, "(ver 7 8)");
  ASSERT_EQ(d.decode("(ok team_names (team l ProtoL))\n"), MessageType::Ok);  // trainer reply ends in \n
  EXPECT_EQ(d.reply().rest, "(team l ProtoL)");
  const std::string with_nul("(ok synch_see)\0", 15);
  ASSERT_EQ(d.decode(with_nul), MessageType::Ok);
  EXPECT_EQ(d.reply().what, "synch_see");

  ASSERT_EQ(d.decode("(change_player_type 3 7)"), MessageType::ChangePlayerType);
  EXPECT_EQ(d.change_player_type().unum, 3);
  EXPECT_TRUE(d.change_player_type().has_type);
  EXPECT_EQ(d.change_player_type().type_id, 7);
  ASSERT_EQ(d.decode("(change_player_type 4)"), MessageType::ChangePlayerType);
  EXPECT_EQ(d.change_player_type().unum, 4);
  EXPECT_FALSE(d.change_player_type().has_type);
  ASSERT_EQ(d.decode("(change_player_type r 1 goalie)"), MessageType::ChangePlayerType);
  EXPECT_TRUE(d.change_player_type().goalie_form);
  EXPECT_EQ(d.change_player_type().side, Side::Right);
  EXPECT_EQ(d.change_player_type().unum, 1);

  ASSERT_EQ(d.decode("(score 120 2 1)"), MessageType::Score);
  EXPECT_EQ(d.score().time, 120);
  EXPECT_EQ(d.score().our, 2);
  EXPECT_EQ(d.score().their, 1);
  EXPECT_EQ(d.decode("(think)"), MessageType::Think);
  EXPECT_EQ(d.decode("(clang (ver (p \"HeliosL\" 2) 7 16))"), MessageType::Unknown);
  EXPECT_NE(d.last_error().find("clang"), std::string_view::npos);
  EXPECT_EQ(d.stats().unknown, 1u);
}

TEST(DecodeParams, RecordedServerParamPlayerParamAndTypes) {
  const auto dgs = test::read_transcript(test::data_path("protocol/match_synch_fullstate_l10.txt"));
  Decoder d;
  int types = 0;
  for (const auto& g : dgs) {
    if (!g.from_server) continue;
    const MessageType t = d.decode(g.text);
    if (t == MessageType::PlayerTypeMsg) ++types;
  }
  EXPECT_EQ(types, 18);
  const ServerParams& sp = d.server_params();
  EXPECT_EQ(sp.half_time, 50);          // server::half_time=50
  EXPECT_EQ(sp.coach_port, 26301);
  EXPECT_EQ(sp.kick_off_wait, 20);
  EXPECT_TRUE(sp.synch_mode);
  EXPECT_TRUE(sp.fullstate_l);
  EXPECT_FALSE(sp.fullstate_r);
  EXPECT_EQ(sp.game_log_dir, "./logs");
  EXPECT_EQ(sp.nr_extra_halfs, 0);
  EXPECT_DOUBLE_EQ(sp.ball_decay, 0.94);
  EXPECT_EQ(d.player_params().player_types, 18);
  EXPECT_EQ(d.stats().param_errors, 0u);

  // v19_init_player.txt: player::random_seed=42 fixes the types; type 1 as recorded.
  Decoder d19;
  for (const auto& g : test::read_transcript(test::data_path("protocol/v19_init_player.txt")))
    if (g.from_server) d19.decode(g.text);
  const PlayerType& t1 = d19.player_types()[1];
  EXPECT_EQ(t1.id, 1);
  EXPECT_DOUBLE_EQ(t1.stamina_inc_max, 49.9988);
  EXPECT_DOUBLE_EQ(t1.player_decay, 0.459309);
  EXPECT_DOUBLE_EQ(t1.inertia_moment, 6.48271);
  EXPECT_DOUBLE_EQ(t1.dash_power_rate, 0.00516687);
  EXPECT_DOUBLE_EQ(t1.kickable_margin, 0.755938);
  EXPECT_DOUBLE_EQ(t1.effort_max, 0.88063);
  EXPECT_DOUBLE_EQ(t1.catchable_area_l_stretch, 1.13375);
  EXPECT_DOUBLE_EQ(t1.land_dist_noise_rate, 0.00125);
  EXPECT_EQ(d19.player_type().id, 17);  // the last one received
  EXPECT_EQ(d19.stats().param_errors, 0u);
}

TEST(DecodeParams, UnknownNamesAreCountedNotFatal) {
  Decoder d;
  ASSERT_EQ(d.decode("(server_param (ball_decay 0.9)(no_such_param 1)(half_time abc)(visible_angle)(wind_ang 1 2))"),
            MessageType::ServerParam)
      << d.last_error();
  EXPECT_DOUBLE_EQ(d.server_params().ball_decay, 0.9);
  EXPECT_EQ(d.server_params().half_time, 300);
  EXPECT_EQ(d.stats().param_errors, 4u);
  ASSERT_EQ(d.decode("(player_type (id 3)(player_decay 0.5)(future_field 7))"), MessageType::PlayerTypeMsg);
  EXPECT_EQ(d.player_types()[3].id, 3);
  EXPECT_DOUBLE_EQ(d.player_types()[3].player_decay, 0.5);
  EXPECT_EQ(d.stats().param_errors, 5u);
  EXPECT_EQ(d.decode("(server_param (ball_decay 0.9)"), MessageType::Malformed);
}

TEST(DecodeSeeGlobal, RecordedCoachView) {
  Decoder d;
  ASSERT_EQ(d.decode(R"((see_global 55 ((g r) 52.5 0) ((g l) -52.5 0) ((b) 1.25 -3.5 0.4 -0.1) )"
                     R"(((p "HeliosL" 1 goalie) -49 0 0 0 23 0) ((p "HeliosL" 2) -25 -5 0.1 -0.2 176 -30 45 k y) )"
                     R"(((p "HeliosR" 9) 10 2 0 0 -90 0 f r)))"),
            MessageType::SeeGlobal)
      << d.last_error();
  const SeeGlobalMessage& g = d.see_global();
  EXPECT_EQ(g.time, 55);
  ASSERT_TRUE(g.has_ball);
  EXPECT_DOUBLE_EQ(g.ball_x, 1.25);
  EXPECT_DOUBLE_EQ(g.ball_vy, -0.1);
  ASSERT_EQ(g.player_count, 3);
  EXPECT_EQ(g.players[0].team, "HeliosL");
  EXPECT_TRUE(g.players[0].goalie);
  EXPECT_DOUBLE_EQ(g.players[0].body, 23);
  EXPECT_TRUE(g.players[1].pointing);
  EXPECT_DOUBLE_EQ(g.players[1].point_dir, 45);
  EXPECT_TRUE(g.players[1].kicking);
  EXPECT_EQ(g.players[1].card, Card::Yellow);
  EXPECT_DOUBLE_EQ(g.players[1].neck, -30);
  EXPECT_TRUE(g.players[2].charged);
  EXPECT_EQ(g.players[2].card, Card::Red);
  EXPECT_EQ(g.players[2].team, "HeliosR");
}

}  // namespace
}  // namespace fullback::protocol
