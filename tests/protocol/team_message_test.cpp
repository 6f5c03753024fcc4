// Fullback's teammate messages: round trips within the quantisation, clamping, what the server
// accepts in a say, and real rcssserver 19 hear traffic (helios-base teammates) decoded without
// being taken for ours.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <fullback/protocol/decoder.h>
#include <fullback/protocol/encoder.h>
#include <fullback/protocol/team_message.h>

namespace fullback::protocol {
namespace {

TeamMessage ball_message(Vec2 pos, Vec2 vel, int age, Vec2 speaker) {
  TeamMessage m;
  m.kind = TeamMessage::Kind::Ball;
  m.ball = {pos, vel, age, speaker};
  return m;
}

TEST(TeamMessage, BallRoundTripsWithinItsQuantisation) {
  const TeamMessage in = ball_message({-12.34, 27.81}, {1.234, -2.871}, 2, {-30.2, 5.26});
  const TeamMessageText text = encode_team_message(in);
  ASSERT_EQ(text.size, kTeamMessageLength);
  EXPECT_EQ(text.view()[0], 'b');
  const std::optional<TeamMessage> out = decode_team_message(text.view());
  ASSERT_TRUE(out);
  ASSERT_EQ(out->kind, TeamMessage::Kind::Ball);
  EXPECT_NEAR(out->ball.pos.x, -12.34, 0.05 + 1e-9);
  EXPECT_NEAR(out->ball.pos.y, 27.81, 0.05 + 1e-9);
  EXPECT_NEAR(out->ball.vel.x, 1.234, 0.005 + 1e-9);
  EXPECT_NEAR(out->ball.vel.y, -2.871, 0.005 + 1e-9);
  EXPECT_EQ(out->ball.age, 2);
  EXPECT_NEAR(out->ball.speaker_pos.x, -30.2, 0.25 + 1e-9);
  EXPECT_NEAR(out->ball.speaker_pos.y, 5.26, 0.25 + 1e-9);
}

TEST(TeamMessage, ExtremesAndOutOfRangeValuesAreClamped) {
  const TeamMessage lo = ball_message({-57.5, -39}, {-3, -3}, 0, {-57.5, -39});
  const TeamMessage hi = ball_message({57.5, 39}, {3, 3}, 3, {57.5, 39});
  for (const TeamMessage& m : {lo, hi}) {
    const auto out = decode_team_message(encode_team_message(m).view());
    ASSERT_TRUE(out);
    EXPECT_NEAR(out->ball.pos.x, m.ball.pos.x, 1e-9);
    EXPECT_NEAR(out->ball.pos.y, m.ball.pos.y, 1e-9);
    EXPECT_NEAR(out->ball.vel.x, m.ball.vel.x, 1e-9);
    EXPECT_NEAR(out->ball.speaker_pos.y, m.ball.speaker_pos.y, 1e-9);
    EXPECT_EQ(out->ball.age, m.ball.age);
  }
  const auto far = decode_team_message(encode_team_message(ball_message({80, -90}, {7, -7}, 9, {0, 0})).view());
  ASSERT_TRUE(far);
  EXPECT_NEAR(far->ball.pos.x, 57.5, 1e-9);
  EXPECT_NEAR(far->ball.pos.y, -39, 1e-9);
  EXPECT_NEAR(far->ball.vel.x, 3, 1e-9);
  EXPECT_EQ(far->ball.age, kTeamMessageMaxAge);
  const auto nan = decode_team_message(encode_team_message(ball_message({std::nan(""), 0}, {}, 0, {})).view());
  ASSERT_TRUE(nan);  // a non-finite value still gives a valid message (at the range's low end)
}

TEST(TeamMessage, PlayersRoundTrip) {
  TeamMessage in;
  in.kind = TeamMessage::Kind::Players;
  in.players[0] = {false, 11, {41.3, -20.6}, 1};
  in.players[1] = {true, 1, {-50.1, 0.2}, 0};
  const auto out = decode_team_message(encode_team_message(in).view());
  ASSERT_TRUE(out);
  ASSERT_EQ(out->kind, TeamMessage::Kind::Players);
  for (int i = 0; i < 2; ++i) {
    const HeardPlayer& a = in.players[static_cast<std::size_t>(i)];
    const HeardPlayer& b = out->players[static_cast<std::size_t>(i)];
    EXPECT_EQ(a.ours, b.ours);
    EXPECT_EQ(a.unum, b.unum);
    EXPECT_NEAR(a.pos.x, b.pos.x, 0.125 + 1e-9);
    EXPECT_NEAR(a.pos.y, b.pos.y, 0.125 + 1e-9);
    EXPECT_EQ(a.age, b.age);
  }
}

TEST(TeamMessage, EveryEncodedMessageIsALegalSay) {
  CommandLimits limits;
  limits.say_msg_size = 10;
  std::array<char, 256> buf{};
  for (int i = 0; i < 400; ++i) {
    const double t = i * 0.37;
    const TeamMessage m = ball_message({std::fmod(t * 13.1, 115.0) - 57.5, std::fmod(t * 7.3, 78.0) - 39.0},
                                       {std::sin(t) * 3.0, std::cos(t) * 3.0}, i % 4, {std::fmod(t * 3.1, 100.0) - 50.0, 0});
    CommandSet c;
    c.say = Say{encode_team_message(m).view()};
    const EncodeResult r = encode_commands(c, limits, buf, false);
    ASSERT_TRUE(r.ok) << r.error << " for " << c.say->message.view();
    const auto back = decode_team_message(c.say->message.view());
    ASSERT_TRUE(back);
    EXPECT_NEAR(back->ball.pos.x, m.ball.pos.x, 0.05 + 1e-9);
  }
}

TEST(TeamMessage, RejectsTextThatIsNotOurs) {
  EXPECT_FALSE(decode_team_message(""));
  EXPECT_FALSE(decode_team_message("b123"));            // too short
  EXPECT_FALSE(decode_team_message("b1234567890"));     // too long
  EXPECT_FALSE(decode_team_message("x123456789"));      // unknown tag
  EXPECT_FALSE(decode_team_message("b12345678\""));     // not in the say alphabet
  EXPECT_FALSE(decode_team_message("p---------"));      // beyond the players fields' range
}

// Real hear traffic of rcssserver 19 (helios-base teammates, tests/data/protocol): the decoder
// reads every form, and helios-base's own messages are not taken for Fullback messages.
TEST(TeamMessage, RealHearTrafficParsesAndForeignMessagesAreIgnored) {
  std::ifstream in(std::string(FULLBACK_TEST_DATA_DIR) + "/protocol/hear_teammates_rcssserver19.txt");
  ASSERT_TRUE(in);
  Decoder dec;
  std::string line;
  int teammates = 0, self = 0, taken = 0, with_specials = 0;
  while (std::getline(in, line)) {
    ASSERT_EQ(dec.decode(line), MessageType::Hear) << line;
    const HearMessage& h = dec.hear();
    if (h.sender == HearMessage::Sender::Self) {
      ++self;
      continue;
    }
    ASSERT_EQ(h.sender, HearMessage::Sender::Teammate) << line;
    ASSERT_TRUE(h.has_dir);
    ASSERT_GE(h.unum, 1);
    ASSERT_LE(h.unum, 11);
    ASSERT_EQ(h.text.size(), 10u) << line;
    if (h.text.find_first_of(" ()") != std::string_view::npos) ++with_specials;
    ++teammates;
    if (decode_team_message(h.text)) ++taken;
  }
  EXPECT_EQ(teammates, 24);
  EXPECT_EQ(self, 3);
  EXPECT_GE(with_specials, 8);  // spaces and parentheses inside the quotes
  EXPECT_EQ(taken, 0);
}

}  // namespace
}  // namespace fullback::protocol
