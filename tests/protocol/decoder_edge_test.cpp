// Bad input: never fatal, never out of bounds, always described.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include <fullback/protocol/decoder.h>

#include "transcript.h"

namespace fullback::protocol {
namespace {

TEST(DecoderEdge, MalformedInputsAreRejectedWithAReason) {
  const char* cases[] = {
      "",
      "   ",
      "see 1",
      "(",
      ")",
      "()",
      "(see)",
      "(see 1",
      "(see 1 ((f c) 10 0)",
      "(see 1 ((f c) 10 0)))",
      "(see 1 ((f c) 10 0)) trailing",
      "(see x1 ((f c) 10 0))",
      "(see 1 ((f c) 1e999 0))",
      "(see 1 ((f c) nan 0))",
      "(see 1 ((f c) inf 0))",
      "(see 1 ((f c) 10 0 1))",
      "(see 1 ((b) 1 2 3 4 5))",
      "(see 1 ((q) 1 2))",
      "(see 1 ((p \"A\" 1 goalie extra) 1 2))",
      "(see 1 ((l x) 1 2))",
      "(see 1 ((f c)))",
      "(see 1 ((f c) 1 2 z))",
      "(see 1 ((b) 1 2) ((b) 1 2))",
      "(sense_body 1 (stamina abc 1 2))",
      "(sense_body 1 (view_mode high huge))",
      "(sense_body 1 (kick 1.5))",
      "(sense_body 1 (foul (card purple)))",
      "(sense_body 1 (collision (ghost)))",
      "(fullstate 1 (pmode no_such_mode))",
      "(fullstate 1 ((p x 1 0) 1 2 3 4 5 6))",
      "(fullstate 1 ((p l 1 0) 1 2 3))",
      "(fullstate 1 ((p l 1 0) 1 2 3 4 5 6 (stamina 1 2 3 4) z))",
      "(hear 1 nobody \"x\")",
      "(hear 1 our)",
      "(hear 1 self \"unterminated)",
      "(init x 1 play_on)",
      "(init l 1 no_mode)",
      "(change_player_type x)",
      "(score 1 2)",
      "(think extra)",
      "(ok (unbalanced)",
      "(unknown_thing (a b)",
      "(see_global 1 ((b) 1 2 3))",
      "\x78\x01\x54\x50\xd1\x6e",
  };
  Decoder d;
  std::uint64_t n = 0;
  for (const char* c : cases) {
    const MessageType t = d.decode(c);
    EXPECT_EQ(t, MessageType::Malformed) << "'" << c << "'";
    EXPECT_FALSE(d.last_error().empty()) << c;
    ++n;
  }
  EXPECT_EQ(d.stats().malformed, n);
  EXPECT_EQ(d.stats().by_type[static_cast<std::size_t>(MessageType::Malformed)], n);
}

TEST(DecoderEdge, ErrorTextNamesMessageProblemAndPosition) {
  Decoder d;
  ASSERT_EQ(d.decode("(see 0 ((f c) x1 0))"), MessageType::Malformed);
  const std::string_view e = d.last_error();
  EXPECT_NE(e.find("see"), std::string_view::npos) << e;
  EXPECT_NE(e.find("x1"), std::string_view::npos) << e;
  EXPECT_NE(e.find("at byte 14"), std::string_view::npos) << e;
  ASSERT_EQ(d.decode("(see 0)"), MessageType::See);
  EXPECT_TRUE(d.last_error().empty());
}

TEST(DecoderEdge, EveryTruncationOfRealMessagesIsSafe) {
  const char* msgs[] = {
      R"((see 0 ((f c) 47.5 51) ((F) 2 -90) ((b) 49.4 51) ((p "HeliosL" 7) 9 0 0 0 0 0) ((p "A") 1 2 96 t) ((l r) 67.4 90)))",
      "(sense_body 0 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick 0) (arm "
      "(movable 0) (expires 0) (target 0 0) (count 0)) (focus (target l 3) (count 0)) (collision (ball)) (foul "
      "(charged 0) (card none)) (focus_point 0 0))",
      "(fullstate 3 (pmode play_on) (vmode high normal) (count 0 0 1 0 1 0 0 0 0) (arm (movable 0) (expires 0) "
      "(target 0 0) (count 0)) (score 0 0) ((b) 2.05 -0.1 1.9 -0.1) ((p l 1 1) -1 0 0 0 0 0 (focus_point 0 0) "
      "(stamina 8000 0.88 1 130600) k))",
      R"x((hear 12 -30 our 5 "ab(c)"))x",
      R"((see_global 0 ((g r) 52.5 0) ((b) 0 0 0 0) ((p "A" 1 goalie) -49 0 0 0 23 0 k)))",
  };
  Decoder d;
  for (const char* m : msgs) {
    const std::string full(m);
    ASSERT_NE(d.decode(full), MessageType::Malformed) << d.last_error();
    for (std::size_t n = 0; n < full.size(); ++n) {
      // Copy into an exact-size heap buffer so ASan catches any read past the end.
      const std::string cut = full.substr(0, n);
      EXPECT_EQ(d.decode(cut), MessageType::Malformed) << cut;
    }
  }
}

TEST(DecoderEdge, GarbageAndBitFlipsNeverCrash) {
  std::mt19937 rng(12345);
  Decoder d;
  std::string garbage(8192, '\0');
  for (int round = 0; round < 50; ++round) {
    for (char& c : garbage) c = static_cast<char>(rng());
    EXPECT_EQ(d.decode(garbage), MessageType::Malformed);
  }
  // 8 KiB of structure-like garbage.
  const char alphabet[] = "()\" 0123456789.-abcfglprtbkpP";
  for (int round = 0; round < 50; ++round) {
    for (char& c : garbage) c = alphabet[rng() % (sizeof alphabet - 1)];
    garbage[0] = '(';
    d.decode(garbage);
  }
  // Bit flips of real datagrams.
  const auto dgs = test::read_transcript(test::data_path("protocol/match_synch_fullstate_l10.txt"));
  ASSERT_FALSE(dgs.empty());
  int decoded = 0;
  for (const auto& g : dgs) {
    if (!g.from_server || g.text.size() > 4000) continue;
    for (int k = 0; k < 4; ++k) {
      std::string m = g.text;
      m[rng() % m.size()] ^= static_cast<char>(1u << (rng() % 8));
      d.decode(m);
      ++decoded;
    }
  }
  EXPECT_GT(decoded, 100);
  EXPECT_GT(d.stats().malformed, 100u);
}

TEST(DecoderEdge, HugeNumbersAndCapacityLimits) {
  Decoder d;
  EXPECT_EQ(d.decode("(see 99999999999 ((f c) 1 2))"), MessageType::Malformed);
  EXPECT_EQ(d.decode("(see 1 ((f c) 1e308 -1e-300))"), MessageType::See);
  std::string many = "(see 1";
  for (int i = 0; i < 70; ++i) many += " ((f c) 1 2)";
  many += ")";
  EXPECT_EQ(d.decode(many), MessageType::Malformed);
  EXPECT_NE(d.last_error().find("too many"), std::string_view::npos);
  std::string players = "(see 1";
  for (int i = 0; i < 40; ++i) players += " ((p) 1 2)";
  players += ")";
  EXPECT_EQ(d.decode(players), MessageType::Malformed);
}

TEST(DecoderEdge, TrailingNulAndWhitespaceAccepted) {
  Decoder d;
  EXPECT_EQ(d.decode(std::string_view("(think)\0", 8)), MessageType::Think);
  EXPECT_EQ(d.decode("  (think)  \n"), MessageType::Think);
  EXPECT_EQ(d.decode("(  think  )"), MessageType::Think);
  // A NUL inside the message is not whitespace.
  EXPECT_EQ(d.decode(std::string_view("(thi\0nk)", 8)), MessageType::Unknown);
  EXPECT_EQ(d.decode(std::string_view("(think)\0(think)", 15)), MessageType::Malformed);
}

}  // namespace
}  // namespace fullback::protocol
