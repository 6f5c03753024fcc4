#pragma once
// Test helper: reads recorded transcripts (one datagram per line: "recv <msg>", "send <msg>",
// or "recvx/sendx <hex>" for datagrams with CR/LF/NUL inside) from tests/data.
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fullback::protocol::test {

struct Datagram {
  bool from_server = true;  ///< recv / recvx
  bool hex = false;         ///< recvx / sendx (already decoded into text)
  std::string text;
  int line = 0;
};

inline std::string data_path(const std::string& rel) { return std::string(FULLBACK_TEST_DATA_DIR) + "/" + rel; }

inline std::string unhex(const std::string& h) {
  std::string out;
  for (std::size_t i = 0; i + 1 < h.size(); i += 2) out.push_back(static_cast<char>(std::stoi(h.substr(i, 2), nullptr, 16)));
  return out;
}

/// Every datagram of a transcript; an empty vector if the file cannot be read.
inline std::vector<Datagram> read_transcript(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<Datagram> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto sp = line.find(' ');
    if (sp == std::string::npos) continue;
    const std::string kind = line.substr(0, sp);
    Datagram d;
    d.line = n;
    d.from_server = kind == "recv" || kind == "recvx";
    d.hex = kind == "recvx" || kind == "sendx";
    if (kind != "recv" && kind != "send" && !d.hex) continue;
    d.text = d.hex ? unhex(line.substr(sp + 1)) : line.substr(sp + 1);
    out.push_back(std::move(d));
  }
  return out;
}

inline std::vector<std::string> transcript_files() {
  std::vector<std::string> files;
  std::ifstream idx(data_path("protocol/INDEX.tsv"));
  std::string line;
  while (std::getline(idx, line)) {
    const auto tab = line.find('\t');
    if (tab != std::string::npos) files.push_back("protocol/" + line.substr(0, tab));
  }
  for (const char* m : {"match_normal_nofullstate_l10.txt", "match_synch_fullstate_coach_l.txt",
                        "match_synch_fullstate_l10.txt", "match_synch_fullstate_l1_goalie.txt",
                        "match_synch_nofullstate_l10.txt"})
    files.push_back(std::string("protocol/") + m);
  return files;
}

}  // namespace fullback::protocol::test
