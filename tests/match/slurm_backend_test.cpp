// The series backends without a cluster: options from flags and TOML, the files a Slurm task
// and the runner exchange, free ports, and the slurm backend against stand-ins for sbatch and
// squeue that run the array's tasks here (tests/match/fake_sbatch.sh), with lost tasks.
#include <fullback/match/slurm_backend.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include <chrono>
#include <csignal>
#include <thread>

#include <netinet/in.h>
#include <pthread.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fullback/match/free_ports.h>
#include <fullback/match/match_report.h>
#include <fullback/match/series_spec.h>

namespace fullback::match {
namespace {

namespace fs = std::filesystem;

OptionParse parse(std::vector<std::string> args, BackendOptions& o, std::string& error, int& consumed) {
  args.insert(args.begin(), "prog");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  int i = 1;
  const OptionParse r = parse_backend_option(static_cast<int>(argv.size()), argv.data(), i, o, error);
  consumed = i;
  return r;
}

TEST(BackendOptions, FlagsSetTheBackendAndSbatchOptions) {
  BackendOptions o;
  std::string err;
  int i = 0;
  EXPECT_EQ(parse({"--backend", "slurm"}, o, err, i), OptionParse::Ok);
  EXPECT_EQ(i, 2);
  EXPECT_EQ(o.kind, BackendKind::Slurm);
  EXPECT_EQ(parse({"--slurm-partition", "short"}, o, err, i), OptionParse::Ok);
  EXPECT_EQ(parse({"--slurm-time", "00:20:00"}, o, err, i), OptionParse::Ok);
  EXPECT_EQ(parse({"--slurm-cpus", "4"}, o, err, i), OptionParse::Ok);
  EXPECT_EQ(parse({"--slurm-arg", "--account=rc"}, o, err, i), OptionParse::Ok);
  EXPECT_EQ(parse({"--slurm-retries", "0"}, o, err, i), OptionParse::Ok);
  EXPECT_EQ(o.slurm.partition, "short");
  EXPECT_EQ(o.slurm.time_limit, "00:20:00");
  EXPECT_EQ(o.slurm.cpus_per_task, 4);
  EXPECT_EQ(o.slurm.sbatch_args, std::vector<std::string>{"--account=rc"});
  EXPECT_EQ(o.slurm.max_retries, 0);

  EXPECT_EQ(parse({"--jobs", "2"}, o, err, i), OptionParse::NotMine);
  EXPECT_EQ(i, 1);
  EXPECT_EQ(parse({"--backend", "pbs"}, o, err, i), OptionParse::Error);
  EXPECT_EQ(err, "--backend: 'pbs' is not a backend (local or slurm)");
  EXPECT_EQ(parse({"--slurm-cpus", "four"}, o, err, i), OptionParse::Error);
  EXPECT_EQ(parse({"--slurm-poll"}, o, err, i), OptionParse::Error);
  EXPECT_EQ(err, "--slurm-poll needs a value");
}

fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p;
}

TEST(BackendOptions, TomlSectionSetsTheSameOptions) {
  const fs::path f = write_temp("fullback_backend.toml", R"(backend = "slurm"
[slurm]
partition = "long"
time = "01:00:00"
cpus_per_task = 2
sbatch_args = ["--mem=4G", "--qos=low"]
max_retries = 3
max_parallel = 50
poll_seconds = 1.5
)");
  BackendOptions o;
  EXPECT_EQ(load_backend_toml(f.string(), o), "");
  EXPECT_EQ(o.kind, BackendKind::Slurm);
  EXPECT_EQ(o.slurm.partition, "long");
  EXPECT_EQ(o.slurm.time_limit, "01:00:00");
  EXPECT_EQ(o.slurm.cpus_per_task, 2);
  EXPECT_EQ(o.slurm.sbatch_args, (std::vector<std::string>{"--mem=4G", "--qos=low"}));
  EXPECT_EQ(o.slurm.max_retries, 3);
  EXPECT_EQ(o.slurm.max_parallel, 50);
  EXPECT_DOUBLE_EQ(o.slurm.poll_seconds, 1.5);
  fs::remove(f);
}

TEST(BackendOptions, BrokenTomlNamesFileLineAndKey) {
  BackendOptions o;
  const fs::path typo = write_temp("fullback_backend_typo.toml", "[slurm]\npartition = \"a\"\ncpus = 2\n");
  EXPECT_EQ(load_backend_toml(typo.string(), o), typo.string() + ":3: slurm.cpus is not a known key");
  const fs::path type = write_temp("fullback_backend_type.toml", "[slurm]\ncpus_per_task = \"two\"\n");
  EXPECT_EQ(load_backend_toml(type.string(), o), type.string() + ":2: slurm.cpus_per_task must be an integer >= 0");
  const fs::path kind = write_temp("fullback_backend_kind.toml", "backend = \"cloud\"\n");
  EXPECT_EQ(load_backend_toml(kind.string(), o), kind.string() + ":1: backend must be \"local\" or \"slurm\"");
  const fs::path syntax = write_temp("fullback_backend_syntax.toml", "[slurm\n");
  EXPECT_NE(load_backend_toml(syntax.string(), o).find(syntax.string() + ":1: "), std::string::npos);
  EXPECT_NE(load_backend_toml("/nonexistent/x.toml", o).find("/nonexistent/x.toml"), std::string::npos);
  for (const fs::path& p : {typo, type, kind, syntax}) fs::remove(p);
}

TEST(SeriesSpec, ConfigurationAndResultSurviveTheRoundTrip) {
  RunnerConfig cfg;
  cfg.server = "/opt/rcssserver";
  cfg.server_args = {"server::fullstate_l=true", "server::x='a b'"};
  cfg.left_cmd = "team --port {port} --name \"A\"";
  cfg.right_cmd = "other 'quoted' {logdir}";
  cfg.left_name = "A";
  cfg.right_name = "B";
  cfg.matches = 7;
  cfg.base_port = 21000;
  cfg.half_time_seconds = 30;
  cfg.synch_mode = false;
  cfg.alternate_sides = true;
  cfg.timeout_seconds = 99.5;
  cfg.min_players = 5;
  cfg.right_team_delay_seconds = 0.25;
  cfg.team_exit_grace_seconds = 1.5;
  cfg.out_dir = "/shared/out";
  cfg.shots.goal_margin = 2.5;
  cfg.shots.max_flight_cycles = 40;
  const fs::path f = fs::temp_directory_path() / "fullback_series_spec.toml";
  {
    std::ofstream o(f);
    write_series_spec(o, cfg);
  }
  RunnerConfig back;
  ASSERT_EQ(read_series_spec(f.string(), back), "");
  EXPECT_EQ(back.server, cfg.server);
  EXPECT_EQ(back.server_args, cfg.server_args);
  EXPECT_EQ(back.left_cmd, cfg.left_cmd);
  EXPECT_EQ(back.right_cmd, cfg.right_cmd);
  EXPECT_EQ(back.left_name, "A");
  EXPECT_EQ(back.right_name, "B");
  EXPECT_EQ(back.matches, 7);
  EXPECT_EQ(back.base_port, 21000);
  EXPECT_EQ(back.half_time_seconds, 30);
  EXPECT_FALSE(back.synch_mode);
  EXPECT_TRUE(back.alternate_sides);
  EXPECT_DOUBLE_EQ(back.timeout_seconds, 99.5);
  EXPECT_EQ(back.min_players, 5);
  EXPECT_DOUBLE_EQ(back.right_team_delay_seconds, 0.25);
  EXPECT_DOUBLE_EQ(back.team_exit_grace_seconds, 1.5);
  EXPECT_EQ(back.out_dir, "/shared/out");
  EXPECT_DOUBLE_EQ(back.shots.goal_margin, 2.5);
  EXPECT_EQ(back.shots.max_flight_cycles, 40);

  MatchResult r;
  r.index = 3;
  r.valid = true;
  r.goals_for = 2;
  r.goals_against = 1;
  r.shots_for = 9;
  r.shots_against = -1;
  r.shots_on_target_for = 4;
  r.under_test_on_right = true;
  r.shots_note = "x.rcg: \"cannot\" open";
  r.disconnects = 1;
  r.cycles = 6000;
  r.wall_seconds = 23.25;
  const fs::path rf = fs::temp_directory_path() / "fullback_result.toml";
  ASSERT_EQ(save_match_result(rf.string(), r), "");
  EXPECT_FALSE(fs::exists(rf.string() + ".tmp"));
  MatchResult rb;
  ASSERT_EQ(read_match_result(rf.string(), rb), "");
  EXPECT_EQ(rb.index, 3);
  EXPECT_TRUE(rb.valid);
  EXPECT_EQ(rb.goals_for, 2);
  EXPECT_EQ(rb.goals_against, 1);
  EXPECT_EQ(rb.shots_for, 9);
  EXPECT_EQ(rb.shots_against, -1);
  EXPECT_EQ(rb.shots_on_target_for, 4);
  EXPECT_TRUE(rb.under_test_on_right);
  EXPECT_EQ(rb.shots_note, r.shots_note);
  EXPECT_EQ(rb.disconnects, 1);
  EXPECT_EQ(rb.cycles, 6000);
  EXPECT_DOUBLE_EQ(rb.wall_seconds, 23.25);

  // A truncated or foreign file is an error that names the key, not a half-read result.
  std::ofstream(rf) << "index = 3\nvalid = true\n";
  EXPECT_EQ(read_match_result(rf.string(), rb), rf.string() + ": missing key 'invalid_reason'");
  std::ofstream(rf) << "index = \"three\"\n";
  EXPECT_EQ(read_match_result(rf.string(), rb), rf.string() + ":1: key 'index' has the wrong type");
  fs::remove(f);
  fs::remove(rf);
}

TEST(FreePorts, SkipsAPortThatIsTaken) {
  const int first = find_free_port_triple(29500, 0, 50);
  ASSERT_GT(first, 0);
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_ANY);
  a.sin_port = htons(static_cast<unsigned short>(first + 1));  // the middle one of the triple
  ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a), 0);
  const int next = find_free_port_triple(29500, static_cast<unsigned>((first - 29500) / 10), 50);
  EXPECT_GT(next, 0);
  EXPECT_NE(next, first);
  EXPECT_EQ((next - 29500) % 10, 0);
  ::close(fd);
  EXPECT_EQ(find_free_port_triple(65530, 0, 10), -1);  // no room below 65535
}

TEST(Sbatch, CommandCarriesThePartitionTimeAndCpus) {
  SlurmOptions o;
  o.partition = "short";
  o.time_limit = "00:10:00";
  o.cpus_per_task = 2;
  o.max_parallel = 8;
  o.sbatch_args = {"--account=my lab"};
  EXPECT_EQ(sbatch_command(o, 500, "/home/u", "/out/%A_%a.log", {"/out/task.sh", "/out/l", "1"}),
            "sbatch '--parsable' '--array=0-499%8' '--job-name=fullback-series' '--chdir=/home/u' "
            "'--output=/out/%A_%a.log' '--partition=short' '--time=00:10:00' '--cpus-per-task=2' "
            "'--account=my lab' '/out/task.sh' '/out/l' '1'");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(parse_job_id("4711\n"), 4711);
  EXPECT_EQ(parse_job_id("sbatch: warning: x\n4712;cluster\n"), 4712);
  EXPECT_EQ(parse_job_id("sbatch: error: invalid partition\n"), -1);
  EXPECT_EQ(parse_job_id(""), -1);
}

/// The runner's configuration for a series on the fake server, through the fake Slurm.
struct FakeCluster {
  fs::path root;
  RunnerConfig cfg;

  explicit FakeCluster(const std::string& name) {
    root = fs::temp_directory_path() / ("fullback_slurm_" + name);
    fs::remove_all(root);
    fs::create_directories(root / "state");
    ::setenv("FAKE_SLURM_DIR", (root / "state").c_str(), 1);
    cfg.server = FAKE_SERVER;
    cfg.left_cmd = "sleep 60";  // teams that never finish: the task must stop them
    cfg.right_cmd = "true";
    cfg.team_exit_grace_seconds = 0.2;
    cfg.right_team_delay_seconds = 0.05;
    cfg.matches = 4;
    cfg.jobs = 2;
    cfg.base_port = 29300;
    cfg.alternate_sides = true;
    cfg.timeout_seconds = 20;
    cfg.out_dir = (root / "out").string();
    cfg.backend.kind = BackendKind::Slurm;
    SlurmOptions& s = cfg.backend.slurm;
    s.sbatch = FAKE_SBATCH;
    s.squeue = FAKE_SQUEUE;
    s.scancel = FAKE_SCANCEL;
    s.task_binary = FULLBACK_MATCH_TASK;
    s.poll_seconds = 0.1;
    s.partition = "fast";
    s.time_limit = "00:05:00";
    s.cpus_per_task = 2;
  }
  ~FakeCluster() {
    for (const char* v :
         {"FAKE_SLURM_DIR", "FAKE_SLURM_LOSE", "FAKE_SLURM_LOSE_ONCE", "FAKE_SLURM_REFUSE", "FAKE_SLURM_HOLD"})
      ::unsetenv(v);
    fs::remove_all(root);
  }
  std::string sbatch_log() const { return state_file("sbatch.log"); }
  std::string state_file(const char* name) const {
    std::ifstream in(root / "state" / name);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  /// How often each match was submitted (the lists the runner hands its arrays).
  std::map<int, int> submitted() const {
    std::map<int, int> n;
    for (const auto& e : fs::directory_iterator(fs::path(cfg.out_dir) / "slurm")) {
      if (e.path().extension() != ".list") continue;
      std::ifstream in(e.path());
      std::string line;
      while (std::getline(in, line)) ++n[std::stoi(line.substr(line.find(' ') + 1))];  // "ITEM INDEX SPEC"
    }
    return n;
  }
  int submissions() const {
    const std::string log = sbatch_log();
    return static_cast<int>(std::count(log.begin(), log.end(), '\n'));
  }
};

TEST(SlurmBackend, PlaysEveryMatchAsATaskAndMergesLikeTheLocalBackend) {
  FakeCluster c("same");
  int calls = 0;
  const auto slurm = run_series(c.cfg, [&](const std::vector<MatchResult>& done, int total) {
    ++calls;
    EXPECT_EQ(total, 4);
    EXPECT_EQ(done.size(), static_cast<std::size_t>(calls));
  });
  ASSERT_EQ(slurm.size(), 4u);
  EXPECT_EQ(calls, 4);
  EXPECT_EQ(c.submissions(), 1);
  const std::string log = c.sbatch_log();
  EXPECT_NE(log.find("--array=0-3"), std::string::npos) << log;
  EXPECT_NE(log.find("--partition=fast --time=00:05:00 --cpus-per-task=2"), std::string::npos) << log;
  for (const MatchResult& r : slurm) {
    ASSERT_TRUE(r.valid) << r.index << ": " << r.invalid_reason;
    EXPECT_TRUE(fs::exists(fs::path(c.cfg.out_dir) / ("match_" + std::to_string(r.index)) / "server.log"));
    EXPECT_TRUE(fs::exists(fs::path(c.cfg.out_dir) / ("match_" + std::to_string(r.index)) / "result.toml"));
  }

  RunnerConfig local_cfg = c.cfg;
  local_cfg.backend.kind = BackendKind::Local;
  local_cfg.out_dir = (c.root / "local").string();
  const auto local = run_series(local_cfg, nullptr);
  ASSERT_EQ(local.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(slurm[i].index, local[i].index);
    EXPECT_EQ(slurm[i].goals_for, local[i].goals_for) << i;  // alternate sides: 2-1, 1-2, ...
    EXPECT_EQ(slurm[i].goals_against, local[i].goals_against) << i;
    EXPECT_EQ(slurm[i].under_test_on_right, local[i].under_test_on_right) << i;
    EXPECT_EQ(slurm[i].disconnects, local[i].disconnects) << i;
    EXPECT_EQ(slurm[i].shots_note.empty(), local[i].shots_note.empty()) << i;
  }
  const MatchSummary a = summarize(slurm), b = summarize(local);
  EXPECT_EQ(a.wins, b.wins);
  EXPECT_EQ(a.losses, b.losses);
  EXPECT_EQ(a.valid, 4);
  EXPECT_EQ(a.goal_difference_distribution, b.goal_difference_distribution);
}

TEST(SlurmBackend, ALostTaskIsSubmittedAgainAndOneThatKeepsFailingIsAnInvalidMatch) {
  FakeCluster c("lost");
  ::setenv("FAKE_SLURM_LOSE_ONCE", "1", 1);
  ::setenv("FAKE_SLURM_LOSE", "3", 1);
  c.cfg.backend.slurm.max_retries = 1;
  int calls = 0;
  const auto results = run_series(c.cfg, [&](const std::vector<MatchResult>&, int) { ++calls; });
  ASSERT_EQ(results.size(), 4u);
  EXPECT_EQ(calls, 4);
  // First all four, then 1 and 3 again (together or apart, as they are found); 3 is out of
  // retries after its second attempt.
  EXPECT_EQ(c.submitted(), (std::map<int, int>{{0, 1}, {1, 2}, {2, 1}, {3, 2}})) << c.sbatch_log();
  EXPECT_TRUE(results[0].valid);
  EXPECT_TRUE(results[1].valid) << results[1].invalid_reason;
  EXPECT_TRUE(results[2].valid);
  EXPECT_FALSE(results[3].valid);
  EXPECT_NE(results[3].invalid_reason.find("slurm task failed 2 times"), std::string::npos)
      << results[3].invalid_reason;
  EXPECT_NE(results[3].invalid_reason.find("CANCELLED DUE TO NODE FAILURE"), std::string::npos)
      << results[3].invalid_reason;
  EXPECT_NE(results[3].invalid_reason.find("slurm/logs/match_3.log"), std::string::npos) << results[3].invalid_reason;
  const MatchSummary s = summarize(results);
  EXPECT_EQ(s.valid, 3);
  EXPECT_EQ(s.invalid, 1);
}

TEST(SlurmBackend, ARefusedSubmissionMakesEveryMatchInvalidWithSbatchsMessage) {
  FakeCluster c("refused");
  ::setenv("FAKE_SLURM_REFUSE", "1", 1);
  c.cfg.matches = 2;
  c.cfg.backend.slurm.max_retries = 1;
  const auto results = run_series(c.cfg, nullptr);
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(c.submissions(), 2);  // the first try and one retry
  for (const MatchResult& r : results) {
    EXPECT_FALSE(r.valid);
    EXPECT_NE(r.invalid_reason.find("sbatch failed: sbatch: error: Batch job submission failed: Invalid partition"),
              std::string::npos)
        << r.invalid_reason;
  }
}

TEST(SlurmBackend, ABatchPlaysMatchesOfSeveralSeriesInOneArray) {
  FakeCluster c("batch");
  MatchBatch batch;
  RunnerConfig a = c.cfg, b = c.cfg;
  a.out_dir = (c.root / "arm_a").string();
  a.matches = 2;
  b.out_dir = (c.root / "arm_b").string();
  b.matches = 1;
  b.alternate_sides = false;
  batch.series = {a, b};
  batch.matches = {{0, 0}, {1, 0}, {0, 1}};
  batch.work_dir = c.root / "work";
  std::vector<std::size_t> finished;
  const auto results = run_slurm_batch(c.cfg.backend.slurm, batch, [&](std::size_t item, const MatchResult& r) {
    finished.push_back(item);
    EXPECT_EQ(r.index, batch.matches[item].index);
  });
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(c.submissions(), 1);
  std::sort(finished.begin(), finished.end());
  EXPECT_EQ(finished, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(results[0].index, 0);
  EXPECT_EQ(results[1].index, 0);
  EXPECT_EQ(results[2].index, 1);
  for (const MatchResult& r : results) EXPECT_TRUE(r.valid) << r.invalid_reason;
  EXPECT_TRUE(results[2].under_test_on_right);  // series a alternates: its match 1 is on the right
  EXPECT_TRUE(fs::exists(c.root / "arm_a" / "match_0" / "result.toml"));
  EXPECT_TRUE(fs::exists(c.root / "arm_a" / "match_1" / "result.toml"));
  EXPECT_TRUE(fs::exists(c.root / "arm_b" / "match_0" / "result.toml"));
  EXPECT_TRUE(fs::exists(c.root / "work" / "logs" / "match_2.log"));
}

TEST(SlurmBackend, AnInterruptCancelsTheJobsAndReportsWhatFinished) {
  FakeCluster c("interrupt");
  ::setenv("FAKE_SLURM_HOLD", "1", 1);  // the tasks wait in the queue for ever
  c.cfg.matches = 3;
  const pthread_t runner = ::pthread_self();
  std::thread ctrl_c([runner] {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ::pthread_kill(runner, SIGINT);
  });
  const auto results = run_series(c.cfg, nullptr);
  ctrl_c.join();
  ASSERT_EQ(results.size(), 3u);
  for (const MatchResult& r : results) {
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(r.invalid_reason, "series interrupted before its task finished");
  }
  EXPECT_EQ(c.state_file("scancel.log"), "1\n");  // the one job it submitted
  // The signal was the runner's to take: this process is still here, its mask as before.
  sigset_t now;
  ::pthread_sigmask(SIG_SETMASK, nullptr, &now);
  EXPECT_FALSE(sigismember(&now, SIGINT));
}

TEST(SlurmBackend, AMissingTaskBinaryIsNamedBeforeAnythingIsSubmitted) {
  FakeCluster c("nobinary");
  c.cfg.backend.slurm.task_binary = (c.root / "no-such-task").string();
  const auto results = run_series(c.cfg, nullptr);
  ASSERT_EQ(results.size(), 4u);
  EXPECT_EQ(c.submissions(), 0);
  EXPECT_EQ(results[0].invalid_reason, "task binary " + (c.root / "no-such-task").string() + " is not an executable file");
}

}  // namespace
}  // namespace fullback::match
