#include <fullback/match/backend_options.h>

#include <cstdlib>

#include <toml++/toml.h>

namespace fullback::match {

std::string_view backend_name(BackendKind kind) { return kind == BackendKind::Slurm ? "slurm" : "local"; }

std::string_view backend_usage() {
  return R"(  --backend B           where matches run: local (this machine, default) or slurm (an array job;
                        docs/cluster.md)
  --backend-config FILE TOML with backend = "slurm" and a [slurm] table (partition, time,
                        cpus_per_task, sbatch_args, max_retries, max_parallel, ...)
  --slurm-partition P   sbatch --partition
  --slurm-time T        sbatch --time per match task, e.g. 00:30:00
  --slurm-cpus N        sbatch --cpus-per-task
  --slurm-arg ARG       further sbatch option, e.g. --account=X (repeatable)
  --slurm-retries N     re-submit a task that left no result up to N times (default 2)
  --slurm-max-parallel N  at most N tasks at once (default: no limit)
  --slurm-poll S        seconds between looks at the queue (default 5)
  --task-binary PATH    fullback-match-task on the nodes (default: next to this program)
)";
}

namespace {

bool parse_int(std::string_view v, int& out) {
  const std::string s(v);
  char* end = nullptr;
  const long n = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || n < 0 || n > 1000000) return false;
  out = static_cast<int>(n);
  return true;
}

bool parse_seconds(std::string_view v, double& out) {
  const std::string s(v);
  char* end = nullptr;
  const double d = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !(d > 0 && d <= 3600)) return false;
  out = d;
  return true;
}

bool parse_kind(std::string_view v, BackendKind& out) {
  if (v == "local") out = BackendKind::Local;
  else if (v == "slurm") out = BackendKind::Slurm;
  else return false;
  return true;
}

}  // namespace

OptionParse parse_backend_option(int argc, char** argv, int& i, BackendOptions& out, std::string& error) {
  const std::string_view a = argv[i];
  static constexpr std::string_view kOptions[] = {"--backend",   "--backend-config",     "--slurm-partition",
                                                  "--slurm-time", "--slurm-cpus",        "--slurm-arg",
                                                  "--slurm-retries", "--slurm-max-parallel", "--slurm-poll",
                                                  "--task-binary"};
  bool mine = false;
  for (std::string_view o : kOptions) mine = mine || a == o;
  if (!mine) return OptionParse::NotMine;
  if (i + 1 >= argc) {
    error = std::string(a) + " needs a value";
    return OptionParse::Error;
  }
  const std::string_view v = argv[++i];
  auto bad = [&](std::string_view what) {
    error = std::string(a) + ": '" + std::string(v) + "' is not " + std::string(what);
    return OptionParse::Error;
  };
  SlurmOptions& s = out.slurm;
  if (a == "--backend") {
    if (!parse_kind(v, out.kind)) return bad("a backend (local or slurm)");
  } else if (a == "--backend-config") {
    error = load_backend_toml(std::string(v), out);
    if (!error.empty()) return OptionParse::Error;
  } else if (a == "--slurm-partition") s.partition = v;
  else if (a == "--slurm-time") s.time_limit = v;
  else if (a == "--slurm-cpus") {
    if (!parse_int(v, s.cpus_per_task)) return bad("a number of CPUs");
  } else if (a == "--slurm-arg") s.sbatch_args.emplace_back(v);
  else if (a == "--slurm-retries") {
    if (!parse_int(v, s.max_retries)) return bad("a number of retries");
  } else if (a == "--slurm-max-parallel") {
    if (!parse_int(v, s.max_parallel)) return bad("a number of tasks");
  } else if (a == "--slurm-poll") {
    if (!parse_seconds(v, s.poll_seconds)) return bad("a number of seconds in (0, 3600]");
  } else if (a == "--task-binary") s.task_binary = v;
  return OptionParse::Ok;
}

std::string load_backend_toml(const std::string& path, BackendOptions& out) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    return path + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description());
  }
  auto where = [&](const toml::node& n, std::string_view key) {
    return path + ":" + std::to_string(n.source().begin.line) + ": " + std::string(key);
  };
  if (const toml::node* b = root.get("backend")) {
    const auto v = b->value<std::string>();
    if (!v || !parse_kind(*v, out.kind)) return where(*b, "backend") + " must be \"local\" or \"slurm\"";
  }
  const toml::node* section = root.get("slurm");
  if (!section) return {};
  const toml::table* t = section->as_table();
  if (!t) return where(*section, "slurm") + " must be a table";
  SlurmOptions& s = out.slurm;
  for (const auto& [key, node] : *t) {
    const std::string_view k = key.str();
    auto text = [&](std::string& dst) {
      const auto v = node.value<std::string>();
      if (!v) return where(node, "slurm." + std::string(k)) + " must be a string";
      dst = *v;
      return std::string{};
    };
    auto count = [&](int& dst, int lo) {
      const auto v = node.value<int64_t>();
      if (!v || *v < lo || *v > 1000000)
        return where(node, "slurm." + std::string(k)) + " must be an integer >= " + std::to_string(lo);
      dst = static_cast<int>(*v);
      return std::string{};
    };
    std::string err;
    if (k == "partition") err = text(s.partition);
    else if (k == "time") err = text(s.time_limit);
    else if (k == "job_name") err = text(s.job_name);
    else if (k == "task_binary") err = text(s.task_binary);
    else if (k == "cpus_per_task") err = count(s.cpus_per_task, 0);
    else if (k == "max_retries") err = count(s.max_retries, 0);
    else if (k == "max_parallel") err = count(s.max_parallel, 0);
    else if (k == "max_array_size") err = count(s.max_array_size, 1);
    else if (k == "poll_seconds") {
      const auto v = node.value<double>();
      if (!v || !(*v > 0 && *v <= 3600)) err = where(node, "slurm.poll_seconds") + " must be seconds in (0, 3600]";
      else s.poll_seconds = *v;
    } else if (k == "sbatch_args") {
      const toml::array* arr = node.as_array();
      if (!arr) err = where(node, "slurm.sbatch_args") + " must be an array of strings";
      else {
        s.sbatch_args.clear();
        for (const toml::node& e : *arr) {
          const auto v = e.value<std::string>();
          if (!v) {
            err = where(e, "slurm.sbatch_args") + " must be an array of strings";
            break;
          }
          s.sbatch_args.push_back(*v);
        }
      }
    } else {
      err = where(node, "slurm." + std::string(k)) + " is not a known key";
    }
    if (!err.empty()) return err;
  }
  return {};
}

}  // namespace fullback::match
