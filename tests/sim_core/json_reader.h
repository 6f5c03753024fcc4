#pragma once
// A small JSON reader for the test fixtures (no third-party dependency). Numbers keep their
// source text so parameters can be set exactly as the server printed them.
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fullback::sim::test {

class Json {
 public:
  enum class Kind { Null, Bool, Number, String, Array, Object };

  Kind kind() const { return kind_; }
  bool is_null() const { return kind_ == Kind::Null; }
  bool is_object() const { return kind_ == Kind::Object; }
  bool is_array() const { return kind_ == Kind::Array; }
  bool is_number() const { return kind_ == Kind::Number; }
  bool is_string() const { return kind_ == Kind::String; }

  double number() const;
  bool boolean() const;
  const std::string& text() const { return text_; }   ///< string value, or a number's source text
  const std::vector<Json>& array() const;
  const std::map<std::string, Json>& object() const;

  bool has(const std::string& key) const { return kind_ == Kind::Object && object_.count(key) != 0; }
  const Json& operator[](const std::string& key) const;
  const Json& operator[](std::size_t i) const { return array().at(i); }
  std::size_t size() const { return kind_ == Kind::Array ? array_.size() : object_.size(); }

  /// Parses one JSON document; throws std::runtime_error with the offset on bad input.
  static Json parse(std::string_view text);

 private:
  friend class JsonParser;
  Kind kind_ = Kind::Null;
  bool bool_ = false;
  std::string text_;
  std::vector<Json> array_;
  std::map<std::string, Json> object_;
};

/// Reads a JSON Lines file: one document per non-empty line.
std::vector<Json> read_json_lines(const std::string& path);

}  // namespace fullback::sim::test
