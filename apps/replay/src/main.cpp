// fullback-replay: writes a game log (.rcg, ULG5/6) as one self-contained HTML replay; with
// --beliefs DIR also what each player believed (the --belief-log files of fullback-player).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>

#include <fullback/replay/belief_log.h>
#include <fullback/replay/frame_log.h>
#include <fullback/replay/replay_page.h>

namespace {

constexpr std::string_view kUsage = R"(usage: fullback-replay LOG.rcg [-o OUT.html] [--beliefs DIR] [--title TEXT] [-q]

Writes the game log as one HTML file that replays it in a browser (from file://, no network):
field, players with numbers and body/face direction, ball with trail, score, play mode, cycle;
play/pause, step, speed, a seek bar with goal marks, keyboard shortcuts, OUT.html#t=CYCLE.

  -o, --output OUT.html  the page (default: LOG with .html instead of .rcg)
  --beliefs DIR          the players' belief logs (fullback-player/fullback-team --belief-log
                         DIR): a selected player's world model is drawn over the truth
  --title TEXT           the page title (default: teams and score)
  -q, --quiet            no summary line
  -h, --help             this text

Exit codes: 0 written (a cut-off log is replayed up to where it stops, with a note),
1 the log cannot be read, 2 bad arguments, 3 the page cannot be written.
)";

}  // namespace

int main(int argc, char** argv) {
  std::string log_path, out_path, belief_dir, title;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "fullback-replay: %s needs a value\n", argv[i]);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "-h" || a == "--help") { std::cout << kUsage; return 0; }
    else if (a == "-o" || a == "--output") out_path = value();
    else if (a == "--beliefs") belief_dir = value();
    else if (a == "--title") title = value();
    else if (a == "-q" || a == "--quiet") quiet = true;
    else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "fullback-replay: unknown option '%s' (see --help)\n", argv[i]);
      return 2;
    } else if (log_path.empty()) log_path = std::string(a);
    else {
      std::fprintf(stderr, "fullback-replay: one game log at a time ('%s' is extra)\n", argv[i]);
      return 2;
    }
  }
  if (log_path.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  if (out_path.empty()) out_path = std::filesystem::path(log_path).replace_extension(".html").string();

  const auto start = std::chrono::steady_clock::now();
  const fullback::replay::FrameLog log = fullback::replay::load_frame_log(log_path);
  if (!log.ok) {
    std::fprintf(stderr, "fullback-replay: %s\n", log.error.c_str());
    return 1;
  }
  const std::string note = fullback::replay::stop_note(log);
  if (!note.empty()) std::fprintf(stderr, "fullback-replay: %s: %s\n", log_path.c_str(), note.c_str());

  fullback::replay::BeliefSet beliefs;
  if (!belief_dir.empty()) {
    beliefs = fullback::replay::load_belief_dir(belief_dir);
    for (const auto& w : beliefs.warnings) std::fprintf(stderr, "fullback-replay: %s\n", w.c_str());
  }
  {
    std::ofstream out(out_path, std::ios::binary);
    if (!out) {
      std::fprintf(stderr, "fullback-replay: cannot write %s\n", out_path.c_str());
      return 3;
    }
    fullback::replay::PageOptions opt;
    opt.title = title;
    opt.source_name = std::filesystem::path(log_path).filename().string();
    fullback::replay::write_replay_page(out, log, belief_dir.empty() ? nullptr : &beliefs, opt);
    if (!out.flush()) {
      std::fprintf(stderr, "fullback-replay: writing %s failed\n", out_path.c_str());
      return 3;
    }
  }
  if (!quiet) {
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::error_code ec;
    const auto in_size = std::filesystem::file_size(log_path, ec);
    const auto out_size = std::filesystem::file_size(out_path, ec);
    std::printf("Replay: %s (%d frames, cycles %d..%d, %s%.1f MB from %.1f MB, %.2f s)\n", out_path.c_str(), log.frames,
                log.time(0), log.last_time(),
                beliefs.observers.empty() ? "" : (std::to_string(beliefs.observers.size()) + " belief logs, ").c_str(),
                static_cast<double>(out_size) / 1e6, static_cast<double>(in_size) / 1e6, secs);
  }
  return 0;
}
