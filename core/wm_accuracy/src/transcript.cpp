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

// Files what one received message says into the transcript: parameters, and the cycles with
// what was sent before each sense_body and heard or seen after it.
class ReceivedMessages {
 public:
  explicit ReceivedMessages(Transcript& t) : t_(t) {}
  CommandSet& pending() { return pending_; }
  bool have_init() const { return have_init_; }

  void add(std::string_view msg) {
    switch (dec_.decode(msg)) {
      case protocol::MessageType::Init:
        t_.side = dec_.init().side;
        t_.unum = dec_.init().unum;
        have_init_ = true;
        break;
      case protocol::MessageType::ServerParam: t_.params.server = dec_.server_params(); break;
      case protocol::MessageType::PlayerParam: t_.params.player = dec_.player_params(); break;
      case protocol::MessageType::PlayerTypeMsg: add_player_type(dec_.player_type()); break;
      case protocol::MessageType::SenseBody: add_cycle(); break;
      case protocol::MessageType::See:
        if (!t_.cycles.empty()) {
          t_.cycles.back().has_see = true;
          t_.cycles.back().see = dec_.see();
        }
        break;
      case protocol::MessageType::Fullstate:
        if (!t_.cycles.empty()) {
          t_.cycles.back().has_fullstate = true;
          t_.cycles.back().fullstate = dec_.fullstate();
        }
        break;
      case protocol::MessageType::Hear:
        if (t_.cycles.empty()) early_hears_.push_back(dec_.hear());
        else t_.cycles.back().hears.push_back(dec_.hear());
        break;
      case protocol::MessageType::ChangePlayerType: pending_types_.push_back(dec_.change_player_type()); break;
      case protocol::MessageType::Malformed: ++t_.decode_errors; break;
      default: break;
    }
  }

 private:
  void add_player_type(const PlayerType& pt) {
    if (pt.id < 0 || pt.id >= kMaxPlayerTypes) return;
    t_.params.types[static_cast<std::size_t>(pt.id)] = pt;
    if (pt.id + 1 > t_.params.type_count) t_.params.type_count = pt.id + 1;
  }
  void add_cycle() {
    CycleInput& c = t_.cycles.emplace_back();
    c.sense_body = dec_.sense_body();
    c.last_sent = pending_;
    pending_ = CommandSet{};
    c.type_changes.swap(pending_types_);
    if (t_.cycles.size() == 1) c.hears.swap(early_hears_);
  }

  Transcript& t_;
  protocol::Decoder dec_;
  CommandSet pending_;
  std::vector<protocol::ChangePlayerTypeMessage> pending_types_;
  std::vector<protocol::HearMessage> early_hears_;
  bool have_init_ = false;
};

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

  ReceivedMessages received(*t);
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
    const std::string_view msg = line.substr(5);
    if (line.substr(0, 5) == "send ") {
      if (msg.substr(0, 5) == "(init") parse_init_command(msg, *t);
      else parse_sent_commands(msg, received.pending());
    } else if (line.substr(0, 5) == "recv ") {
      received.add(msg);
    }
  }
  if (!received.have_init()) {
    error = "transcript '" + path + "' has no (init ...) reply (read " + std::to_string(line_no) + " lines)";
    return nullptr;
  }
  return t;
}

}  // namespace fullback::wm_accuracy
