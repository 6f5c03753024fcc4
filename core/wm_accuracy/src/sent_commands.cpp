#include <fullback/wm_accuracy/sent_commands.h>

#include <fullback/protocol/sexp_tokenizer.h>
#include <fullback/sdk/types.h>

namespace fullback::wm_accuracy {

bool parse_sent_commands(std::string_view datagram, CommandSet& out) {
  protocol::SexpTokenizer tz(datagram);
  while (!tz.at_end()) {
    if (!tz.open()) return false;
    std::string_view name;
    if (!tz.atom(name)) {
      // not a command: skip the list
      while (!tz.at_end() && !tz.peek_close()) tz.skip_value();
      tz.close();
      continue;
    }
    double a = 0, b = 0;
    const bool free_body = !out.has_body();
    if (name == "dash") {
      if (tz.number(a)) {
        Dash d{a, 0};
        if (tz.number(b)) d.dir = b;
        if (free_body) out.body = d;
      }
    } else if (name == "turn") {
      if (tz.number(a) && free_body) out.body = Turn{a};
    } else if (name == "kick") {
      if (tz.number(a) && tz.number(b) && free_body) out.body = Kick{a, b};
    } else if (name == "tackle") {
      if (tz.number(a) && free_body) {
        Tackle t{a, std::nullopt};
        std::string_view f;
        if (tz.atom(f)) t.foul = (f == "on" || f == "true");
        out.body = t;
      }
    } else if (name == "catch") {
      if (tz.number(a) && free_body) out.body = Catch{a};
    } else if (name == "move") {
      if (tz.number(a) && tz.number(b) && free_body) out.body = Move{a, b};
    } else if (name == "turn_neck") {
      if (tz.number(a) && !out.turn_neck) out.turn_neck = TurnNeck{a};
    } else if (name == "change_view") {
      std::string_view w;
      if (tz.atom(w)) {
        if (const auto vw = parse_view_width(w)) out.change_view = ChangeView{*vw, std::nullopt};
      }
    } else if (name == "change_focus") {
      if (tz.number(a) && tz.number(b)) out.change_focus = ChangeFocus{a, b};
    } else if (name == "pointto") {
      std::string_view off;
      if (tz.number(a) && tz.number(b)) out.arm = PointTo{a, b};
      else if (tz.atom(off)) out.arm = PointToOff{};
    }
    while (!tz.at_end() && !tz.peek_close()) {
      if (!tz.skip_value()) return false;
    }
    if (!tz.close()) return false;
  }
  return true;
}

}  // namespace fullback::wm_accuracy
