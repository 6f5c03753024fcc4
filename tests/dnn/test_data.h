#pragma once
// Reading the fixture nets' inputs and expected outputs (one sample a line).
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fullback::dnn::test {

inline std::vector<std::vector<float>> read_rows(const std::string& file) {
  std::ifstream in(file);
  std::vector<std::vector<float>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::vector<float> r;
    float x = 0;
    while (ls >> x) r.push_back(x);
    if (!r.empty()) rows.push_back(std::move(r));
  }
  return rows;
}

inline std::string data(const std::string& name) { return std::string(FULLBACK_DNN_DATA) + "/" + name; }

inline std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace fullback::dnn::test
