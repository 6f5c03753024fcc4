#pragma once
// A plugin's parameter table, as read from its TOML table in a role file. Reads are typed and
// range-checked; every key read is recorded, and the host rejects keys nobody read (typos).
// Errors carry the file:line:column of the offending value. No toml++ type appears here.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <fullback/sdk/export.h>

namespace fullback {

/// Where a value was written: "config/roles/back.toml", line 14, column 3 (1-based; 0 = unknown).
struct FULLBACK_SDK_API SourcePos {
  std::string file;
  int line = 0;
  int column = 0;
  /// "file:line:col" (or just the file, or "<params>", when parts are unknown).
  std::string str() const;
};

/// Thrown for a missing, mistyped, out-of-range or unknown parameter. what() starts with file:line:col.
class FULLBACK_SDK_API ParamError : public std::runtime_error {
 public:
  explicit ParamError(const std::string& msg);
  ~ParamError() override;
};

/// One value of a parameter table. Integers and floats stay distinct (an int reads as double,
/// never the other way round).
using ParamValueData = std::variant<bool, std::int64_t, double, std::string, std::vector<double>>;
struct FULLBACK_SDK_API ParamValue {
  ParamValueData data;
  SourcePos where{};      ///< the value (type and range errors)
  SourcePos key_where{};  ///< the key (unknown-key errors); `where` when unknown
};

/// Options of one read. Designated initialisers read well: `{.min = 0, .max = 100, .fallback = 50}`.
template <class T>
struct ParamOptions {
  std::optional<double> min{};   ///< numbers: inclusive bounds; vectors: bounds of every element
  std::optional<double> max{};
  std::optional<T> fallback{};   ///< used when the key is absent; without it the key is required
};

class FULLBACK_SDK_API Params {
 public:
  /// An empty table for a plugin described as e.g. "kick plugin 'chain'".
  Params();
  Params(std::map<std::string, ParamValue, std::less<>> values, std::string owner, SourcePos table_pos);
  /// Parses TOML text (a flat table of scalars and number arrays); `source_name` goes into
  /// errors and is the base for relative paths. Throws ParamError on a syntax error.
  static Params from_toml(std::string_view text, std::string_view source_name, std::string owner = "plugin");
  Params(const Params&);
  Params& operator=(const Params&);
  Params(Params&&) noexcept;
  Params& operator=(Params&&) noexcept;
  ~Params();

  /// Typed read; T is bool, int, std::int64_t, double, std::string or std::vector<double>.
  template <class T>
  T get(std::string_view key, const ParamOptions<T>& opt = {}) const;
  /// A file path: relative values are resolved against the directory of the file they came from.
  std::string get_path(std::string_view key, const ParamOptions<std::string>& opt = {}) const;

  bool has(std::string_view key) const;
  const ParamValue* find(std::string_view key) const;
  std::vector<std::string> keys() const;
  std::vector<std::string> keys_read() const;
  const std::string& owner() const { return owner_; }
  const SourcePos& table_pos() const { return table_pos_; }
  void set_owner(std::string owner) { owner_ = std::move(owner); }

  /// Throws ParamError for the first key never read, listing the `known` names
  /// (the keys read plus `declared`, e.g. the plugin's ParamSpec names).
  void check_all_read(const std::vector<std::string>& declared = {}) const;

 private:
  std::map<std::string, ParamValue, std::less<>> values_;
  std::string owner_;
  SourcePos table_pos_;
  mutable std::set<std::string, std::less<>> read_;
};

extern template FULLBACK_SDK_API bool Params::get<bool>(std::string_view, const ParamOptions<bool>&) const;
extern template FULLBACK_SDK_API int Params::get<int>(std::string_view, const ParamOptions<int>&) const;
extern template FULLBACK_SDK_API std::int64_t Params::get<std::int64_t>(std::string_view, const ParamOptions<std::int64_t>&) const;
extern template FULLBACK_SDK_API double Params::get<double>(std::string_view, const ParamOptions<double>&) const;
extern template FULLBACK_SDK_API std::string Params::get<std::string>(std::string_view, const ParamOptions<std::string>&) const;
extern template FULLBACK_SDK_API std::vector<double> Params::get<std::vector<double>>(std::string_view, const ParamOptions<std::vector<double>>&) const;

}  // namespace fullback
