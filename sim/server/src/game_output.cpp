#include "game_output.h"

#include <cstdio>
#include <ctime>

#include <fullback/sdk/json_text.h>

namespace fullback::sim::server {
namespace {

}  // namespace

std::string initial_game_log_path(const ServerConfig& cfg, const ServerParams& sp) {
  if (!cfg.game_log_file.empty()) return cfg.game_log_file;
  std::string dir = sp.game_log_dir.empty() ? "./" : sp.game_log_dir;
  if (dir.back() != '/') dir.push_back('/');
  return dir + (sp.game_log_fixed ? sp.game_log_fixed_name : std::string("incomplete")) + ".rcg";
}

std::string rename_finished_log(const std::string& path, const ServerParams& sp, const MatchResult& r) {
  const std::string dir = path.substr(0, path.rfind('/') + 1);
  std::string name;
  if (sp.game_log_dated) {
    char date[64];
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    localtime_r(&now, &tm);
    std::strftime(date, sizeof date, sp.log_date_format.c_str(), &tm);
    name += date;
  }
  auto team = [](const std::string& s) { return s.empty() ? std::string("null") : s; };
  name += team(r.team_l) + "_" + std::to_string(r.score_l) + "-vs-" + team(r.team_r) + "_" + std::to_string(r.score_r) +
          ".rcg";
  std::rename(path.c_str(), (dir + name).c_str());
  return dir + name;
}

std::string match_result_json(const MatchResult& r) {
  std::string j = "{\n";
  j += "  \"teams\": {\"left\": " + json_string(r.team_l) + ", \"right\": " + json_string(r.team_r) + "},\n";
  j += "  \"score\": {\"left\": " + std::to_string(r.score_l) + ", \"right\": " + std::to_string(r.score_r) + "},\n";
  j += "  \"cycles\": " + std::to_string(r.time) + ",\n";
  j += "  \"steps\": " + std::to_string(r.steps) + ",\n";
  j += "  \"missed_cycles\": " + std::to_string(r.missed_cycles) + ",\n";
  j += "  \"end_reason\": " + json_string(r.end_reason) + ",\n";
  j += "  \"disconnects\": [";
  for (std::size_t i = 0; i < r.disconnects.size(); ++i) {
    const auto& d = r.disconnects[i];
    j += i ? ", " : "";
    j += "{\"side\": \"" + std::string(1, side_char(d.side)) + "\", \"unum\": " + std::to_string(d.unum) +
         ", \"time\": " + std::to_string(d.time) + ", \"reason\": " + json_string(d.reason) +
         ", \"during_game\": " + (d.during_game ? "true" : "false") + "}";
  }
  j += "]\n}\n";
  return j;
}

}  // namespace fullback::sim::server
