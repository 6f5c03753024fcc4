// Decoding and encoding allocate nothing once warm: this binary links the counting global
// operator new/delete (fullback_test_counting_new) and asserts the count stays at zero around
// decode and encode loops over recorded messages.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include <fullback/protocol/decoder.h>
#include <fullback/protocol/encoder.h>
#include <fullback/test/counting_new.h>

#include "transcript.h"

namespace fullback::protocol {
namespace {

std::vector<std::string> hot_messages() {
  std::vector<std::string> msgs;
  std::ifstream in(test::data_path("bench/parse_input.txt"), std::ios::binary);
  std::string line;
  while (std::getline(in, line)) msgs.push_back(line);
  // Add the per-cycle messages of a coach and of a player with fullstate (hear, think,
  // see_global, referee), from the match transcripts.
  for (const char* f : {"protocol/match_synch_fullstate_coach_l.txt", "protocol/match_synch_fullstate_l10.txt"})
    for (const auto& d : test::read_transcript(test::data_path(f)))
      if (d.from_server && (d.text.rfind("(hear", 0) == 0 || d.text.rfind("(see_global", 0) == 0 ||
                            d.text.rfind("(think", 0) == 0 || d.text.rfind("(change_player_type", 0) == 0))
        msgs.push_back(d.text);
  // And some bad input: error reporting must not allocate either.
  msgs.push_back("(see 0 ((f c) x1 0))");
  msgs.push_back("(sense_body 1 (stamina");
  msgs.push_back("(unknown_message 1 2)");
  return msgs;
}

TEST(Allocations, DecodeAllocatesNothingOnceWarm) {
  const std::vector<std::string> msgs = hot_messages();
  ASSERT_GT(msgs.size(), 1500u);
  Decoder d;
  for (const std::string& m : msgs) d.decode(m);  // warm-up
  long decoded = 0;
  const long before = fullback::test::new_calls();
  for (int round = 0; round < 3; ++round)
    for (const std::string& m : msgs) decoded += d.decode(m) != MessageType::Malformed;
  const long allocations = fullback::test::new_calls() - before;
  EXPECT_EQ(allocations, 0) << "allocations while decoding " << decoded << " messages";
  EXPECT_GT(decoded, 4000);
  // Sanity check of the instrumentation itself.
  const long probe = fullback::test::new_calls();
  auto* p = new std::string(100, 'x');
  delete p;
  EXPECT_GT(fullback::test::new_calls(), probe);
}

TEST(Allocations, EncodeAllocatesNothing) {
  CommandSet c;
  c.body = Dash{73.442, -12};
  c.turn_neck = TurnNeck{10};
  c.change_view = ChangeView{ViewWidth::Wide, std::nullopt};
  c.attention = AttentionTo{true, 5};
  c.say = Say{FixedText<128>("R-e7ytG>Pf")};
  std::array<char, 512> buf{};
  const long before = fullback::test::new_calls();
  std::size_t bytes = 0;
  for (int i = 0; i < 1000; ++i) {
    c.body = Turn{(i % 900) * 0.4 - 180};
    const EncodeResult r = encode_commands(c, CommandLimits{}, buf, true);
    ASSERT_TRUE(r.ok);
    bytes += r.size;
  }
  EXPECT_EQ(fullback::test::new_calls() - before, 0);
  EXPECT_GT(bytes, 0u);
}

}  // namespace
}  // namespace fullback::protocol

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
