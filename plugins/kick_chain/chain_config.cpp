#include <fullback/kick_chain/chain_config.h>
#include <fullback/kick_chain/chain_types.h>

#include <fstream>
#include <optional>
#include <sstream>

namespace fullback::kick_chain {
namespace {

// Reads each key from the role's own params, else from the params file, else the fallback.
class LayeredParams {
 public:
  LayeredParams(const Params& own, const Params* file) : own_(own), file_(file) {}

  template <class T>
  T get(std::string_view key, const ParamOptions<T>& opt) const {
    // Both are read: that validates the file's value and marks the key read in each table.
    const T own = own_.get<T>(key, opt);
    if (file_ && file_->has(key)) {
      T from_file = file_->get<T>(key, opt);
      if (!own_.has(key)) return from_file;
    }
    return own;
  }

  Samples samples(std::string_view key, std::vector<double> fallback, double min, double max) const {
    const Params& src = (!own_.has(key) && file_ && file_->has(key)) ? *file_ : own_;
    const auto v = get<std::vector<double>>(key, {.min = min, .max = max, .fallback = std::move(fallback)});
    if (v.empty() || v.size() > static_cast<std::size_t>(kMaxSamples)) {
      const ParamValue* pv = src.find(key);
      throw ParamError((pv ? pv->where.str() : std::string("<params>")) + ": key '" + std::string(key) + "' for " +
                       src.owner() + " needs 1 to " + std::to_string(kMaxSamples) + " values, has " +
                       std::to_string(v.size()));
    }
    Samples s;
    for (double x : v) s.v[static_cast<std::size_t>(s.n++)] = x;
    return s;
  }

 private:
  const Params& own_;
  const Params* file_;
};

std::optional<Params> load_params_file(const Params& p) {
  const std::string path = p.get_path("params_file", {.fallback = std::string{}});
  if (path.empty()) return std::nullopt;
  std::ifstream in(path);
  if (!in) {
    const ParamValue* pv = p.find("params_file");
    throw ParamError((pv ? pv->where.str() : std::string("<params>")) + ": key 'params_file' for " + p.owner() +
                     ": cannot read '" + path + "'");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return Params::from_toml(text.str(), path, p.owner() + " (params_file)");
}

}  // namespace

ChainConfig ChainConfig::from_params(const Params& p) {
  const std::optional<Params> file = load_params_file(p);
  const LayeredParams r(p, file ? &*file : nullptr);
  ChainConfig c;
  // Each key's fallback is its default, the member's initial value.
#define FULLBACK_CHAIN_READ_NUM(key, type, def, lo, hi, doc) \
  c.key = r.get<type>(#key, {.min = lo, .max = hi, .fallback = c.key});
#define FULLBACK_CHAIN_READ_LIST(key, lo, hi, doc, ...) \
  c.key = r.samples(#key, std::vector<double>(c.key.begin(), c.key.end()), lo, hi);
#define FULLBACK_CHAIN_READ_FLAG(key, def, doc) c.key = r.get<bool>(#key, {.fallback = c.key});
#define FULLBACK_CHAIN_READ_EVAL(key, type, def, lo, hi, doc) \
  c.eval.key = r.get<type>("eval_" #key, {.min = lo, .max = hi, .fallback = c.eval.key});
  FULLBACK_CHAIN_PARAMS(FULLBACK_CHAIN_READ_NUM, FULLBACK_CHAIN_READ_LIST, FULLBACK_CHAIN_READ_FLAG)
  FULLBACK_CHAIN_EVAL_PARAMS(FULLBACK_CHAIN_READ_EVAL)
#undef FULLBACK_CHAIN_READ_NUM
#undef FULLBACK_CHAIN_READ_LIST
#undef FULLBACK_CHAIN_READ_FLAG
#undef FULLBACK_CHAIN_READ_EVAL

  if (c.pass_min_dist >= c.pass_max_dist) {
    const ParamValue* pv = p.find("pass_min_dist");
    throw ParamError((pv ? pv->where.str() : p.table_pos().str()) + ": key 'pass_min_dist' for " + p.owner() +
                     " must be below pass_max_dist");
  }
  if (file) {
    std::vector<std::string> declared;
    for (const ParamSpec& s : kChainParamSpecs) declared.emplace_back(s.name);
    file->check_all_read(declared);  // typos in the params file are errors too
  }
  return c;
}

}  // namespace fullback::kick_chain
