#include <fullback/match/slurm_backend.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include <pthread.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fullback/match/series_spec.h>

namespace fullback::match {

namespace fs = std::filesystem;

std::string shell_quote(const std::string& word) {
  std::string out = "'";
  for (char c : word) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

std::string sbatch_command(const SlurmOptions& opt, int tasks, const std::string& chdir, const std::string& log_pattern,
                           const std::vector<std::string>& script_and_args) {
  std::string array = "0-" + std::to_string(std::max(0, tasks - 1));
  if (opt.max_parallel > 0) array += "%" + std::to_string(opt.max_parallel);
  std::vector<std::string> words = {opt.sbatch,          "--parsable",         "--array=" + array,
                                    "--job-name=" + opt.job_name, "--chdir=" + chdir, "--output=" + log_pattern};
  if (!opt.partition.empty()) words.push_back("--partition=" + opt.partition);
  if (!opt.time_limit.empty()) words.push_back("--time=" + opt.time_limit);
  if (opt.cpus_per_task > 0) words.push_back("--cpus-per-task=" + std::to_string(opt.cpus_per_task));
  for (const std::string& a : opt.sbatch_args) words.push_back(a);
  for (const std::string& a : script_and_args) words.push_back(a);
  std::string cmd;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i) cmd += ' ';
    // The client command itself may be a path with arguments of its own (a test's fake).
    cmd += i == 0 ? words[i] : shell_quote(words[i]);
  }
  return cmd;
}

long parse_job_id(const std::string& out) {
  // --parsable prints the id (and ";cluster" on a federation) on the last non-empty line;
  // warnings may come before it.
  std::istringstream in(out);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  const std::size_t b = last.find_first_not_of(" \t");
  if (b == std::string::npos) return -1;
  std::size_t e = b;
  long id = 0;
  while (e < last.size() && last[e] >= '0' && last[e] <= '9' && e - b < 12) id = id * 10 + (last[e++] - '0');
  if (e == b || (e < last.size() && last[e] != ';' && last[e] != '\r' && last[e] != ' ')) return -1;
  return id;
}

std::string default_task_binary() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return (self.parent_path() / "fullback-match-task").string();
}

namespace {


struct CommandOutput {
  int status = -1;  ///< exit code, -1 when it could not run or was killed
  std::string text; ///< stdout and stderr together
};

CommandOutput run_command(const std::string& cmd) {
  CommandOutput r;
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.text.append(buf, n);
  const int st = ::pclose(p);
  r.status = (st != -1 && WIFEXITED(st)) ? WEXITSTATUS(st) : -1;
  return r;
}

std::string first_line(const std::string& text) {
  std::string s = text.substr(0, text.find('\n'));
  if (s.size() > 300) s.resize(300);
  return s;
}

/// The last line of a log that says something (not our own attempt markers), or "".
std::string last_words(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos && !line.starts_with("== attempt")) last = line;
  if (last.size() > 300) last.resize(300);
  return last;
}

/// Holds SIGINT and SIGTERM for the calling thread while the runner waits, so that Ctrl-C (or
/// a job's own end) cancels the submitted tasks instead of leaving them on the cluster; the
/// previous signal mask comes back with the object.
class InterruptWatch {
 public:
  InterruptWatch() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set_, &old_);
  }
  InterruptWatch(const InterruptWatch&) = delete;
  InterruptWatch& operator=(const InterruptWatch&) = delete;
  ~InterruptWatch() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

  /// Waits up to `seconds`; the signal's number when one came, else 0.
  int wait(double seconds) {
    timespec t{};
    t.tv_sec = static_cast<time_t>(seconds);
    t.tv_nsec = static_cast<long>((seconds - static_cast<double>(t.tv_sec)) * 1e9);
    const int sig = sigtimedwait(&set_, nullptr, &t);
    return sig > 0 ? sig : 0;
  }

 private:
  sigset_t set_{};
  sigset_t old_{};
};

/// One match's way through the queue.
struct Task {
  std::size_t item = 0;    ///< its place in the batch
  int attempts = 0;        ///< submissions so far
  long job = -1;           ///< array job of the current attempt
  int array_index = 0;     ///< its task id in that array
  int missing_polls = 0;   ///< polls since it left the queue without a result
  bool done = false;
  std::string last_failure;
};

class SlurmRun {
 public:
  SlurmRun(const SlurmOptions& opt, const MatchBatch& batch, const MatchDoneFn& done)
      : opt_(opt), batch_(batch), done_(done) {}

  std::vector<MatchResult> run() {
    const std::size_t n = batch_.matches.size();
    dir_ = fs::absolute(batch_.work_dir);
    logs_ = dir_ / "logs";
    results_.resize(n);
    tasks_.resize(n);
    for (std::size_t k = 0; k < n; ++k) tasks_[k].item = k;
    if (n == 0) return {};
    if (std::string why = prepare(); !why.empty()) {
      for (Task& t : tasks_) finish_invalid(t, why);
      return std::move(results_);
    }
    std::vector<std::size_t> todo;
    for (std::size_t k = 0; k < n; ++k) todo.push_back(k);
    InterruptWatch interrupts;
    submit(todo);
    int squeue_failures = 0;
    while (finished_ < n) {
      if (const int sig = interrupts.wait(opt_.poll_seconds)) {
        std::fprintf(stderr, "\nslurm: %s, cancelling the series' jobs\n", sig == SIGINT ? "interrupted" : "terminated");
        cancel_all();
        for (Task& t : tasks_)
          if (!t.done && !collect(t)) finish_invalid(t, "series interrupted before its task finished");
        break;
      }
      std::set<std::pair<long, int>> queued;
      const CommandOutput q = run_command(opt_.squeue + " --me -h -r -o '%F %K'");
      if (q.status != 0) {
        // A busy controller answers late; keep waiting, but not for ever.
        if (++squeue_failures == 1 || squeue_failures % 12 == 0)
          std::fprintf(stderr, "\nslurm: squeue failed (%s); still waiting\n", first_line(q.text).c_str());
        if (squeue_failures >= 120) {
          for (Task& t : tasks_)
            if (!t.done) finish_invalid(t, "squeue kept failing: " + first_line(q.text));
          cancel_all();
          break;
        }
        continue;
      }
      squeue_failures = 0;
      std::istringstream in(q.text);
      long job = 0;
      int k = 0;
      while (in >> job >> k) queued.insert({job, k});
      std::vector<std::size_t> again;
      for (Task& t : tasks_) {
        if (t.done) continue;
        if (collect(t)) continue;
        if (queued.count({t.job, t.array_index})) {
          t.missing_polls = 0;
          continue;
        }
        // Out of the queue without a result: give a shared file system two polls to show it.
        if (++t.missing_polls < 2) continue;
        t.last_failure = failure_of(t);
        if (t.attempts <= opt_.max_retries) again.push_back(t.item);
        else
          finish_invalid(t, "slurm task failed " + std::to_string(t.attempts) + " times (last: " + t.last_failure +
                                "); log: " + match_log(t.item).string());
      }
      if (!again.empty()) {
        std::fprintf(stderr, "\nslurm: %zu task(s) left no result, submitting them again\n", again.size());
        submit(again);
      }
    }
    return std::move(results_);
  }

 private:
  const BatchMatch& match_of(std::size_t item) const { return batch_.matches[item]; }
  fs::path result_file(std::size_t item) const {
    const BatchMatch& m = match_of(item);
    return fs::absolute(batch_.series[m.series].out_dir) / ("match_" + std::to_string(m.index)) / "result.toml";
  }
  fs::path match_log(std::size_t item) const { return logs_ / ("match_" + std::to_string(item) + ".log"); }
  fs::path job_log(long job, int k) const {
    return logs_ / ("job_" + std::to_string(job) + "_" + std::to_string(k) + ".out");
  }
  fs::path spec_file(std::size_t series) const {
    return batch_.series.size() == 1 ? dir_ / "series.toml" : dir_ / ("series_" + std::to_string(series) + ".toml");
  }

  /// Writes the series and the task script; returns why the batch cannot be submitted, or "".
  std::string prepare() {
    std::error_code ec;
    fs::create_directories(logs_, ec);
    if (ec) return "cannot create " + logs_.string() + ": " + ec.message();
    std::string task_bin = opt_.task_binary.empty() ? default_task_binary() : opt_.task_binary;
    if (task_bin.empty()) return "cannot find fullback-match-task (give --task-binary)";
    task_bin = fs::absolute(task_bin).string();
    if (::access(task_bin.c_str(), X_OK) != 0) return "task binary " + task_bin + " is not an executable file";
    for (const BatchMatch& m : batch_.matches)
      if (m.series >= batch_.series.size() || m.index < 0 || m.index >= batch_.series[m.series].matches)
        return "match " + std::to_string(m.index) + " of series " + std::to_string(m.series) + " is not in the batch";
    // A result from an earlier run in the same folders must not count for this one.
    for (std::size_t k = 0; k < batch_.matches.size(); ++k) {
      fs::remove(result_file(k), ec);
      fs::remove(match_log(k), ec);
    }
    for (std::size_t s = 0; s < batch_.series.size(); ++s) {
      RunnerConfig spec = batch_.series[s];
      spec.out_dir = fs::absolute(spec.out_dir).string();
      std::ofstream f(spec_file(s));
      write_series_spec(f, spec);
      if (!f) return "cannot write " + spec_file(s).string();
    }
    script_ = dir_ / "task.sh";
    std::ofstream s(script_);
    s << "#!/bin/sh\n"
         "# One match per array task (fullback-match --backend slurm).\n"
         "# $1: the submission's list, line k+1 for array task k: \"ITEM INDEX SPEC\" (match INDEX\n"
         "# of the series in SPEC, the batch's ITEM-th match); $2: the attempt.\n"
         "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" \"$1\")\n"
         "if [ -z \"$line\" ]; then echo \"no match for array task $SLURM_ARRAY_TASK_ID in $1\" >&2; exit 2; fi\n"
         "item=${line%% *}; rest=${line#* }; index=${rest%% *}; spec=${rest#* }\n"
         "log="
      << shell_quote(logs_.string())
      << "/match_$item.log\n"
         "echo \"== attempt $2 on $(hostname) job ${SLURM_ARRAY_JOB_ID:-?} task $SLURM_ARRAY_TASK_ID\" >> \"$log\"\n"
         "exec "
      << shell_quote(task_bin) << " --spec \"$spec\" --index \"$index\" >> \"$log\" 2>&1\n";
    s.close();
    if (!s) return "cannot write " + script_.string();
    fs::permissions(script_, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                 fs::perms::others_read | fs::perms::others_exec, ec);
    return {};
  }

  /// Submits the matches in arrays of at most max_array_size tasks.
  void submit(const std::vector<std::size_t>& items) {
    const std::size_t chunk = static_cast<std::size_t>(std::max(1, opt_.max_array_size));
    for (std::size_t b = 0; b < items.size(); b += chunk) {
      const std::vector<std::size_t> part(items.begin() + static_cast<long>(b),
                                          items.begin() + static_cast<long>(std::min(items.size(), b + chunk)));
      const fs::path list = dir_ / ("submission_" + std::to_string(submissions_++) + ".list");
      int attempt = 0;
      {
        std::ofstream f(list);
        for (std::size_t k : part) {
          f << k << ' ' << match_of(k).index << ' ' << spec_file(match_of(k).series).string() << '\n';
          attempt = std::max(attempt, tasks_[k].attempts);
        }
      }
      const std::string cmd = sbatch_command(opt_, static_cast<int>(part.size()), fs::current_path().string(),
                                             (logs_ / "job_%A_%a.out").string(),
                                             {script_.string(), list.string(), std::to_string(attempt + 1)});
      const CommandOutput r = run_command(cmd);
      const long job = r.status == 0 ? parse_job_id(r.text) : -1;
      if (job < 0) {
        const std::string why = "sbatch failed: " + first_line(r.text.empty() ? "exit " + std::to_string(r.status) : r.text);
        std::fprintf(stderr, "slurm: %s\n", why.c_str());
        for (std::size_t k : part) {
          Task& t = tasks_[k];
          ++t.attempts;
          t.last_failure = why;
          // Nothing was queued: the next poll sees it missing and decides on a retry.
          t.job = -1;
          t.missing_polls = 1;
        }
        continue;
      }
      std::fprintf(stderr, "slurm: job %ld, %zu match task(s)\n", job, part.size());
      jobs_.push_back(job);
      for (std::size_t i = 0; i < part.size(); ++i) {
        Task& t = tasks_[part[i]];
        ++t.attempts;
        t.job = job;
        t.array_index = static_cast<int>(i);
        t.missing_polls = 0;
      }
    }
  }

  /// Takes the task's result when its file is there; true when the task is finished.
  bool collect(Task& t) {
    const fs::path f = result_file(t.item);
    std::error_code ec;
    if (!fs::exists(f, ec)) return false;
    MatchResult r;
    const std::string err = read_match_result(f.string(), r);
    if (!err.empty() || r.index != match_of(t.item).index) {
      // A broken result is a failed task: it is run again like one that left none.
      fs::remove(f, ec);
      t.missing_polls = 1;
      t.last_failure = err.empty() ? f.string() + ": result of match " + std::to_string(r.index) : err;
      return false;
    }
    finish(t, std::move(r));
    return true;
  }

  std::string failure_of(const Task& t) const {
    if (t.job < 0 && !t.last_failure.empty()) return t.last_failure;
    // Slurm's own words (time limit, node failure, cancel) are in the job's output file, the
    // task's in its match log.
    std::string why = t.job >= 0 ? last_words(job_log(t.job, t.array_index)) : "";
    const std::string task = last_words(match_log(t.item));
    if (!task.empty()) why = why.empty() ? task : why + " / " + task;
    if (why.empty()) why = "no result and no output (cancelled, node failure or time limit?)";
    return why;
  }

  void finish(Task& t, MatchResult r) {
    t.done = true;
    results_[t.item] = std::move(r);
    ++finished_;
    if (done_) done_(t.item, results_[t.item]);
  }

  void finish_invalid(Task& t, const std::string& why) {
    MatchResult r;
    r.index = match_of(t.item).index;
    r.invalid_reason = why;
    finish(t, std::move(r));
  }

  void cancel_all() {
    if (jobs_.empty()) return;
    std::string cmd = opt_.scancel;
    for (long job : jobs_) {
      cmd += ' ';
      cmd += std::to_string(job);
    }
    run_command(cmd);
  }

  const SlurmOptions& opt_;
  const MatchBatch& batch_;
  const MatchDoneFn& done_;
  fs::path dir_, logs_, script_;
  std::vector<Task> tasks_;
  std::vector<MatchResult> results_;
  std::vector<long> jobs_;
  std::size_t finished_ = 0;
  int submissions_ = 0;
};

}  // namespace

std::vector<MatchResult> run_slurm_batch(const SlurmOptions& options, const MatchBatch& batch,
                                         const MatchDoneFn& done) {
  return SlurmRun(options, batch, done).run();
}

std::vector<MatchResult> SlurmBackend::run(const RunnerConfig& cfg, const ProgressFn& progress) {
  MatchBatch batch;
  batch.series = {cfg};
  for (int i = 0; i < cfg.matches; ++i) batch.matches.push_back({0, i});
  batch.work_dir = fs::path(cfg.out_dir) / "slurm";
  // Progress in finishing order, as the local backend reports it; the result in match order.
  std::vector<MatchResult> done;
  return run_slurm_batch(opt_, batch, [&](std::size_t, const MatchResult& r) {
    done.push_back(r);
    if (progress) progress(done, cfg.matches);
  });
}

}  // namespace fullback::match
