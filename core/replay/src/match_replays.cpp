#include <fullback/replay/match_replays.h>

#include <fstream>
#include <ostream>

#include <fullback/replay/frame_log.h>
#include <fullback/replay/replay_page.h>

namespace fullback::replay {

MatchReplay write_match_replay(int index, const std::filesystem::path& rcg, const std::filesystem::path& page) {
  MatchReplay r;
  r.index = index;
  const FrameLog log = load_frame_log(rcg.string());
  if (!log.ok) {
    r.error = log.error;
    return r;
  }
  r.note = stop_note(log);
  for (const auto& m : log.modes)
    if (m.mode.rfind("goal_l", 0) == 0 || m.mode.rfind("goal_r", 0) == 0) r.goals.push_back({m.time, m.mode[5]});
  std::ofstream out(page, std::ios::binary);
  PageOptions opt;
  opt.source_name = rcg.filename().string();
  write_replay_page(out, log, nullptr, opt);
  if (!out.flush()) {
    r.error = page.string() + ": cannot write the replay";
    return r;
  }
  r.page = page;
  return r;
}

void write_replay_links(std::ostream& md, const std::vector<MatchReplay>& replays, const std::filesystem::path& base) {
  if (replays.empty()) return;
  md << "## Replays\n\n"
        "Each page opens in a browser from the file (no network); `#t=CYCLE` jumps to a cycle.\n\n";
  for (const MatchReplay& r : replays) {
    md << "- match " << r.index << ": ";
    if (r.page.empty()) {
      md << "no replay (" << r.error << ")\n";
      continue;
    }
    const std::string link = r.page.lexically_relative(base).generic_string();
    md << "[replay](" << link << ")";
    if (!r.goals.empty()) {
      md << ", goals:";
      for (const auto& g : r.goals) md << " [" << g.side << " " << g.cycle << "](" << link << "#t=" << g.cycle << ")";
    }
    if (!r.note.empty()) md << " (" << r.note << ")";
    md << '\n';
  }
  md << '\n';
}

}  // namespace fullback::replay
