#include <fullback/wm_accuracy/transcript.h>

#include <fstream>
#include <sstream>

#include <fullback/protocol/decoder.h>
#include <fullback/protocol/sexp_tokenizer.h>
#include <fullback/wm_accuracy/sent_commands.h>

namespace fullback::wm_accuracy {
namespace {

// (init TEAM (version V) [(goalie)])
void parse_init_command(std::string_view msg, Transcript& t) {
  protocol::SexpTokenizer tz(msg);
  std::string_view team;
  if (!tz.open() || !tz.keyword("init") || !tz.text(team)) return;
  t.team_name.assign(team);
  if (msg.find("(goalie)") != std::string_view::npos) t.goalie = true;
}

}  // namespace

std::unique_ptr<Transcript> load_transcript(const std::string& path, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot open transcript '" + path + "'";
    return nullptr;
  }
  auto t = std::make_unique<Transcript>();
  std::ostringstream ss;
  ss << in.rdbuf();
  t->text = ss.str();
  // Count cycles first so the vector never reallocates while messages are decoded into it.
  std::size_t sb_count = 0;
  for (std::size_t p = t->text.find("recv (sense_body"); p != std::string::npos; p = t->text.find("recv (sense_body", p + 1)) ++sb_count;
  t->cycles.reserve(sb_count + 1);

  protocol::Decoder dec;
  CommandSet pending;
  std::vector<protocol::ChangePlayerTypeMessage> pending_types;
  std::vector<protocol::HearMessage> early_hears;
  bool have_init = false;
  std::string_view all(t->text);
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < all.size()) {
    std::size_t eol = all.find('\n', pos);
    if (eol == std::string_view::npos) eol = all.size();
    const std::string_view line = all.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (line.size() < 5) continue;
    if (line.substr(0, 5) == "send ") {
      const std::string_view msg = line.substr(5);
      if (msg.substr(0, 5) == "(init") parse_init_command(msg, *t);
      else parse_sent_commands(msg, pending);
      continue;
    }
    if (line.substr(0, 5) != "recv ") continue;
    const std::string_view msg = line.substr(5);
    const protocol::MessageType type = dec.decode(msg);
    switch (type) {
      case protocol::MessageType::Init:
        t->side = dec.init().side;
        t->unum = dec.init().unum;
        have_init = true;
        break;
      case protocol::MessageType::ServerParam: t->params.server = dec.server_params(); break;
      case protocol::MessageType::PlayerParam: t->params.player = dec.player_params(); break;
      case protocol::MessageType::PlayerTypeMsg: {
        const PlayerType& pt = dec.player_type();
        if (pt.id >= 0 && pt.id < kMaxPlayerTypes) {
          t->params.types[static_cast<std::size_t>(pt.id)] = pt;
          if (pt.id + 1 > t->params.type_count) t->params.type_count = pt.id + 1;
        }
        break;
      }
      case protocol::MessageType::SenseBody: {
        CycleInput& c = t->cycles.emplace_back();
        c.sense_body = dec.sense_body();
        c.last_sent = pending;
        pending = CommandSet{};
        c.type_changes.swap(pending_types);
        if (t->cycles.size() == 1) c.hears.swap(early_hears);
        break;
      }
      case protocol::MessageType::See:
        if (!t->cycles.empty()) {
          t->cycles.back().has_see = true;
          t->cycles.back().see = dec.see();
        }
        break;
      case protocol::MessageType::Fullstate:
        if (!t->cycles.empty()) {
          t->cycles.back().has_fullstate = true;
          t->cycles.back().fullstate = dec.fullstate();
        }
        break;
      case protocol::MessageType::Hear:
        if (t->cycles.empty()) early_hears.push_back(dec.hear());
        else t->cycles.back().hears.push_back(dec.hear());
        break;
      case protocol::MessageType::ChangePlayerType: pending_types.push_back(dec.change_player_type()); break;
      case protocol::MessageType::Malformed: ++t->decode_errors; break;
      default: break;
    }
  }
  if (!have_init) {
    error = "transcript '" + path + "' has no (init ...) reply (read " + std::to_string(line_no) + " lines)";
    return nullptr;
  }
  return t;
}

}  // namespace fullback::wm_accuracy
