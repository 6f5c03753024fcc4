#include "json_reader.h"

#include <cstdlib>
#include <fstream>

namespace fullback::sim::test {

double Json::number() const {
  if (kind_ == Kind::Bool) return bool_ ? 1.0 : 0.0;
  if (kind_ != Kind::Number) throw std::runtime_error("json: not a number");
  return std::strtod(text_.c_str(), nullptr);
}

bool Json::boolean() const {
  if (kind_ == Kind::Number) return number() != 0.0;
  if (kind_ != Kind::Bool) throw std::runtime_error("json: not a bool");
  return bool_;
}

const std::vector<Json>& Json::array() const {
  if (kind_ != Kind::Array) throw std::runtime_error("json: not an array");
  return array_;
}

const std::map<std::string, Json>& Json::object() const {
  if (kind_ != Kind::Object) throw std::runtime_error("json: not an object");
  return object_;
}

const Json& Json::operator[](const std::string& key) const {
  const auto& o = object();
  auto it = o.find(key);
  if (it == o.end()) throw std::runtime_error("json: missing key '" + key + "'");
  return it->second;
}

class JsonParser {
 public:
  explicit JsonParser(std::string_view s) : s_(s) {}

  Json document() {
    Json v = value();
    skip_ws();
    if (pos_ != s_.size()) fail("trailing characters");
    return v;
  }

 private:
  [[noreturn]] void fail(const char* what) {
    throw std::runtime_error(std::string("json: ") + what + " at offset " + std::to_string(pos_));
  }
  void skip_ws() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r')) ++pos_;
  }
  char peek() {
    skip_ws();
    if (pos_ >= s_.size()) fail("unexpected end");
    return s_[pos_];
  }
  void expect(char c) {
    if (peek() != c) fail("unexpected character");
    ++pos_;
  }
  bool literal(std::string_view word) {
    if (s_.substr(pos_, word.size()) == word) {
      pos_ += word.size();
      return true;
    }
    return false;
  }

  std::string string_body() {
    expect('"');
    std::string out;
    while (true) {
      if (pos_ >= s_.size()) fail("unterminated string");
      const char c = s_[pos_++];
      if (c == '"') break;
      if (c != '\\') {
        out.push_back(c);
        continue;
      }
      if (pos_ >= s_.size()) fail("bad escape");
      const char e = s_[pos_++];
      switch (e) {
        case '"': out.push_back('"'); break;
        case '\\': out.push_back('\\'); break;
        case '/': out.push_back('/'); break;
        case 'b': out.push_back('\b'); break;
        case 'f': out.push_back('\f'); break;
        case 'n': out.push_back('\n'); break;
        case 'r': out.push_back('\r'); break;
        case 't': out.push_back('\t'); break;
        case 'u': {
          if (pos_ + 4 > s_.size()) fail("bad \\u escape");
          const unsigned code = static_cast<unsigned>(std::stoul(std::string(s_.substr(pos_, 4)), nullptr, 16));
          pos_ += 4;
          if (code < 0x80) out.push_back(static_cast<char>(code));
          else out.push_back('?');  // the fixtures are ASCII; anything else is not compared
          break;
        }
        default: fail("bad escape");
      }
    }
    return out;
  }

  Json value() {
    Json v;
    const char c = peek();
    if (c == '{') {
      ++pos_;
      v.kind_ = Json::Kind::Object;
      if (peek() == '}') {
        ++pos_;
        return v;
      }
      while (true) {
        std::string key = string_body();
        expect(':');
        v.object_.emplace(std::move(key), value());
        const char d = peek();
        ++pos_;
        if (d == '}') break;
        if (d != ',') fail("expected , or }");
      }
    } else if (c == '[') {
      ++pos_;
      v.kind_ = Json::Kind::Array;
      if (peek() == ']') {
        ++pos_;
        return v;
      }
      while (true) {
        v.array_.push_back(value());
        const char d = peek();
        ++pos_;
        if (d == ']') break;
        if (d != ',') fail("expected , or ]");
      }
    } else if (c == '"') {
      v.kind_ = Json::Kind::String;
      v.text_ = string_body();
    } else if (literal("true")) {
      v.kind_ = Json::Kind::Bool;
      v.bool_ = true;
    } else if (literal("false")) {
      v.kind_ = Json::Kind::Bool;
    } else if (literal("null")) {
      v.kind_ = Json::Kind::Null;
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      const std::size_t start = pos_;
      while (pos_ < s_.size()) {
        const char d = s_[pos_];
        if ((d >= '0' && d <= '9') || d == '-' || d == '+' || d == '.' || d == 'e' || d == 'E') ++pos_;
        else break;
      }
      v.kind_ = Json::Kind::Number;
      v.text_ = std::string(s_.substr(start, pos_ - start));
    } else {
      fail("unexpected character");
    }
    return v;
  }

  std::string_view s_;
  std::size_t pos_ = 0;
};

Json Json::parse(std::string_view text) { return JsonParser(text).document(); }

std::vector<Json> read_json_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<Json> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      out.push_back(Json::parse(line));
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": " + e.what());
    }
  }
  return out;
}

}  // namespace fullback::sim::test
