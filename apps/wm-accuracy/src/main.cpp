// fullback-wm-accuracy: replays a recorded transcript (with fullstate) through the noisy and
// the fullstate world model, writes the per-cycle accuracy CSV and prints the summary.
//   fullback-wm-accuracy TRANSCRIPT [--csv OUT.csv] [--play-on]
//   fullback-wm-accuracy --summarize IN.csv [--summarize IN2.csv ...] [--play-on]
// (the CSVs of one game's players, e.g. fullback-player --wm-accuracy-dir, summarised together)
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <fullback/wm_accuracy/accuracy_summary.h>
#include <fullback/wm_accuracy/replayer.h>
#include <fullback/world/accuracy_recorder.h>

using namespace fullback;

int main(int argc, char** argv) {
  std::string transcript, csv_out;
  std::vector<std::string> summarize_in;
  bool play_on_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--csv" && i + 1 < argc) csv_out = argv[++i];
    else if (a == "--summarize" && i + 1 < argc) summarize_in.push_back(argv[++i]);
    else if (a == "--play-on") play_on_only = true;
    else if (a == "-h" || a == "--help") {
      std::cout << "usage: fullback-wm-accuracy TRANSCRIPT [--csv OUT.csv] [--play-on]\n"
                   "       fullback-wm-accuracy --summarize IN.csv [--summarize IN2.csv ...] [--play-on]\n";
      return 0;
    } else if (transcript.empty() && a[0] != '-') transcript = a;
    else {
      std::cerr << "fullback-wm-accuracy: unknown argument '" << a << "'\n";
      return 2;
    }
  }
  std::vector<world::AccuracyRow> rows;
  std::string error;
  if (!summarize_in.empty()) {
    for (const std::string& path : summarize_in) {
      if (!wm_accuracy::read_accuracy_csv(path, rows, error)) {
        std::cerr << "fullback-wm-accuracy: " << error << "\n";
        return 1;
      }
    }
    if (play_on_only) std::erase_if(rows, [](const world::AccuracyRow& r) { return !r.play_on; });
  } else {
    if (transcript.empty()) {
      std::cerr << "fullback-wm-accuracy: no transcript given (see --help)\n";
      return 2;
    }
    auto t = wm_accuracy::load_transcript(transcript, error);
    if (!t) {
      std::cerr << "fullback-wm-accuracy: " << error << "\n";
      return 1;
    }
    std::ofstream csv;
    if (!csv_out.empty()) {
      csv.open(csv_out);
      if (!csv) {
        std::cerr << "fullback-wm-accuracy: cannot write '" << csv_out << "'\n";
        return 1;
      }
    }
    std::ostringstream sink;
    world::AccuracyRecorder recorder(csv_out.empty() ? static_cast<std::ostream&>(sink) : csv);
    std::array<world::AccuracyRow, 2 + kMaxPlayers + 1> cycle_rows{};
    wm_accuracy::Replayer r(*t);
    while (r.step()) {
      if (!r.cycle().has_fullstate || !r.wm().state().valid) continue;
      if (play_on_only && r.fwm().state().play_mode != PlayMode::PlayOn) continue;
      const bool seen = r.cycle().has_see;
      recorder.record(r.wm().state(), r.fwm().state(), seen);
      const int n = world::compare_world_states(r.wm().state(), r.fwm().state(), seen, cycle_rows);
      for (int i = 0; i < n; ++i) rows.push_back(cycle_rows[static_cast<std::size_t>(i)]);
    }
    std::cout << "transcript: " << transcript << " (" << t->cycles.size() << " sense_body cycles, "
              << t->decode_errors << " decode errors)\n";
  }
  wm_accuracy::print_summary(std::cout, wm_accuracy::summarize(rows));
  return 0;
}
