#pragma once
// Test helpers: recorded coach transcripts (tests/data/coach) fed through the protocol decoder.
#include <fstream>
#include <string>
#include <vector>

#include <fullback/coach/type_profile.h>
#include <fullback/protocol/decoder.h>

namespace fullback::coach::test {

struct Line {
  bool from_server = true;
  std::string text;
};

inline std::string data_path(const std::string& name) { return std::string(FULLBACK_COACH_TEST_DATA) + "/" + name; }

/// The recv/send lines of a transcript (hex lines skipped: none of them matter here).
inline std::vector<Line> read_lines(const std::string& name) {
  std::ifstream in(data_path(name));
  std::vector<Line> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("recv ", 0) == 0) out.push_back({true, line.substr(5)});
    else if (line.rfind("send ", 0) == 0) out.push_back({false, line.substr(5)});
  }
  return out;
}

/// The server, player and type parameters a transcript's client received.
struct RecordedTypes {
  ServerParams server;
  PlayerParams player;
  std::vector<PlayerType> types;
  std::vector<TypeProfile> profiles;
};

inline RecordedTypes recorded_types(const std::string& name) {
  protocol::Decoder d;
  RecordedTypes r;
  for (const auto& l : read_lines(name)) {
    if (!l.from_server) continue;
    switch (d.decode(l.text)) {
      case protocol::MessageType::ServerParam: r.server = d.server_params(); break;
      case protocol::MessageType::PlayerParam: r.player = d.player_params(); break;
      case protocol::MessageType::PlayerTypeMsg: r.types.push_back(d.player_type()); break;
      default: break;
    }
  }
  for (const auto& t : r.types) r.profiles.push_back(profile_type(t, r.server));
  return r;
}

}  // namespace fullback::coach::test
