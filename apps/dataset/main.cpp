// fullback-dataset: collects the kick-decision dataset from fullstate matches (docs/dataset.md)
// and inspects it.
//   collect --out DIR --matches N --jobs J --half-time S [--server PATH] [--opponent CMD] ...
//   info DIR
//   export-csv DIR FILE [--rows N]
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>

#include <fullback/dataset/dataset_reader.h>
#include <fullback/dataset/dataset_writer.h>
#include <fullback/dataset/npy_file.h>
#include <fullback/match/match_runner.h>
#include <fullback/sdk/features/schema.h>

#include "dataset_info.h"

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kUsage = R"(usage: fullback-dataset COMMAND ...

  collect --out DIR --matches N [--jobs J] [--half-time S] [--server PATH] [--opponent CMD]
          [--team FILE] [--first-match K] [--no-truth] [--base-port P] [--backend local|slurm ...]
      Plays N fullstate matches (server::fullstate_l/r on) of the dataset team (FILE, default
      config/teams/dataset.toml: the default team with the kick slot on the fullstate world)
      against the same team, or against CMD (a team start command; {host} {port}
      {olcoach_port} {match} {logdir} are replaced; it collects nothing unless it asks to).
      Every player of a dataset team writes one row per kick decision into DIR (with the
      fullstate features beside, unless --no-truth); match logs go to DIR/matches. Shows
      progress, rows and rows/s. Server: fullback-sim from this build, or PATH (rcssserver).
      --backend slurm plays the matches as a Slurm array job (DIR on a shared folder;
      docs/cluster.md); its options are those of fullback-match, listed below.
  info DIR
      Rows, files, matches, columns, label distributions and missing rates.
  export-csv DIR FILE [--rows N]
      The rows as CSV (the schema's column names; NaN as nan).

A directory whose schema.json is not this program's schema is refused, naming the first
field that differs.
)";

[[noreturn]] void usage_error(const std::string& msg) {
  std::fprintf(stderr, "fullback-dataset: %s (see --help)\n", msg.c_str());
  std::exit(2);
}

int to_int(const std::string& opt, const std::string& v, int min) {
  char* end = nullptr;
  const long n = std::strtol(v.c_str(), &end, 10);
  if (end == v.c_str() || *end != '\0' || n < min || n > 100000000) usage_error(opt + ": '" + v + "' is not an integer >= " + std::to_string(min));
  return static_cast<int>(n);
}

fs::path program_dir(const char* argv0) {
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) self = fs::absolute(argv0);
  return self.parent_path();
}

std::string quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) {
    if (c == '\'') o += "'\\''";
    else o += c;
  }
  return o + "'";
}

// Rows written so far: the header counts of the directory's row files (cheap: 128 bytes each).
std::int64_t rows_in(const fs::path& dir) {
  std::int64_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (!name.ends_with(".npy") || name.ends_with(".truth.npy")) continue;
    std::string err;
    if (const auto info = fullback::dataset::read_npy_info(e.path(), err)) n += info->header_rows;
  }
  return n;
}

int collect(int argc, char** argv, const char* argv0) {
  fullback::match::RunnerConfig cfg;
  std::string out, opponent, team_file = FULLBACK_SOURCE_DIR "/config/teams/dataset.toml";
  int first_match = 0;
  bool truth = true;
  cfg.half_time_seconds = 300;
  cfg.jobs = 1;
  cfg.matches = 0;
  cfg.base_port = 19000;
  const fs::path bin = program_dir(argv0);
  cfg.server = (bin / "../apps/sim/fullback-sim").lexically_normal().string();
  if (!fs::exists(cfg.server)) cfg.server = "fullback-sim";
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage_error(a + " needs a value");
      return argv[++i];
    };
    std::string backend_error;
    switch (fullback::match::parse_backend_option(argc, argv, i, cfg.backend, backend_error)) {
      case fullback::match::OptionParse::Ok: continue;
      case fullback::match::OptionParse::Error: usage_error(backend_error);
      case fullback::match::OptionParse::NotMine: break;
    }
    if (a == "--out") out = value();
    else if (a == "--matches" || a == "-n") cfg.matches = to_int(a, value(), 1);
    else if (a == "--jobs" || a == "-j") cfg.jobs = to_int(a, value(), 1);
    else if (a == "--half-time") cfg.half_time_seconds = to_int(a, value(), 1);
    else if (a == "--server") cfg.server = value();
    else if (a == "--opponent") opponent = value();
    else if (a == "--team") team_file = value();
    else if (a == "--first-match") first_match = to_int(a, value(), 0);
    else if (a == "--base-port") cfg.base_port = to_int(a, value(), 1024);
    else if (a == "--no-truth") truth = false;
    else usage_error("collect: unknown option '" + a + "'");
  }
  if (out.empty()) usage_error("collect needs --out DIR");
  if (cfg.matches <= 0) usage_error("collect needs --matches N");
  if (!fs::exists(team_file)) usage_error("team file not found: " + team_file);
  const fs::path dir = fs::absolute(out);
  try {
    fullback::dataset::ensure_schema_file(dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fullback-dataset: %s\n", e.what());
    return 1;
  }
  const std::string team_bin = (bin / "fullback-team").string();
  auto dataset_team = [&](const std::string& name) {
    return quote(team_bin) + " --team " + quote(fs::absolute(team_file).string()) +
           " --host {host} --port {port} --coach-port {olcoach_port} --team-name " + name + " -- --dataset-dir " +
           quote(dir.string()) + " --dataset-match $(( {match} + " + std::to_string(first_match) + " ))" +
           (truth ? " --dataset-truth" : "");
  };
  cfg.left_cmd = dataset_team("FbDataL");
  cfg.left_name = "FbDataL";
  cfg.right_cmd = opponent.empty() ? dataset_team("FbDataR") : opponent;
  cfg.right_name = opponent.empty() ? "FbDataR" : "opponent";
  cfg.server_args = {"server::fullstate_l=true", "server::fullstate_r=true"};
  cfg.out_dir = (dir / "matches").string();
  cfg.timeout_seconds = 120.0 + cfg.half_time_seconds * 2.0;  // real time: a synch-mode match takes far less
  fs::create_directories(cfg.out_dir);

  const auto start = std::chrono::steady_clock::now();
  const std::int64_t rows_before = rows_in(dir);
  std::printf("collect: %d matches, %d at a time, half time %d s, into %s (schema %s)\n", cfg.matches, cfg.jobs,
              cfg.half_time_seconds, dir.string().c_str(), fullback::features::dataset_schema().hash_hex().c_str());
  std::printf("left:  %s\nright: %s\n", cfg.left_cmd.c_str(), cfg.right_cmd.c_str());
  std::fflush(stdout);
  const auto progress = [&](const std::vector<fullback::match::MatchResult>& done, int total) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::int64_t rows = rows_in(dir) - rows_before;
    int invalid = 0;
    for (const auto& r : done) invalid += r.valid ? 0 : 1;
    const auto& last = done.back();
    const double eta = done.empty() ? 0 : s / static_cast<double>(done.size()) * (total - static_cast<int>(done.size()));
    std::printf("[%4zu/%d] match %d %s %d-%d  rows %lld  %.1f rows/s  %.0f s elapsed, ~%.0f s left  invalid %d\n", done.size(),
                total, last.index + first_match, last.valid ? "ok" : ("INVALID (" + last.invalid_reason + ")").c_str(),
                last.goals_for, last.goals_against, static_cast<long long>(rows), s > 0 ? static_cast<double>(rows) / s : 0.0,
                s, eta, invalid);
    std::fflush(stdout);
  };
  const auto results = fullback::match::run_series(cfg, progress);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::int64_t rows = rows_in(dir) - rows_before;
  int valid = 0;
  for (const auto& r : results) valid += r.valid ? 1 : 0;
  std::printf("done: %d matches (%d valid), %lld rows in %.0f s: %.1f rows/s, %.0f rows a match\n",
              static_cast<int>(results.size()), valid, static_cast<long long>(rows), s, s > 0 ? static_cast<double>(rows) / s : 0.0,
              results.empty() ? 0.0 : static_cast<double>(rows) / static_cast<double>(results.size()));
  return valid > 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string_view(argv[1]) == "--help" || std::string_view(argv[1]) == "-h") {
    std::cout << kUsage << "\ncollect's backend options (as fullback-match's):\n" << fullback::match::backend_usage();
    return argc < 2 ? 2 : 0;
  }
  const std::string cmd = argv[1];
  try {
    if (cmd == "collect") return collect(argc - 2, argv + 2, argv[0]);
    if (cmd == "info") {
      if (argc != 3) usage_error("info needs DIR");
      const fullback::dataset::DatasetDir d(argv[2]);
      fullback::dataset::print_info(d, std::cout);
      return 0;
    }
    if (cmd == "export-csv") {
      if (argc < 4) usage_error("export-csv needs DIR FILE");
      std::int64_t rows = -1;
      for (int i = 4; i < argc; ++i) {
        if (std::string_view(argv[i]) == "--rows" && i + 1 < argc) rows = to_int("--rows", argv[++i], 0);
        else usage_error(std::string("export-csv: unknown option '") + argv[i] + "'");
      }
      const fullback::dataset::DatasetDir d(argv[2]);
      std::ofstream out(argv[3]);
      if (!out) throw std::runtime_error(std::string(argv[3]) + ": cannot write");
      const std::int64_t n = fullback::dataset::export_csv(d, out, rows);
      std::printf("%lld rows to %s\n", static_cast<long long>(n), argv[3]);
      return 0;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fullback-dataset: %s\n", e.what());
    return 1;
  }
  usage_error("unknown command '" + cmd + "'");
}
