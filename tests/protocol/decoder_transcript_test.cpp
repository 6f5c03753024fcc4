// Every datagram the server sent in the recorded transcripts must decode, and each message
// type a player, goalie or coach receives must show up.
#include <gtest/gtest.h>

#include <array>
#include <map>

#include <fullback/protocol/decoder.h>

#include "transcript.h"

namespace fullback::protocol {
namespace {

using test::Datagram;

constexpr std::size_t idx(MessageType t) { return static_cast<std::size_t>(t); }

struct Totals {
  std::array<int, idx(MessageType::Count_)> by_type{};
  std::map<HearMessage::Sender, int> hear_senders;
  int hear_partial = 0, hear_with_play_mode = 0, hear_with_team = 0;
  int compressed = 0;
  int see_close = 0, see_pointing = 0, see_tackling = 0, see_kicking = 0, see_goalie = 0, see_lines = 0;
  int fs_kicking = 0, fs_tackling = 0, fs_charged = 0, fs_goalie = 0;
  int datagrams = 0;
};

void decode_file(const std::string& file, Totals& t) {
  const std::vector<Datagram> dgs = test::read_transcript(test::data_path(file));
  ASSERT_FALSE(dgs.empty()) << file;
  Decoder dec;
  for (const Datagram& d : dgs) {
    if (!d.from_server) continue;
    ++t.datagrams;
    const MessageType type = dec.decode(d.text);
    if (d.hex && !d.text.empty() && d.text[0] != '(') {
      // zlib-compressed datagram after (compression 1): binary, must be rejected cleanly.
      EXPECT_EQ(type, MessageType::Malformed) << file << ":" << d.line;
      ++t.compressed;
      continue;
    }
    ASSERT_NE(type, MessageType::Malformed) << file << ":" << d.line << ": " << dec.last_error() << "\n" << d.text;
    if (type == MessageType::Unknown) {
      // The only message we do not model: the coach's clang version notices.
      EXPECT_EQ(d.text.rfind("(clang ", 0), 0u) << file << ":" << d.line << ": " << d.text;
    }
    ++t.by_type[idx(type)];
    if (type == MessageType::Hear) {
      const HearMessage& h = dec.hear();
      ++t.hear_senders[h.sender];
      t.hear_partial += h.partial;
      t.hear_with_play_mode += h.has_play_mode;
      t.hear_with_team += !h.team.empty();
    } else if (type == MessageType::See) {
      const SeeMessage& s = dec.see();
      for (int i = 0; i < s.landmark_count; ++i) t.see_close += s.landmarks[i].close;
      for (int i = 0; i < s.player_count; ++i) {
        const SeenPlayer& p = s.players[i];
        t.see_close += p.close;
        t.see_pointing += p.pointing;
        t.see_tackling += p.tackling;
        t.see_kicking += p.kicking;
        t.see_goalie += p.goalie;
      }
      t.see_lines += s.line_count;
    } else if (type == MessageType::Fullstate) {
      const FullstateMessage& f = dec.fullstate();
      for (int i = 0; i < f.player_count; ++i) {
        t.fs_kicking += f.players[i].kicking;
        t.fs_tackling += f.players[i].tackling;
        t.fs_charged += f.players[i].charged;
        t.fs_goalie += f.players[i].goalie;
      }
    }
  }
  // Every parameter the server sent is one the sdk tables know.
  EXPECT_EQ(dec.stats().param_errors, 0u) << file;
}

TEST(DecoderTranscripts, EveryServerDatagramDecodes) {
  Totals t;
  const auto files = test::transcript_files();
  ASSERT_GE(files.size(), 47u);
  for (const std::string& f : files) decode_file(f, t);
  ASSERT_GT(t.datagrams, 1500);
  for (MessageType m : {MessageType::Init, MessageType::Reconnect, MessageType::Error, MessageType::Warning,
                        MessageType::Ok, MessageType::ServerParam, MessageType::PlayerParam,
                        MessageType::PlayerTypeMsg, MessageType::See, MessageType::SenseBody, MessageType::Hear,
                        MessageType::Fullstate, MessageType::ChangePlayerType, MessageType::Think,
                        MessageType::Score, MessageType::SeeGlobal})
    EXPECT_GT(t.by_type[idx(m)], 0) << "no message of type " << static_cast<int>(m);
  EXPECT_EQ(t.by_type[idx(MessageType::Malformed)], 0);
  // 2 files x (after "(compression 1)") compressed datagrams.
  EXPECT_GT(t.compressed, 0);
  using S = HearMessage::Sender;
  for (S s : {S::Referee, S::Self, S::Teammate, S::OnlineCoachLeft, S::Unknown})
    EXPECT_GT(t.hear_senders[s], 0) << "no hear from sender " << static_cast<int>(s);
  EXPECT_GT(t.hear_with_play_mode, 0);
  EXPECT_GT(t.hear_with_team, 0);
  EXPECT_GT(t.see_close, 0);
  EXPECT_GT(t.see_tackling + t.see_kicking, 0);
  EXPECT_GT(t.see_goalie, 0);
  EXPECT_GT(t.see_lines, 0);
  EXPECT_GT(t.fs_kicking, 0);
  EXPECT_GT(t.fs_tackling, 0);
  EXPECT_GT(t.fs_charged, 0);
  EXPECT_GT(t.fs_goalie, 0);
}

TEST(DecoderTranscripts, BenchInputDecodes) {
  const std::string path = test::data_path("bench/parse_input.txt");
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in.good()) << path;
  Decoder dec;
  std::string line;
  std::map<MessageType, int> n;
  while (std::getline(in, line)) {
    const MessageType t = dec.decode(line);
    ASSERT_NE(t, MessageType::Malformed) << dec.last_error();
    ++n[t];
  }
  EXPECT_EQ(n[MessageType::See], 500);
  EXPECT_EQ(n[MessageType::SenseBody], 500);
  EXPECT_EQ(n[MessageType::Fullstate], 500);
}

}  // namespace
}  // namespace fullback::protocol
