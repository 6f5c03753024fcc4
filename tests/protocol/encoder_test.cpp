#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include <fullback/protocol/encoder.h>
#include <fullback/protocol/sexp_tokenizer.h>

#include "transcript.h"

namespace fullback::protocol {
namespace {

std::string enc(const CommandSet& c, bool done = false, const CommandLimits& l = {}) {
  std::array<char, 512> buf{};
  const EncodeResult r = encode_commands(c, l, buf, done);
  if (!r.ok) return "ERROR: " + std::string(r.error);
  return std::string(buf.data(), r.size);
}

std::string enc(EncodeResult (*f)(std::span<char>)) {
  std::array<char, 64> buf{};
  const EncodeResult r = f(buf);
  return r.ok ? std::string(buf.data(), r.size) : "ERROR";
}

TEST(Encoder, BodyCommands) {
  CommandSet c;
  c.body = Dash{100, 0};
  EXPECT_EQ(enc(c), "(dash 100)");
  c.body = Dash{73.442, -12};
  EXPECT_EQ(enc(c), "(dash 73.442 -12)");
  c.body = BipedalDash{LegCommand{100, 0}, LegCommand{50, -30.5}};
  EXPECT_EQ(enc(c), "(dash (l 100 0) (r 50 -30.5))");
  c.body = BipedalDash{std::nullopt, LegCommand{80, 10}};
  EXPECT_EQ(enc(c), "(dash (r 80 10))");
  c.body = Turn{-4.97033};
  EXPECT_EQ(enc(c), "(turn -4.97033)");
  c.body = Turn{1.0 / 3.0};
  EXPECT_EQ(enc(c), "(turn 0.333333)");
  c.body = Turn{-0.0};
  EXPECT_EQ(enc(c), "(turn -0)");  // as iostreams (and helios) print it
  c.body = Kick{100, 1.5e-5};
  EXPECT_EQ(enc(c), "(kick 100 1.5e-05)");
  c.body = Tackle{30, std::nullopt};
  EXPECT_EQ(enc(c), "(tackle 30)");
  c.body = Tackle{30, true};
  EXPECT_EQ(enc(c), "(tackle 30 on)");
  c.body = Tackle{-30, false};
  EXPECT_EQ(enc(c), "(tackle -30 off)");
  c.body = Catch{-45};
  EXPECT_EQ(enc(c), "(catch -45)");
  c.body = Move{-10.5, 3};
  EXPECT_EQ(enc(c), "(move -10.5 3)");
}

TEST(Encoder, OtherCommandsInHeliosOrder) {
  CommandSet c;
  c.body = Kick{50, 10};
  c.leg_dash_after_kick = BipedalDash{LegCommand{100, 0}, LegCommand{50, 0}};
  c.turn_neck = TurnNeck{-30};
  c.change_view = ChangeView{ViewWidth::Wide, ViewQuality::High};
  c.change_focus = ChangeFocus{10, -5};
  c.arm = PointTo{10, 20};
  c.attention = AttentionTo{false, 7};
  c.say = Say{FixedText<128>("hi (x)")};
  EXPECT_EQ(enc(c), "(kick 50 10)(dash (l 100 0) (r 50 0))(turn_neck -30)(change_view wide high)"
                    "(change_focus 10 -5)(pointto 10 20)(attentionto opp 7)(say \"hi (x)\")");
  EXPECT_EQ(enc(c, true), "(kick 50 10)(dash (l 100 0) (r 50 0))(turn_neck -30)(change_view wide high)"
                          "(change_focus 10 -5)(pointto 10 20)(attentionto opp 7)(done)(say \"hi (x)\")");
  CommandSet d;
  d.arm = PointToOff{};
  d.attention = AttentionToOff{};
  d.change_view = ChangeView{ViewWidth::Narrow, std::nullopt};
  EXPECT_EQ(enc(d), "(change_view narrow)(pointto off)(attentionto off)");
  EXPECT_EQ(enc(CommandSet{}), "");
  EXPECT_EQ(enc(CommandSet{}, true), "(done)");
}

TEST(Encoder, RangeChecksRejectWithAReason) {
  const auto rejected = [](const CommandSet& c, std::string_view what) {
    std::array<char, 256> buf{};
    const EncodeResult r = encode_commands(c, CommandLimits{}, buf);
    EXPECT_FALSE(r.ok) << what;
    EXPECT_EQ(r.size, 0u);
    EXPECT_NE(r.error.find(what), std::string_view::npos) << r.error;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CommandSet c;
  c.body = Dash{101, 0}; rejected(c, "dash");
  c.body = Dash{-1, 0}; rejected(c, "dash");  // min_dash_power = 0 in v19
  c.body = Dash{50, 181}; rejected(c, "dash");
  c.body = Dash{nan, 0}; rejected(c, "dash");
  c.body = BipedalDash{}; rejected(c, "dash");
  c.body = BipedalDash{LegCommand{120, 0}, std::nullopt}; rejected(c, "dash");
  c.body = Turn{180.5}; rejected(c, "turn");
  c.body = Kick{100.1, 0}; rejected(c, "kick");
  c.body = Kick{50, -181}; rejected(c, "kick");
  c.body = Tackle{std::numeric_limits<double>::infinity(), std::nullopt}; rejected(c, "tackle");
  c.body = Catch{91}; rejected(c, "catch");
  c.body = Move{nan, 0}; rejected(c, "move");
  c.body = Turn{10};
  c.leg_dash_after_kick = BipedalDash{LegCommand{100, 0}, std::nullopt};
  rejected(c, "kick or catch");
  c.leg_dash_after_kick.reset();
  c.turn_neck = TurnNeck{-181}; rejected(c, "turn_neck");
  c.turn_neck.reset();
  c.change_focus = ChangeFocus{nan, 0}; rejected(c, "change_focus");
  c.change_focus.reset();
  c.arm = PointTo{-1, 0}; rejected(c, "pointto");
  c.arm = std::monostate{};
  c.attention = AttentionTo{true, 12}; rejected(c, "attentionto");
  c.attention = AttentionTo{true, 0}; rejected(c, "attentionto");
  c.attention = std::monostate{};
  c.say = Say{FixedText<128>("12345678901")}; rejected(c, "say_msg_size");
  c.say = Say{FixedText<128>("bad\"quote")}; rejected(c, "illegal character");
  c.say = Say{FixedText<128>("a,b")}; rejected(c, "illegal character");
  c.say = Say{FixedText<128>("")}; rejected(c, "empty");
  // Limits come from server_param.
  CommandLimits wide;
  wide.min_dash_power = -100;
  CommandSet back;
  back.body = Dash{-100, 0};
  EXPECT_EQ(enc(back, false, wide), "(dash -100)");
  CommandLimits longer;
  longer.say_msg_size = 20;
  CommandSet s;
  s.say = Say{FixedText<128>("12345678901")};
  EXPECT_EQ(enc(s, false, longer), "(say \"12345678901\")");
}

TEST(Encoder, SmallBufferFailsCleanly) {
  CommandSet c;
  c.body = Dash{73.442, -12};
  c.turn_neck = TurnNeck{10};
  std::array<char, 64> big{};
  const std::size_t need = encode_commands(c, CommandLimits{}, big).size;
  ASSERT_EQ(need, std::string_view("(dash 73.442 -12)(turn_neck 10)").size());
  for (std::size_t n = 0; n < need; ++n) {
    std::array<char, 64> buf{};
    buf.fill('#');
    const EncodeResult r = encode_commands(c, CommandLimits{}, std::span<char>(buf.data(), n));
    EXPECT_FALSE(r.ok) << n;
    EXPECT_EQ(buf[n], '#') << "wrote past the buffer at " << n;
  }
  EXPECT_TRUE(encode_commands(c, CommandLimits{}, std::span<char>(big.data(), need)).ok);
}

TEST(Encoder, ConnectionCommands) {
  std::array<char, 128> b{};
  auto str = [&](EncodeResult r) { return r.ok ? std::string(b.data(), r.size) : "ERROR: " + std::string(r.error); };
  EXPECT_EQ(str(encode_init("HeliosL", 18, false, b)), "(init HeliosL (version 18))");
  EXPECT_EQ(str(encode_init("HeliosL", 18, true, b)), "(init HeliosL (version 18) (goalie))");
  EXPECT_EQ(str(encode_init("ProtoL", 19.5, false, b)), "(init ProtoL (version 19.5))");
  EXPECT_EQ(str(encode_coach_init("HeliosL", 18, b)), "(init HeliosL (version 18))");
  EXPECT_EQ(str(encode_trainer_init(19, b)), "(init (version 19))");
  EXPECT_EQ(str(encode_reconnect("ProtoL", 1, b)), "(reconnect ProtoL 1)");
  EXPECT_EQ(str(encode_compression(1, b)), "(compression 1)");
  EXPECT_EQ(str(encode_ear(true, "our", "complete", b)), "(ear (on our complete))");
  EXPECT_EQ(str(encode_ear(false, "opp", "", b)), "(ear (off opp))");
  EXPECT_EQ(str(encode_ear(true, "", "", b)), "(ear (on))");
  EXPECT_EQ(enc(&encode_bye), "(bye)");
  EXPECT_EQ(enc(&encode_done), "(done)");
  EXPECT_EQ(enc(&encode_synch_see), "(synch_see)");
  EXPECT_FALSE(encode_init("AVeryVeryLongTeamName", 19, false, b).ok);
  EXPECT_FALSE(encode_init("", 19, false, b).ok);
  EXPECT_FALSE(encode_init("bad name", 19, false, b).ok);
  EXPECT_FALSE(encode_init("ProtoL", std::nan(""), false, b).ok);
  EXPECT_FALSE(encode_reconnect("ProtoL", 12, b).ok);
  EXPECT_FALSE(encode_compression(10, b).ok);
  EXPECT_FALSE(encode_ear(true, "our", "sometimes", b).ok);
  EXPECT_FALSE(encode_ear(true, "a(b", "", b).ok);
}

// ---- re-encoding recorded client datagrams -------------------------------------------------
// A small client-command parser, local to this test: turns a recorded "send" datagram into
// what the encoder takes, so the encoder's output can be compared byte for byte.
enum class Kind { Commands, Init, TrainerInit, Reconnect, Bye, Ear, Compression, SynchSee, NotExpressible };
struct Parsed {
  Kind kind = Kind::NotExpressible;
  CommandSet cmds;
  bool done = false;
  std::string team;
  double version = 0;
  bool goalie = false;
  int number = 0;
  bool on = false;
  std::string mode;
};

bool parse_leg(SexpTokenizer& t, BipedalDash& d) {
  std::string_view side;
  LegCommand leg;
  if (!t.open() || !t.atom(side) || !t.number(leg.power) || !t.number(leg.dir) || !t.close()) return false;
  if (side == "l") d.left = leg;
  else if (side == "r") d.right = leg;
  else return false;
  return true;
}

Parsed parse_send(std::string_view text) {
  Parsed p;
  SexpTokenizer t(text);
  CommandSet& c = p.cmds;
  const Parsed bad;
  bool any = false;
  while (!t.at_end()) {
    std::string_view name;
    if (!t.open() || !t.atom(name)) return bad;
    any = true;
    const bool has_body = c.has_body();
    if (name == "dash") {
      if (t.peek_open()) {
        BipedalDash b;
        while (t.peek_open())
          if (!parse_leg(t, b)) return bad;
        if (!has_body) c.body = b;
        else if (std::holds_alternative<Kick>(c.body) || std::holds_alternative<Catch>(c.body)) c.leg_dash_after_kick = b;
        else return bad;
      } else {
        Dash d;
        if (!t.number(d.power) || has_body) return bad;
        if (t.number(d.dir) && d.dir == 0) return bad;  // "(dash P 0)" is sent as "(dash P)"
        c.body = d;
      }
    } else if (name == "turn" || name == "catch") {
      double v;
      if (!t.number(v) || has_body) return bad;
      if (name == "turn") c.body = Turn{v};
      else c.body = Catch{v};
    } else if (name == "kick") {
      Kick k;
      if (!t.number(k.power) || !t.number(k.dir) || has_body) return bad;
      c.body = k;
    } else if (name == "tackle") {
      Tackle k;
      if (!t.number(k.dir) || has_body) return bad;
      if (t.keyword("on")) k.foul = true;
      else if (t.keyword("off")) k.foul = false;
      c.body = k;
    } else if (name == "move") {
      Move m;
      if (!t.number(m.x) || !t.number(m.y) || has_body) return bad;
      c.body = m;
    } else if (name == "turn_neck") {
      TurnNeck n;
      if (!t.number(n.moment) || c.turn_neck) return bad;
      c.turn_neck = n;
    } else if (name == "change_view") {
      std::string_view w;
      if (!t.atom(w) || !parse_view_width(w)) return bad;
      ChangeView v{*parse_view_width(w), std::nullopt};
      if (t.keyword("high")) v.quality = ViewQuality::High;
      else if (t.keyword("low")) v.quality = ViewQuality::Low;
      c.change_view = v;
    } else if (name == "change_focus") {
      ChangeFocus f;
      if (!t.number(f.ddist) || !t.number(f.ddir)) return bad;
      c.change_focus = f;
    } else if (name == "say") {
      const Token s = t.next();
      if (s.kind != TokenKind::String) return bad;
      c.say = Say{FixedText<128>(s.text)};
    } else if (name == "pointto") {
      PointTo pt;
      if (t.keyword("off")) c.arm = PointToOff{};
      else if (t.number(pt.dist) && t.number(pt.dir)) c.arm = pt;
      else return bad;
    } else if (name == "attentionto") {
      std::string_view team;
      AttentionTo a;
      if (t.keyword("off")) c.attention = AttentionToOff{};
      else if (t.atom(team) && (team == "our" || team == "opp") && t.integer(a.unum)) {
        a.our_team = team == "our";
        c.attention = a;
      } else return bad;
    } else if (name == "done") {
      p.done = true;
    } else if (name == "init" || name == "reconnect" || name == "bye" || name == "ear" || name == "compression" ||
               name == "synch_see") {
      // Connection-level commands come alone in a datagram.
      if (any && (c.has_body() || p.done)) return bad;
      if (name == "init") {
        std::string_view team;
        if (t.peek_open()) p.kind = Kind::TrainerInit;
        else if (t.atom(team)) { p.kind = Kind::Init; p.team = team; }
        else return bad;
        if (!t.open() || !t.keyword("version") || !t.number(p.version) || !t.close()) return bad;
        if (t.peek_open()) {
          if (!t.open() || !t.keyword("goalie") || !t.close()) return bad;
          p.goalie = true;
        }
      } else if (name == "reconnect") {
        std::string_view team;
        if (!t.atom(team) || !t.integer(p.number)) return bad;
        p.kind = Kind::Reconnect;
        p.team = team;
      } else if (name == "bye") {
        p.kind = Kind::Bye;
      } else if (name == "synch_see") {
        p.kind = Kind::SynchSee;
      } else if (name == "compression") {
        if (!t.integer(p.number)) return bad;
        p.kind = Kind::Compression;
      } else {
        std::string_view onoff, a, b;
        if (!t.open() || !t.atom(onoff)) return bad;
        p.on = onoff == "on";
        if (t.atom(a)) {
          if (a == "partial" || a == "complete") p.mode = a;
          else { p.team = a; if (t.atom(b)) p.mode = b; }
        }
        if (!t.close()) return bad;
        p.kind = Kind::Ear;
      }
      if (!t.close() || !t.at_end()) return bad;
      return p;
    } else {
      return bad;
    }
    if (!t.close()) return bad;
  }
  if (!any) return bad;
  p.kind = Kind::Commands;
  return p;
}

std::string reencode(const Parsed& p) {
  std::array<char, 1024> b{};
  EncodeResult r;
  switch (p.kind) {
    case Kind::Commands: r = encode_commands(p.cmds, CommandLimits{}, b, p.done); break;
    case Kind::Init: r = encode_init(p.team, p.version, p.goalie, b); break;
    case Kind::TrainerInit: r = encode_trainer_init(p.version, b); break;
    case Kind::Reconnect: r = encode_reconnect(p.team, p.number, b); break;
    case Kind::Bye: r = encode_bye(b); break;
    case Kind::Ear: r = encode_ear(p.on, p.team, p.mode, b); break;
    case Kind::Compression: r = encode_compression(p.number, b); break;
    case Kind::SynchSee: r = encode_synch_see(b); break;
    case Kind::NotExpressible: return "NOT EXPRESSIBLE";
  }
  return r.ok ? std::string(b.data(), r.size) : "ERROR: " + std::string(r.error);
}

TEST(EncoderRecorded, SendLinesReencodeByteForByte) {
  int total = 0, expressible = 0, match_total = 0, match_expressible = 0, refused = 0;
  for (const std::string& file : test::transcript_files()) {
    const bool match = file.find("match_") != std::string::npos;
    const std::vector<test::Datagram> dgs = test::read_transcript(test::data_path(file));
    for (std::size_t i = 0; i < dgs.size(); ++i) {
      const test::Datagram& d = dgs[i];
      if (d.from_server || d.hex) continue;
      ++total;
      match_total += match;
      const Parsed p = parse_send(d.text);
      if (p.kind == Kind::NotExpressible) {
        // In a match only the coach's commands and clang are outside the player encoder.
        if (match) {
          EXPECT_TRUE(d.text.find("clang") != std::string::npos || d.text.find("freeform") != std::string::npos ||
                      d.text.find("change_player_type") != std::string::npos || d.text == "(eye on)")
              << file << ":" << d.line << ": " << d.text;
        }
        continue;
      }
      ++expressible;
      match_expressible += match;
      const std::string out = reencode(p);
      if (out.rfind("ERROR", 0) == 0) {
        // The encoder may only refuse what the server refused too.
        const std::string reply = i + 1 < dgs.size() && dgs[i + 1].from_server ? dgs[i + 1].text : "";
        EXPECT_EQ(reply.rfind("(error", 0), 0u) << file << ":" << d.line << ": " << out << " but the server took it";
        ++refused;
        continue;
      }
      EXPECT_EQ(out, d.text) << file << ":" << d.line;
    }
  }
  // Everything helios-base sends in a match is expressible; the protocol transcripts also
  // hold deliberately broken and trainer/coach-only commands.
  EXPECT_GT(match_total, 300);
  EXPECT_GT(match_expressible, match_total * 9 / 10);
  EXPECT_GT(expressible, total * 3 / 4);
  EXPECT_GT(refused, 0);  // e.g. the 21-character team name of *_init_errors.txt
}

}  // namespace
}  // namespace fullback::protocol
