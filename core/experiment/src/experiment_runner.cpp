#include <fullback/experiment/experiment_runner.h>

#include <algorithm>
#include <cctype>
#include <atomic>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include <fullback/match/match_runner.h>
#include <fullback/match/slurm_backend.h>

namespace fullback::experiment {

namespace fs = std::filesystem;

std::vector<PlannedMatch> plan_matches(const ExperimentConfig& c) {
  std::vector<PlannedMatch> plan;
  for (int k = 0; k < c.matches; ++k)
    for (int a = 0; a < static_cast<int>(c.arms.size()); ++a)
      plan.push_back({a, k, c.alternate_sides && k % 2 == 1, arm_dir(c, a) / ("match_" + std::to_string(k))});
  return plan;
}

fs::path arm_dir(const ExperimentConfig& c, int arm) {
  std::string name = c.arms[static_cast<std::size_t>(arm)].label;
  for (char& ch : name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.')) ch = '_';
  return fs::path(c.out_dir) / name;
}

std::string resolve_server(const std::string& server, const fs::path& build_dir) {
  if (server == "fullback-sim") {
    const fs::path built = build_dir / "apps" / "sim" / "fullback-sim";
    if (fs::exists(built)) return built.string();
  }
  return server;
}

std::optional<MatchRecord> stored_record(const ExperimentConfig& c, const PlannedMatch& m, const std::string& server) {
  auto r = read_record(m.dir / "result.txt");
  if (!r || r->half_time_seconds != c.half_time_seconds || r->server != server || r->result.index != m.index ||
      r->opponent != c.opponent.team_name)
    return std::nullopt;
  return r;
}

MatchSetup setup_for(const ExperimentConfig& c, const PlannedMatch& m) {
  const TeamSpec& arm = c.arms[static_cast<std::size_t>(m.arm)];
  const TeamSpec& opp = c.opponent;
  const TeamSpec& left = m.arm_on_right ? opp : arm;
  const TeamSpec& right = m.arm_on_right ? arm : opp;
  MatchSetup s{left.command, right.command, left.team_name, right.team_name, c.server_args};
  for (const TeamSpec* t : {&left, &right})
    s.server_args.insert(s.server_args.end(), t->server_args.begin(), t->server_args.end());
  if (left.fullstate) s.server_args.push_back("server::fullstate_l=true");
  if (right.fullstate) s.server_args.push_back("server::fullstate_r=true");
  return s;
}

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The one-match series a planned match is, on ports from c.base_port + 10 slot.
match::RunnerConfig runner_config(const ExperimentConfig& c, const PlannedMatch& m, const std::string& server,
                                  int slot, const RunOptions& o) {
  const MatchSetup s = setup_for(c, m);
  match::RunnerConfig rc;
  rc.server = server;
  rc.server_args = s.server_args;
  rc.left_cmd = s.left_cmd;
  rc.right_cmd = s.right_cmd;
  rc.left_name = s.left_name;
  rc.right_name = s.right_name;
  rc.matches = 1;
  rc.jobs = 1;
  rc.base_port = c.base_port + 10 * slot;
  rc.half_time_seconds = c.half_time_seconds;
  rc.synch_mode = c.synch_mode;
  rc.alternate_sides = false;  // the plan alternates
  rc.timeout_seconds = c.timeout_seconds;
  rc.out_dir = m.dir.string();
  rc.backend = o.backend;
  return rc;
}

/// The record of a played match (its result from the runner, read from the arm's view).
MatchRecord record_of(const ExperimentConfig& c, const PlannedMatch& m, const std::string& server, const RunOptions& o,
                      const std::vector<match::MatchResult>& results) {
  MatchRecord r;
  r.half_time_seconds = c.half_time_seconds;
  r.server = server;
  r.opponent = c.opponent.team_name;
  r.result = results.empty() ? match::MatchResult{} : results.front();
  if (results.empty()) r.result.invalid_reason = "the runner returned no result";
  match::MatchResult& res = r.result;
  // run_series saw the left command as the team under test: turn it to the arm's view.
  if (m.arm_on_right) {
    std::swap(res.goals_for, res.goals_against);
    std::swap(res.shots_for, res.shots_against);
    std::swap(res.shots_on_target_for, res.shots_on_target_against);
    res.under_test_on_right = !res.under_test_on_right;
  }
  res.index = m.index;
  const fs::path match_dir = m.dir / "match_0";
  // Logs follow the start order: team_l.log is the left command's console.
  const std::string arm_log = m.arm_on_right ? "team_r.log" : "team_l.log";
  const std::string opp_log = m.arm_on_right ? "team_l.log" : "team_r.log";
  r.arm_latency = read_team_latency(read_text(match_dir / arm_log));
  r.opponent_latency = read_team_latency(read_text(match_dir / opp_log));
  const fs::path rcg = match_dir / "match_0.rcg";
  if (res.valid) apply_contests(count_kick_contests(rcg.string()), res.under_test_on_right, r);
  if (!o.keep_game_logs) {
    std::error_code ec;
    fs::remove(rcg, ec);
  }
  write_record(m.dir / "result.txt", r);
  return r;
}

MatchRecord play(const ExperimentConfig& c, const PlannedMatch& m, const std::string& server, int slot,
                 const RunOptions& o) {
  match::RunnerConfig rc = runner_config(c, m, server, slot, o);
  rc.backend.kind = match::BackendKind::Local;
  fs::create_directories(m.dir);
  return record_of(c, m, server, o, match::run_series(rc, nullptr));
}

/// All missing matches as one Slurm batch (each a one-match series in its own folder), so the
/// cluster gets them at once instead of `jobs` at a time.
void play_on_slurm(const ExperimentConfig& c, const std::vector<PlannedMatch>& plan, const std::vector<std::size_t>& todo,
                   const std::string& server, const RunOptions& o, std::vector<std::optional<MatchRecord>>& got,
                   RunProgress& p, const RunProgressFn& progress) {
  match::MatchBatch batch;
  for (std::size_t t = 0; t < todo.size(); ++t) {
    const PlannedMatch& m = plan[todo[t]];
    fs::create_directories(m.dir);
    batch.series.push_back(runner_config(c, m, server, 0, o));
    batch.matches.push_back({t, 0});
  }
  batch.work_dir = fs::path(c.out_dir) / "slurm";
  match::run_slurm_batch(o.backend.slurm, batch, [&](std::size_t t, const match::MatchResult& result) {
    const std::size_t i = todo[t];
    got[i] = record_of(c, plan[i], server, o, {result});
    ++p.played;
    p.last = &plan[i];
    p.last_record = &*got[i];
    if (progress) progress(p);
  });
}

std::vector<std::vector<MatchRecord>> collect(const ExperimentConfig& c, const std::vector<PlannedMatch>& plan,
                                              const std::vector<std::optional<MatchRecord>>& got) {
  std::vector<std::vector<MatchRecord>> out(c.arms.size());
  for (std::size_t i = 0; i < plan.size(); ++i)
    if (got[i]) out[static_cast<std::size_t>(plan[i].arm)].push_back(*got[i]);
  for (auto& v : out)
    std::sort(v.begin(), v.end(), [](const MatchRecord& a, const MatchRecord& b) { return a.result.index < b.result.index; });
  return out;
}

}  // namespace

std::vector<std::vector<MatchRecord>> stored_records(const ExperimentConfig& c, const RunOptions& o) {
  const std::string server = resolve_server(c.server, o.build_dir);
  const auto plan = plan_matches(c);
  std::vector<std::optional<MatchRecord>> got(plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) got[i] = stored_record(c, plan[i], server);
  return collect(c, plan, got);
}

std::vector<std::vector<MatchRecord>> run_experiment(const ExperimentConfig& c, const RunOptions& o,
                                                     const RunProgressFn& progress) {
  const std::string server = resolve_server(c.server, o.build_dir);
  const auto plan = plan_matches(c);
  std::vector<std::optional<MatchRecord>> got(plan.size());
  std::vector<std::size_t> todo;
  RunProgress p;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    // A stored invalid match (crash, timeout) is played again: only valid ones count as done.
    got[i] = stored_record(c, plan[i], server);
    if (got[i] && got[i]->result.valid) ++p.reused;
    else todo.push_back(i);
  }
  p.to_play = static_cast<int>(todo.size());
  if (progress) progress(p);
  if (o.backend.kind == match::BackendKind::Slurm) {
    if (!todo.empty()) play_on_slurm(c, plan, todo, server, o, got, p, progress);
    return collect(c, plan, got);
  }
  std::mutex mu;
  std::atomic<std::size_t> next{0};
  const int jobs = std::max(1, std::min<int>(c.jobs, static_cast<int>(todo.size())));
  std::vector<std::thread> workers;
  for (int slot = 0; slot < jobs && !todo.empty(); ++slot) {
    workers.emplace_back([&, slot] {
      for (std::size_t t = next++; t < todo.size(); t = next++) {
        const std::size_t i = todo[t];
        MatchRecord r = play(c, plan[i], server, slot, o);
        std::lock_guard lock(mu);
        got[i] = std::move(r);
        ++p.played;
        p.last = &plan[i];
        p.last_record = &*got[i];
        if (progress) progress(p);
      }
    });
  }
  for (auto& w : workers) w.join();
  return collect(c, plan, got);
}

}  // namespace fullback::experiment
