#include <gtest/gtest.h>

#include <random>

#include <fullback/sim/server/command_parser.h>
#include <fullback/sim/server/init_parser.h>

#include "fixture_util.h"

namespace fullback::sim::server {
namespace {

ParsedDatagram parse(std::string_view text, bool nul = true) {
  std::string d(text);
  if (nul) d.push_back('\0');
  ParsedDatagram out;
  parse_player_datagram(d, CommandParserOptions{}, out);
  return out;
}

TEST(CommandParser, EveryRecordedClientDatagramParses) {
  const auto lines = testing::read_transcript("match_send.txt");
  ASSERT_GT(lines.size(), 1000u);
  std::size_t commands = 0, with_done = 0, checked = 0;
  for (const auto& l : lines) {
    if (l.text.rfind("(init", 0) == 0) continue;
    const auto p = parse(l.text);
    ++checked;
    EXPECT_FALSE(p.illegal) << l.text;
    EXPECT_FALSE(p.not_null_terminated);
    EXPECT_FALSE(p.say_too_long) << l.text;
    EXPECT_GT(p.count, 0u) << l.text;
    commands += p.count;
    // Each "(x" at depth 0 is one command.
    std::size_t expected = 0;
    int depth = 0;
    bool quote = false;
    for (char c : l.text) {
      if (c == '"') quote = !quote;
      if (quote) continue;
      if (c == '(' && depth++ == 0) ++expected;
      if (c == ')') --depth;
    }
    EXPECT_EQ(p.count, expected) << l.text;
    if (l.text.find("(done)") != std::string::npos) {
      ++with_done;
      bool done = false;  // helios puts (done) before its (say ...) in the same datagram
      for (std::size_t k = 0; k < p.count; ++k) done = done || std::holds_alternative<DoneCmd>(p.commands[k]);
      EXPECT_TRUE(done) << l.text;
    }
  }
  EXPECT_GT(checked, 1000u);
  EXPECT_GT(with_done, 500u);
  EXPECT_GT(commands, checked);
}

TEST(CommandParser, TypedValues) {
  auto p = parse("(dash 100 45)(turn_neck -30.5)(say \"RP).Xx<.NR\")(attentionto our 11)(change_view wide)(done)");
  ASSERT_FALSE(p.illegal);
  ASSERT_EQ(p.count, 6u);
  const auto& d = std::get<Dash>(p.commands[0]);
  EXPECT_DOUBLE_EQ(d.power, 100);
  EXPECT_DOUBLE_EQ(d.dir, 45);
  EXPECT_DOUBLE_EQ(std::get<TurnNeck>(p.commands[1]).moment, -30.5);
  EXPECT_EQ(std::get<Say>(p.commands[2]).message.view(), "RP).Xx<.NR");
  const auto& a = std::get<AttentionToCmd>(p.commands[3]);
  EXPECT_EQ(a.team.kind, TeamRef::Kind::Our);
  EXPECT_EQ(a.unum, 11);
  EXPECT_EQ(std::get<ChangeView>(p.commands[4]).width, ViewWidth::Wide);
  EXPECT_FALSE(std::get<ChangeView>(p.commands[4]).quality.has_value());

  p = parse("(dash 50)");
  ASSERT_EQ(p.count, 1u);
  EXPECT_DOUBLE_EQ(std::get<Dash>(p.commands[0]).dir, 0);
  p = parse("(kick 10 0)(dash (l 100 0) (r 50 -30))");
  ASSERT_EQ(p.count, 2u);
  const auto& bd = std::get<BipedalDash>(p.commands[1]);
  ASSERT_TRUE(bd.left && bd.right);
  EXPECT_DOUBLE_EQ(bd.right->power, 50);
  EXPECT_DOUBLE_EQ(bd.right->dir, -30);
  p = parse("(dash (r 20 10))");
  ASSERT_EQ(p.count, 1u);
  EXPECT_FALSE(std::get<BipedalDash>(p.commands[0]).left.has_value());
  p = parse("(dash (r 20 10)(l 30 0))");
  ASSERT_EQ(p.count, 1u);
  EXPECT_DOUBLE_EQ(std::get<BipedalDash>(p.commands[0]).left->power, 30);
  p = parse("(tackle 30 on)(catch -45)(move -10 5.5)(pointto 10 20)(pointto off)(change_focus 10 0)");
  ASSERT_EQ(p.count, 6u);
  EXPECT_EQ(std::get<Tackle>(p.commands[0]).foul, std::optional<bool>(true));
  EXPECT_DOUBLE_EQ(std::get<Move>(p.commands[2]).y, 5.5);
  EXPECT_TRUE(std::holds_alternative<PointToOff>(p.commands[4]));
  p = parse("(clang (ver 7 8))(score)(sense_body)(synch_see)(gaussian_see)(compression 1)(bye)");
  ASSERT_EQ(p.count, 7u);
  EXPECT_EQ(std::get<ClangVer>(p.commands[0]).max, 8);
  EXPECT_TRUE(std::holds_alternative<ByeCmd>(p.commands[6]));
}

TEST(CommandParser, EarForms) {
  auto p = parse("(ear (off opp))(ear (on our complete))(ear (on opp partial))(ear (on))(ear (off TeamB p))");
  ASSERT_FALSE(p.illegal);
  ASSERT_EQ(p.count, 5u);
  auto e = std::get<EarCmd>(p.commands[0]);
  EXPECT_FALSE(e.on);
  EXPECT_EQ(e.team.kind, TeamRef::Kind::Opp);
  EXPECT_TRUE(e.partial && e.complete);
  e = std::get<EarCmd>(p.commands[1]);
  EXPECT_TRUE(e.complete);
  EXPECT_FALSE(e.partial);
  e = std::get<EarCmd>(p.commands[3]);
  EXPECT_EQ(e.team.kind, TeamRef::Kind::Any);
  EXPECT_TRUE(e.partial && e.complete);
  e = std::get<EarCmd>(p.commands[4]);
  EXPECT_EQ(e.team.kind, TeamRef::Kind::Name);
  EXPECT_EQ(e.team.name.view(), "TeamB");
  EXPECT_TRUE(e.partial);
  EXPECT_FALSE(e.complete);
}

TEST(CommandParser, RecordedIllegalFormsAreRejected) {
  // Every datagram the real server answered with (error illegal_command_form).
  const auto lines = testing::read_transcript("v19_errors_and_replies.txt");
  int rejected = 0;
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
    if (!lines[i].sent || lines[i + 1].sent || lines[i + 1].text != "(error illegal_command_form)") continue;
    const auto p = parse(lines[i].text);
    EXPECT_TRUE(p.illegal) << lines[i].text;
    ++rejected;
  }
  EXPECT_GE(rejected, 12);
  // Valid lines of the same transcript parse.
  for (const auto* ok : {"(ear (off opp))", "(ear (on our complete))", "(attentionto off)", "(change_focus 10 0)",
                         "(say \"hello\")", "(move -10 -10)", "(catch 0)"})
    EXPECT_FALSE(parse(ok).illegal) << ok;
}

TEST(CommandParser, EarlierCommandsSurviveAnIllegalOne) {
  const auto p = parse("(turn 30)(bogus)(turn 10)");
  EXPECT_TRUE(p.illegal);
  ASSERT_EQ(p.count, 1u);
  EXPECT_DOUBLE_EQ(std::get<Turn>(p.commands[0]).moment, 30);
}

TEST(CommandParser, NullTerminationAndNumbers) {
  auto p = parse("(turn 10)", false);
  EXPECT_TRUE(p.not_null_terminated);
  ASSERT_EQ(p.count, 1u);
  EXPECT_FALSE(parse("(turn 10)").not_null_terminated);
  EXPECT_FALSE(parse("(turn .5)").illegal);
  EXPECT_FALSE(parse("(turn 1e2)").illegal);
  EXPECT_DOUBLE_EQ(std::get<Turn>(parse("(turn 1.5e1)").commands[0]).moment, 15);
  EXPECT_DOUBLE_EQ(std::get<Turn>(parse("(turn +5)").commands[0]).moment, 5);
  EXPECT_TRUE(parse("(turn 5.)").illegal);
  EXPECT_TRUE(parse("(turn 1e)").illegal);
  EXPECT_TRUE(parse("(turn 30 40)").illegal);
  EXPECT_TRUE(parse("(change_view big)").illegal);
}

TEST(CommandParser, SayRules) {
  auto p = parse("(say abc)");
  ASSERT_EQ(p.count, 1u);
  EXPECT_EQ(std::get<Say>(p.commands[0]).message.view(), "abc");
  // Unquoted: the message runs to the last ')', swallowing what follows.
  p = parse("(say abc)(turn 1)");
  EXPECT_EQ(p.count, 0u);
  EXPECT_TRUE(p.say_too_long);
  p = parse("(say \"0123456789A\")(turn 1)");  // 11 chars > say_msg_size: dropped silently
  EXPECT_TRUE(p.say_too_long);
  EXPECT_FALSE(p.illegal);
  ASSERT_EQ(p.count, 1u);
  EXPECT_TRUE(std::holds_alternative<Turn>(p.commands[0]));
  EXPECT_TRUE(parse("(say \"a,b\")").illegal);
  EXPECT_TRUE(parse("(say \"\")").illegal);
  EXPECT_TRUE(is_say_char(' '));
  EXPECT_FALSE(is_say_char('"'));
}

}  // namespace
}  // namespace fullback::sim::server

namespace fullback::sim::server {
namespace {

TEST(CommandParser, MutatedDatagramsNeverBreakIt) {
  // Bad input must give "illegal" or fewer commands, never a crash or an out-of-range count.
  const auto lines = testing::read_transcript("match_send.txt");
  std::mt19937 rng(11);
  ParsedDatagram out;
  std::size_t illegal = 0, total = 0;
  for (std::size_t i = 0; i < lines.size(); i += 3) {
    const std::string& d = lines[i].text;
    if (d.size() < 2) continue;
    for (int m = 0; m < 4; ++m) {
      // Mutate through a byte vector (GCC 12 warns falsely on small std::string edits).
      std::vector<char> v(d.size() + 1, '\0');
      std::copy(d.begin(), d.end(), v.begin());
      v.pop_back();
      const int kind = static_cast<int>(rng() % 4);
      const std::size_t pos = rng() % v.size();
      if (kind == 0) v[pos] = static_cast<char>(rng() % 256);
      else if (kind == 1) v.resize(pos);
      else if (kind == 2) v.insert(v.begin() + static_cast<long>(pos), "()\" \0"[rng() % 5]);
      else v.insert(v.end(), d.begin() + static_cast<long>(std::min(pos, d.size())), d.end());
      const std::string_view x(v.data(), v.size());
      parse_player_datagram(x, CommandParserOptions{}, out);
      ASSERT_LE(out.count, ParsedDatagram::kMaxCommands);
      illegal += out.illegal ? 1 : 0;
      ++total;
      (void)parse_player_init(x);
      (void)parse_coach_init(x);
      (void)parse_trainer_init(x);
    }
  }
  EXPECT_GT(total, 2000u);
  EXPECT_GT(illegal, total / 10);  // mutations do get rejected
  std::string huge(20000, '(');
  parse_player_datagram(huge, CommandParserOptions{}, out);
  EXPECT_TRUE(out.illegal);
  std::string many;
  for (int i = 0; i < 100; ++i) many.append("(turn 1)", 8);
  parse_player_datagram(many, CommandParserOptions{}, out);
  EXPECT_TRUE(out.illegal);  // more commands than one datagram may carry
  EXPECT_EQ(out.count, ParsedDatagram::kMaxCommands);
}

}  // namespace
}  // namespace fullback::sim::server
