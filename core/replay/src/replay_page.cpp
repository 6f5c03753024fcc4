#include <fullback/replay/replay_page.h>

#include <cstdio>
#include <ostream>

#include <fullback/replay/column_codec.h>
#include <fullback/sdk/json_text.h>

namespace fullback::replay {
namespace {

std::string page_json(std::string_view s) { return json_string(s, JsonEscape::ForHtmlScript); }

std::string html_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string default_title(const FrameLog& log, const PageOptions& o) {
  std::string t;
  if (!log.teams.empty()) {
    const auto& e = log.teams.back();
    t = e.left + " " + std::to_string(e.score_l) + " : " + std::to_string(e.score_r) + " " + e.right;
  } else {
    t = "replay";
  }
  if (!o.source_name.empty()) t += " (" + o.source_name + ")";
  return t;
}

std::string meta_json(const FrameLog& log, const BeliefSet* beliefs, const PageOptions& o) {
  std::string m = "{\"version\": 1";
  m += ", \"title\": " + page_json(o.title.empty() ? default_title(log, o) : o.title);
  m += ", \"source\": " + page_json(o.source_name);
  m += ", \"frames\": " + std::to_string(log.frames) + ", \"columns\": " + std::to_string(FrameLog::kColumns);
  m += ", \"goal_width\": " + num(log.params.goal_width);
  m += ", \"teams\": [";
  for (std::size_t i = 0; i < log.teams.size(); ++i) {
    const auto& e = log.teams[i];
    m += (i ? ", [" : "[") + std::to_string(e.frame) + ", " + page_json(e.left) + ", " + page_json(e.right) + ", " +
         std::to_string(e.score_l) + ", " + std::to_string(e.score_r) + "]";
  }
  m += "], \"modes\": [";
  for (std::size_t i = 0; i < log.modes.size(); ++i) {
    const auto& e = log.modes[i];
    m += (i ? ", [" : "[") + std::to_string(e.frame) + ", " + page_json(e.mode) + ", " + std::to_string(e.time) + "]";
  }
  // [player_size, kickable_margin, player_speed_max, stamina_inc_max] by type id.
  m += "], \"types\": {";
  bool first = true;
  for (const auto& [id, t] : log.types) {
    m += (first ? "\"" : ", \"") + std::to_string(id) + "\": [" + num(t.player_size) + ", " + num(t.kickable_margin) +
         ", " + num(t.player_speed_max) + ", " + num(t.stamina_inc_max) + "]";
    first = false;
  }
  m += "}, \"stop\": {\"note\": " + page_json(stop_note(log)) + ", \"last_time\": " + std::to_string(log.last_time()) +
       ", \"skipped\": " + std::to_string(log.stats.skipped) + ", \"cut_off\": " + (log.cut_off ? "true" : "false") + "}";
  m += ", \"beliefs\": [";
  if (beliefs) {
    for (std::size_t i = 0; i < beliefs->observers.size(); ++i) {
      const auto& b = beliefs->observers[i];
      m += (i ? ", {" : "{") + std::string("\"id\": ") + page_json(b.id()) + ", \"slot\": " + std::to_string(b.slot()) +
           ", \"team\": " + page_json(b.team) + ", \"records\": " + std::to_string(b.records) +
           ", \"columns\": " + std::to_string(ObserverBeliefs::kColumns) +
           ", \"head\": " + std::to_string(ObserverBeliefs::kHeadColumns) + "}";
    }
  }
  m += "], \"warnings\": [";
  if (beliefs)
    for (std::size_t i = 0; i < beliefs->warnings.size(); ++i) m += (i ? ", " : "") + page_json(beliefs->warnings[i]);
  m += "]}";
  return m;
}

void replace_once(std::string& s, std::string_view marker, std::string_view with) {
  const auto at = s.find(marker);
  if (at != std::string::npos) s.replace(at, marker.size(), with);
}

}  // namespace

std::string stop_note(const FrameLog& log) {
  std::string note;
  if (log.cut_off)
    note = "The log is cut off: it ends mid-line after cycle " + std::to_string(log.last_time()) + " (" +
           std::to_string(log.frames) + " frames read).";
  if (log.stats.skipped > (log.cut_off ? 1 : 0)) {
    if (!note.empty()) note += ' ';
    note += std::to_string(log.stats.skipped) + " of " + std::to_string(log.stats.lines) + " lines could not be read and were skipped.";
  }
  return note;
}

void write_replay_page(std::ostream& out, const FrameLog& log, const BeliefSet* beliefs, const PageOptions& options) {
  std::vector<std::uint8_t> raw;
  raw.reserve(static_cast<std::size_t>(log.frames) * FrameLog::kColumns * 2);
  encode_columns(log.values, log.frames, FrameLog::kColumns, raw);
  std::string data = "<script type=\"application/octet-stream\" id=\"fb-frames\">" + base64_encode(deflate_bytes(raw)) + "</script>\n";
  if (beliefs) {
    for (const auto& b : beliefs->observers)
      data += "<script type=\"application/octet-stream\" id=\"fb-belief-" + b.id() + "\">" +
              base64_encode(deflate_bytes(encode_observer(b))) + "</script>\n";
  }
  std::string page(replay_template());
  const PageOptions o{options.title.empty() ? default_title(log, options) : options.title, options.source_name};
  replace_once(page, "@TITLE@", html_escape(o.title));
  replace_once(page, "/*@META@*/null", meta_json(log, beliefs, o));
  replace_once(page, "<!--@DATA@-->", data);
  out << page;
}

}  // namespace fullback::replay
