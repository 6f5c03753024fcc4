// fullback-experiment: plays an experiment file's arms against its opponent and writes the report
// (report.md, report.json, goals.png) into the experiment's output folder. Resumable: a re-run
// plays only the matches that have no stored result.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>

#include <unistd.h>

#include <fullback/experiment/experiment_config.h>
#include <fullback/experiment/experiment_report.h>
#include <fullback/experiment/experiment_runner.h>

namespace {

namespace fs = std::filesystem;
namespace ex = fullback::experiment;

constexpr std::string_view kUsage = R"(usage: fullback-experiment run|report|plan EXPERIMENT.toml [options]

  run      plays the matches that have no stored result yet, then writes the report
  report   writes the report of the stored results only (plays nothing)
  plan     prints each missing match's server options and team commands (plays nothing)

The report (report.md, report.json, goals.png) goes to the experiment's output folder
([experiment] out, default experiment-out/NAME). File format: docs/experiment.md.

options (override the file, for a quick look):
  --matches N      matches per arm
  --half-time S    server::half_time in seconds (300 = 3000 cycles); results stored with another
                   half time are not reused
  --out DIR        output folder
  --jobs J         matches in parallel
  --server PATH    the server (e.g. rcssserver; default: the file's, "fullback-sim" = the build's)
  --opponent CMD   the opponent's start command instead of the file's (needs --opponent-name)
  --opponent-name N  the name the opponent connects with (e.g. HELIOS_base)
  --keep-logs      keep each match's .rcg game log (by default it is deleted once counted)
  --plot-script P  goal-distribution plotter (default: tools/plot_experiment.py next to the source)
  -h, --help       this text

where the matches run (run only; --jobs is for the local backend, slurm submits every missing
match at once):
)";

/// The build tree: fullback-experiment lives in <build>/bin.
fs::path build_dir_of_self() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return fs::current_path();
  return self.parent_path().parent_path();
}

int integer(const std::string& what, const std::string& v, int lo) {
  char* end = nullptr;
  const long n = std::strtol(v.c_str(), &end, 10);
  if (end == v.c_str() || *end != '\0' || n < lo || n > 1000000) {
    std::fprintf(stderr, "fullback-experiment: %s: '%s' is not an integer >= %d\n", what.c_str(), v.c_str(), lo);
    std::exit(2);
  }
  return static_cast<int>(n);
}

void write_reports(const ex::ExperimentConfig& c, const std::string& server,
                   const std::vector<std::vector<ex::MatchRecord>>& records, const std::string& plot_script) {
  const ex::ExperimentReport rep = ex::make_report(c, server, records);
  const fs::path out(c.out_dir);
  fs::create_directories(out);
  {
    std::ofstream md(out / "report.md");
    ex::write_markdown(md, rep);
    std::ofstream js(out / "report.json");
    ex::write_json(js, rep);
  }
  ex::write_markdown(std::cout, rep);
  std::cout << "\nreports: " << (out / "report.md").string() << ", " << (out / "report.json").string() << '\n';
  if (fs::exists(plot_script) && fs::exists("/usr/bin/python3")) {
    const std::string cmd = "/usr/bin/python3 '" + plot_script + "' '" + (out / "report.json").string() + "' '" +
                            (out / "goals.png").string() + "'";
    if (std::system(cmd.c_str()) == 0) std::cout << "plot: " << (out / "goals.png").string() << '\n';
    else std::cout << "plot: skipped (python3-matplotlib missing?)\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && (std::string_view(argv[1]) == "-h" || std::string_view(argv[1]) == "--help")) {
    std::cout << kUsage << fullback::match::backend_usage();
    return 0;
  }
  if (argc < 3) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string verb = argv[1];
  if (verb != "run" && verb != "report" && verb != "plan") {
    std::fprintf(stderr, "fullback-experiment: unknown command '%s' (run, report or plan)\n", verb.c_str());
    return 2;
  }
  const fs::path file = argv[2];
  int matches = -1, half_time = -1, jobs = -1;
  std::string out, server_override, opponent_cmd, opponent_name;
  bool keep_logs = false;
  fullback::match::BackendOptions backend;
  std::string plot_script = FULLBACK_SOURCE_DIR "/tools/plot_experiment.py";
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "fullback-experiment: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    std::string backend_error;
    switch (fullback::match::parse_backend_option(argc, argv, i, backend, backend_error)) {
      case fullback::match::OptionParse::Ok: continue;
      case fullback::match::OptionParse::Error:
        std::fprintf(stderr, "fullback-experiment: %s\n", backend_error.c_str());
        return 2;
      case fullback::match::OptionParse::NotMine: break;
    }
    if (a == "-h" || a == "--help") { std::cout << kUsage << fullback::match::backend_usage(); return 0; }
    else if (a == "--matches" || a == "-n") matches = integer(a, value(), 1);
    else if (a == "--half-time") half_time = integer(a, value(), 1);
    else if (a == "--jobs" || a == "-j") jobs = integer(a, value(), 1);
    else if (a == "--out") out = value();
    else if (a == "--server") server_override = value();
    else if (a == "--opponent") opponent_cmd = value();
    else if (a == "--opponent-name") opponent_name = value();
    else if (a == "--keep-logs") keep_logs = true;
    else if (a == "--plot-script") plot_script = value();
    else {
      std::fprintf(stderr, "fullback-experiment: unknown option '%s' (see --help)\n", a.c_str());
      return 2;
    }
  }

  const fs::path build = build_dir_of_self();
  ex::ExperimentConfig c;
  try {
    c = ex::load_experiment(file, build);
  } catch (const ex::ConfigError& e) {
    std::fprintf(stderr, "fullback-experiment: %s\n", e.what());
    return 2;
  }
  if (matches > 0) c.matches = matches;
  if (half_time > 0) c.half_time_seconds = half_time;
  if (jobs > 0) c.jobs = jobs;
  if (!out.empty()) c.out_dir = out;
  if (!server_override.empty()) c.server = server_override;
  if (opponent_cmd.empty() != opponent_name.empty()) {
    std::fprintf(stderr, "fullback-experiment: --opponent and --opponent-name go together\n");
    return 2;
  }
  if (!opponent_cmd.empty()) {
    c.opponent = ex::TeamSpec{opponent_name, opponent_name, ex::expand_build(opponent_cmd, build), false, {}, {}};
    for (const auto& arm : c.arms)
      if (arm.team_name == opponent_name) {
        std::fprintf(stderr, "fullback-experiment: arm '%s' connects as '%s' too\n", arm.label.c_str(), opponent_name.c_str());
        return 2;
      }
  }
  const ex::RunOptions opt{build, keep_logs, backend};
  const std::string server = ex::resolve_server(c.server, build);

  if (verb == "plan") {
    for (const ex::PlannedMatch& m : ex::plan_matches(c)) {
      if (const auto r = ex::stored_record(c, m, server); r && r->result.valid) continue;
      const ex::MatchSetup s = ex::setup_for(c, m);
      std::cout << c.arms[static_cast<std::size_t>(m.arm)].label << " match " << m.index << " ("
                << (m.arm_on_right ? "arm right" : "arm left") << ") -> " << m.dir.string() << "\n  server: " << server;
      for (const auto& sa : s.server_args) std::cout << ' ' << sa;
      std::cout << "\n  left:   " << s.left_cmd << "\n  right:  " << s.right_cmd << '\n';
    }
    return 0;
  }
  if (verb == "report") {
    write_reports(c, server, ex::stored_records(c, opt), plot_script);
    return 0;
  }

  const auto records = ex::run_experiment(c, opt, [&](const ex::RunProgress& p) {
    if (!p.last) {
      std::fprintf(stderr, "%s: %d matches to play, %d stored results reused (%zu arms x %d matches, %d in parallel)\n",
                   c.name.c_str(), p.to_play, p.reused, c.arms.size(), c.matches, c.jobs);
      return;
    }
    const auto& r = p.last_record->result;
    std::fprintf(stderr, "[%d/%d] %s match %d: %s\n", p.played, p.to_play,
                 c.arms[static_cast<std::size_t>(p.last->arm)].label.c_str(), p.last->index,
                 r.valid ? (std::to_string(r.goals_for) + " - " + std::to_string(r.goals_against) + " (arm " +
                            (r.under_test_on_right ? "right" : "left") + ")").c_str()
                         : ("invalid: " + r.invalid_reason).c_str());
  });
  write_reports(c, server, records, plot_script);
  int valid = 0;
  for (const auto& arm : records)
    for (const auto& r : arm) valid += r.result.valid ? 1 : 0;
  return valid > 0 ? 0 : 1;
}
