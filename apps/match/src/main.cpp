// fullback-match: plays N matches between two team start commands and reports W/D/L, win
// rate, expected win rate W/(W+L) with 95% CIs, goal distributions, shots counted from each
// match's game log (console, JSON, Markdown, PNG plot when Debian's python3-matplotlib is installed).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>

#include <fullback/analysis/analysis_report.h>
#include <fullback/match/match_report.h>
#include <fullback/match/match_runner.h>
#include <fullback/replay/match_replays.h>

namespace {

constexpr std::string_view kUsage = R"(usage: fullback-match --left CMD --right CMD [options]

Plays matches between two teams and reports their statistics. CMD is a shell command that
starts a whole team; {host}, {port}, {olcoach_port}, {match} and {logdir} are replaced.
Shots come from each match's game log (OUT/match_N/match_N.rcg; definition in docs/match.md).
Give --left-name/--right-name the teams' real names to have sides checked against the log.

options:
  --left CMD            team under test (connects first, plays on the left)
  --right CMD           opponent
  --left-name NAME      label for reports (default: left)
  --right-name NAME     label for reports (default: right)
  --server PATH         fullback-sim (default) or rcssserver
  --server-arg OPT      extra server option, e.g. server::fullstate_l=true (repeatable)
  -n, --matches N       number of matches (default 10)
  -j, --jobs J          matches in parallel (default 1)
  --base-port P         first port; slot k uses P+10k .. P+10k+2 (default 17000)
  --half-time S         server::half_time in seconds: 300 = 3000 cycles (default 300)
  --normal-mode         real-time server (default: synch mode)
  --alternate-sides     put the team under test on the right in odd matches
  --timeout S           per-match timeout in seconds (default 1800)
  --min-players N       a match where a team connected fewer players is invalid (default 11, 0: off)
  --out DIR             output directory (default match-out)
  --shot-margin M       metres outside the posts that still count as a shot (default 1)
  --plot-script PATH    goal-distribution plotter (default: tools/plot_goals.py next to the source)
  --no-replay           no replay page per match (default: OUT/match_N/match_N.html, linked
                        from summary.md with each goal's cycle, match_N.html#t=CYCLE)
  --no-analysis         no match analysis (default: OUT/match_N/analysis.md and .json per match,
                        OUT/analysis.md and .json over the series; see docs/match.md)
  -h, --help            this text
)";

constexpr std::string_view kBackendIntro = R"(
where the matches run (-j and --base-port are for the local backend; a Slurm task finds free
ports from --base-port on its node):
)";

void progress_bar(const std::vector<fullback::match::MatchResult>& done, int total) {
  const auto s = fullback::match::summarize(done);
  const int width = 30;
  const int filled = total > 0 ? static_cast<int>(done.size()) * width / total : width;
  std::fprintf(stderr, "\r[%.*s%*s] %zu/%d  W %d D %d L %d  invalid %d", filled,
               "##############################", width - filled, "", done.size(), total, s.wins, s.draws, s.losses,
               s.invalid);
  if (static_cast<int>(done.size()) == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

/// "fullback-sim" (the default) is the one beside this program when there is one; any other name
/// must be a file or on PATH, so a missing server is named here rather than as N invalid matches.
bool resolve_server(std::string& server) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (server == "fullback-sim") {
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec && fs::exists(self.parent_path() / "fullback-sim")) {
      server = (self.parent_path() / "fullback-sim").string();
      return true;
    }
  }
  if (server.find('/') != std::string::npos) return fs::exists(server, ec);
  const char* path = std::getenv("PATH");
  std::string_view dirs = path ? path : "";
  while (!dirs.empty()) {
    const auto colon = dirs.find(':');
    const std::string_view dir = dirs.substr(0, colon);
    if (!dir.empty() && fs::exists(fs::path(dir) / server, ec)) return true;
    dirs = colon == std::string_view::npos ? std::string_view{} : dirs.substr(colon + 1);
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  fullback::match::RunnerConfig cfg;
  cfg.server = "fullback-sim";
  std::string plot_script = FULLBACK_SOURCE_DIR "/tools/plot_goals.py";
  bool replays = true;
  bool analysis = true;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    auto value = [&](const char* what) -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "fullback-match: %s needs a value\n", what);
        std::exit(2);
      }
      return argv[++i];
    };
    auto integer = [&](const char* what) {
      const std::string v = value(what);
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (end == v.c_str() || *end != '\0' || n < 0) {
        std::fprintf(stderr, "fullback-match: %s: '%s' is not a non-negative integer\n", what, v.c_str());
        std::exit(2);
      }
      return static_cast<int>(n);
    };
    std::string backend_error;
    switch (fullback::match::parse_backend_option(argc, argv, i, cfg.backend, backend_error)) {
      case fullback::match::OptionParse::Ok: continue;
      case fullback::match::OptionParse::Error:
        std::fprintf(stderr, "fullback-match: %s\n", backend_error.c_str());
        return 2;
      case fullback::match::OptionParse::NotMine: break;
    }
    if (a == "-h" || a == "--help") { std::cout << kUsage << kBackendIntro << fullback::match::backend_usage(); return 0; }
    else if (a == "--left") cfg.left_cmd = value("--left");
    else if (a == "--right") cfg.right_cmd = value("--right");
    else if (a == "--left-name") cfg.left_name = value("--left-name");
    else if (a == "--right-name") cfg.right_name = value("--right-name");
    else if (a == "--server") cfg.server = value("--server");
    else if (a == "--server-arg") cfg.server_args.push_back(value("--server-arg"));
    else if (a == "-n" || a == "--matches") cfg.matches = integer("--matches");
    else if (a == "-j" || a == "--jobs") cfg.jobs = integer("--jobs");
    else if (a == "--base-port") cfg.base_port = integer("--base-port");
    else if (a == "--half-time") cfg.half_time_seconds = integer("--half-time");
    else if (a == "--normal-mode") cfg.synch_mode = false;
    else if (a == "--alternate-sides") cfg.alternate_sides = true;
    else if (a == "--timeout") cfg.timeout_seconds = integer("--timeout");
    else if (a == "--min-players") cfg.min_players = integer("--min-players");
    else if (a == "--out") cfg.out_dir = value("--out");
    else if (a == "--plot-script") plot_script = value("--plot-script");
    else if (a == "--no-replay") replays = false;
    else if (a == "--no-analysis") analysis = false;
    else if (a == "--shot-margin") {
      const std::string v = value("--shot-margin");
      char* end = nullptr;
      const double m = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(m >= 0 && m <= 20)) {
        std::fprintf(stderr, "fullback-match: --shot-margin: '%s' is not a distance in 0..20 m\n", v.c_str());
        return 2;
      }
      cfg.shots.goal_margin = m;
    }
    else {
      std::fprintf(stderr, "fullback-match: unknown option '%s' (see --help)\n", argv[i]);
      return 2;
    }
  }
  if (cfg.left_cmd.empty() || cfg.right_cmd.empty()) {
    std::fprintf(stderr, "fullback-match: --left and --right are required (see --help)\n");
    return 2;
  }
  // (Slurm nodes may see other files: there the task reports a missing server.)
  if (!resolve_server(cfg.server) && cfg.backend.kind == fullback::match::BackendKind::Local) {
    std::fprintf(stderr, "fullback-match: server '%s' not found (give --server PATH)\n", cfg.server.c_str());
    return 2;
  }
  std::filesystem::create_directories(cfg.out_dir);
  const auto results = fullback::match::run_series(cfg, progress_bar);
  const auto summary = fullback::match::summarize(results);
  const fullback::match::SeriesInfo info{cfg.left_name, cfg.right_name, cfg.server, cfg.half_time_seconds,
                                         cfg.shots.goal_margin};

  fullback::match::write_console_table(std::cout, info, summary);
  const std::filesystem::path out(cfg.out_dir);
  // A browser replay beside each game log (the runner names them OUT/match_N/match_N.rcg).
  std::vector<fullback::replay::MatchReplay> pages;
  if (replays) {
    for (const auto& r : results) {
      const std::string name = "match_" + std::to_string(r.index);
      const std::filesystem::path rcg = out / name / (name + ".rcg");
      if (!std::filesystem::exists(rcg)) continue;
      pages.push_back(fullback::replay::write_match_replay(r.index, rcg, out / name / (name + ".html")));
      if (!pages.back().error.empty()) std::fprintf(stderr, "fullback-match: replay: %s\n", pages.back().error.c_str());
    }
  }
  // How each match was played, and the series' sums, from the game logs.
  std::vector<fullback::analysis::SeriesEntry> analysed;
  if (analysis) {
    fullback::analysis::AnalysisOptions options;
    options.shots = cfg.shots;
    for (const auto& r : results) {
      const std::string name = "match_" + std::to_string(r.index);
      const std::filesystem::path rcg = out / name / (name + ".rcg");
      if (!r.valid || !std::filesystem::exists(rcg)) continue;
      fullback::analysis::SeriesEntry e{r.index, r.under_test_on_right, fullback::analysis::analyse_rcg(rcg.string(), options)};
      std::ofstream md(out / name / "analysis.md");
      fullback::analysis::write_match_markdown(md, e.analysis, e.under_test_on_right ? 1 : 0);
      std::ofstream json(out / name / "analysis.json");
      fullback::analysis::write_match_json(json, e.analysis);
      analysed.push_back(std::move(e));
    }
    std::ofstream md(out / "analysis.md");
    fullback::analysis::write_series_markdown(md, analysed, cfg.left_name, cfg.right_name);
    std::ofstream json(out / "analysis.json");
    fullback::analysis::write_series_json(json, analysed);
  }
  {
    std::ofstream json(out / "summary.json");
    fullback::match::write_json(json, info, summary, results);
    std::ofstream md(out / "summary.md");
    fullback::match::write_markdown(md, info, summary);
    fullback::replay::write_replay_links(md, pages, out);
    if (analysis) md << "\nHow the matches were played (possession, passes, shots, how each goal came): [analysis.md](analysis.md).\n";
  }
  std::cout << "reports: " << (out / "summary.json").string() << ", " << (out / "summary.md").string() << '\n';
  if (analysis) std::cout << "analysis: " << (out / "analysis.md").string() << " (" << analysed.size() << " matches)\n";
  if (!pages.empty()) std::cout << "replays: " << (out / "match_N" / "match_N.html").string() << " (linked from summary.md)\n";
  if (std::filesystem::exists(plot_script) && std::filesystem::exists("/usr/bin/python3")) {
    const std::string cmd = "/usr/bin/python3 '" + plot_script + "' '" + (out / "summary.json").string() + "' '" +
                            (out / "goals.png").string() + "'";
    if (std::system(cmd.c_str()) == 0) std::cout << "plot: " << (out / "goals.png").string() << '\n';
    else std::cout << "plot: skipped (python3-matplotlib missing?)\n";
  }
  return summary.valid > 0 ? 0 : 1;
}
