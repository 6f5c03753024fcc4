// Params: typed, range-checked reads of a plugin's TOML table. toml++ is used here only
// (privately), so plugins never see it.
#include <fullback/sdk/plugin_params.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include <toml++/toml.h>

namespace fullback {

std::string SourcePos::str() const {
  if (file.empty()) return line > 0 ? "<params>:" + std::to_string(line) + ":" + std::to_string(column) : "<params>";
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

ParamError::ParamError(const std::string& msg) : std::runtime_error(msg) {}
ParamError::~ParamError() = default;

Params::Params() : owner_("plugin") {}
Params::Params(std::map<std::string, ParamValue, std::less<>> values, std::string owner, SourcePos table_pos)
    : values_(std::move(values)), owner_(std::move(owner)), table_pos_(std::move(table_pos)) {}
Params::Params(const Params&) = default;
Params& Params::operator=(const Params&) = default;
Params::Params(Params&&) noexcept = default;
Params& Params::operator=(Params&&) noexcept = default;
Params::~Params() = default;

namespace {

SourcePos pos_of(const toml::node& n, std::string_view fallback_file) {
  const auto& src = n.source();
  SourcePos p;
  p.file = src.path ? *src.path : std::string(fallback_file);
  p.line = static_cast<int>(src.begin.line);
  p.column = static_cast<int>(src.begin.column);
  return p;
}

SourcePos pos_of_key(const toml::key& k, std::string_view fallback_file) {
  const auto& src = k.source();
  return SourcePos{src.path ? *src.path : std::string(fallback_file), static_cast<int>(src.begin.line),
                   static_cast<int>(src.begin.column)};
}

const char* type_name(const ParamValueData& d) {
  switch (d.index()) {
    case 0: return "bool";
    case 1: return "integer";
    case 2: return "float";
    case 3: return "string";
    default: return "number array";
  }
}

std::string fmt_num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

Params Params::from_toml(std::string_view text, std::string_view source_name, std::string owner) {
  toml::table table;
  try {
    table = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    SourcePos p{std::string(source_name), static_cast<int>(e.source().begin.line), static_cast<int>(e.source().begin.column)};
    throw ParamError(p.str() + ": " + std::string(e.description()));
  }
  std::map<std::string, ParamValue, std::less<>> values;
  for (const auto& [key, node] : table) {
    ParamValue v;
    v.where = pos_of(node, source_name);
    v.key_where = key.source().begin.line > 0 ? pos_of_key(key, source_name) : v.where;
    if (auto b = node.value_exact<bool>()) v.data = *b;
    else if (auto i = node.value_exact<std::int64_t>()) v.data = *i;
    else if (auto d = node.value_exact<double>()) v.data = *d;
    else if (auto s = node.value_exact<std::string>()) v.data = *s;
    else if (const auto* arr = node.as_array()) {
      std::vector<double> xs;
      for (const auto& el : *arr) {
        auto x = el.value<double>();
        if (!x) throw ParamError(pos_of(el, source_name).str() + ": key '" + std::string(key.str()) + "' for " + owner + ": arrays hold numbers only");
        xs.push_back(*x);
      }
      v.data = std::move(xs);
    } else {
      throw ParamError(v.where.str() + ": key '" + std::string(key.str()) + "' for " + owner + ": tables are not parameters");
    }
    values.emplace(std::string(key.str()), std::move(v));
  }
  return Params(std::move(values), std::move(owner), SourcePos{std::string(source_name), 1, 1});
}

bool Params::has(std::string_view key) const { return values_.find(key) != values_.end(); }

const ParamValue* Params::find(std::string_view key) const {
  auto it = values_.find(key);
  return it == values_.end() ? nullptr : &it->second;
}

std::vector<std::string> Params::keys() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : values_) out.push_back(k);
  return out;
}

std::vector<std::string> Params::keys_read() const { return {read_.begin(), read_.end()}; }

namespace {

template <class T>
constexpr const char* wanted_name() {
  if constexpr (std::is_same_v<T, bool>) return "a bool";
  else if constexpr (std::is_same_v<T, std::string>) return "a string";
  else if constexpr (std::is_same_v<T, std::vector<double>>) return "an array of numbers";
  else if constexpr (std::is_integral_v<T>) return "an integer";
  else return "a number";
}

}  // namespace

template <class T>
T Params::get(std::string_view key, const ParamOptions<T>& opt) const {
  read_.emplace(key);
  const ParamValue* v = find(key);
  const auto where_key = [&](const SourcePos& p) { return p.str() + ": key '" + std::string(key) + "' for " + owner_; };
  if (!v) {
    if (opt.fallback) return *opt.fallback;
    throw ParamError(where_key(table_pos_) + " is required but missing");
  }
  const auto wrong_type = [&]() -> ParamError {
    return ParamError(where_key(v->where) + " must be " + wanted_name<T>() + " (got " + type_name(v->data) + ")");
  };
  const auto check_range = [&](double x) {
    if ((opt.min && x < *opt.min) || (opt.max && x > *opt.max)) {
      const std::string lo = opt.min ? fmt_num(*opt.min) : "-inf";
      const std::string hi = opt.max ? fmt_num(*opt.max) : "inf";
      throw ParamError(where_key(v->where) + " = " + fmt_num(x) + " is out of range [" + lo + ", " + hi + "]");
    }
  };
  if constexpr (std::is_same_v<T, bool>) {
    if (const auto* b = std::get_if<bool>(&v->data)) return *b;
    throw wrong_type();
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (const auto* s = std::get_if<std::string>(&v->data)) return *s;
    throw wrong_type();
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    if (const auto* xs = std::get_if<std::vector<double>>(&v->data)) {
      for (double x : *xs) check_range(x);
      return *xs;
    }
    throw wrong_type();
  } else if constexpr (std::is_integral_v<T>) {
    const auto* i = std::get_if<std::int64_t>(&v->data);
    if (!i) throw wrong_type();
    if (*i < static_cast<std::int64_t>(std::numeric_limits<T>::min()) || *i > static_cast<std::int64_t>(std::numeric_limits<T>::max()))
      throw ParamError(where_key(v->where) + " = " + std::to_string(*i) + " does not fit an int");
    check_range(static_cast<double>(*i));
    return static_cast<T>(*i);
  } else {
    double x = 0;
    if (const auto* d = std::get_if<double>(&v->data)) x = *d;
    else if (const auto* i = std::get_if<std::int64_t>(&v->data)) x = static_cast<double>(*i);
    else throw wrong_type();
    if (!std::isfinite(x)) throw ParamError(where_key(v->where) + " must be a finite number");
    check_range(x);
    return x;
  }
}

template bool Params::get<bool>(std::string_view, const ParamOptions<bool>&) const;
template int Params::get<int>(std::string_view, const ParamOptions<int>&) const;
template std::int64_t Params::get<std::int64_t>(std::string_view, const ParamOptions<std::int64_t>&) const;
template double Params::get<double>(std::string_view, const ParamOptions<double>&) const;
template std::string Params::get<std::string>(std::string_view, const ParamOptions<std::string>&) const;
template std::vector<double> Params::get<std::vector<double>>(std::string_view, const ParamOptions<std::vector<double>>&) const;

std::string Params::get_path(std::string_view key, const ParamOptions<std::string>& opt) const {
  const std::string raw = get<std::string>(key, opt);
  namespace fs = std::filesystem;
  fs::path p(raw);
  if (p.is_absolute() || raw.empty()) return raw;
  const ParamValue* v = find(key);
  const std::string& base_file = v ? v->where.file : table_pos_.file;
  if (base_file.empty() || base_file.front() == '<') return raw;
  return (fs::path(base_file).parent_path() / p).lexically_normal().string();
}

void Params::check_all_read(const std::vector<std::string>& declared) const {
  for (const auto& [key, v] : values_) {
    if (read_.count(key)) continue;
    std::vector<std::string> known = declared;
    for (const auto& k : read_)
      if (std::find(known.begin(), known.end(), k) == known.end()) known.push_back(k);
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    const SourcePos& at = v.key_where.line > 0 || !v.key_where.file.empty() ? v.key_where : v.where;
    throw ParamError(at.str() + ": unknown key '" + key + "' for " + owner_ + " (known: " + (list.empty() ? "none" : list) + ")");
  }
}

}  // namespace fullback
