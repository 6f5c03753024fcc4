// fullback-plugin info <file|name> [--plugin-path DIR]...: what a plugin file provides
// (descriptor, SDK version, build tag, parameters with defaults), for the README and bug reports;
// for a network weights file, its layers, inputs, outputs and schema.
// fullback-plugin eval-dnn WEIGHTS INPUTS.txt: runs a weights file on input rows (parity checks).
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <fullback/dnn/model.h>
#include <fullback/plugin_host/plugin_registry.h>

namespace {

using namespace fullback;
using namespace fullback::host;
namespace fs = std::filesystem;

int usage(std::ostream& os, int code) {
  os << "usage: fullback-plugin info <file.so | name | weights file> [--plugin-path DIR]...\n"
        "       fullback-plugin eval-dnn WEIGHTS INPUTS.txt [--kernel generic|avx2-fma]\n"
        "  info: a name is looked up as fullback-<kind>-<name>.so for every kind, in the --plugin-path\n"
        "  directories, then $FULLBACK_PLUGIN_PATH, the build tree's and the installed plugin directory.\n"
        "  A network weights file (fullback-dnn or CppDNN text) prints its layers, inputs, outputs, schema.\n"
        "  eval-dnn: one input row per line (values before the file's normalize) -> one output row per\n"
        "  line (normalize, layers, output transforms; %.9g).\n";
  return code;
}

// A weights file rather than a plugin: fullback-dnn's first line, or CppDNN's.
bool is_weights_file(const std::string& path) {
  std::ifstream in(path);
  std::string first;
  while (in >> first && first.starts_with("#") && first != "#") in.ignore(1 << 20, '\n');
  if (first == "#") return true;  // "# Layer Numbers: L"
  return first == "fullback-dnn";
}

int eval_dnn(const std::vector<std::string>& args) {
  std::string weights, inputs, kernel;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--kernel" && i + 1 < args.size()) kernel = args[++i];
    else if (weights.empty()) weights = args[i];
    else if (inputs.empty()) inputs = args[i];
    else return usage(std::cerr, 2);
  }
  if (inputs.empty()) return usage(std::cerr, 2);
  try {
    dnn::Model m = dnn::load_model(weights);
    if (!kernel.empty()) {
      const auto k = kernel == "generic" ? dnn::Kernel::Generic : dnn::Kernel::Avx2Fma;
      if ((kernel != "generic" && kernel != "avx2-fma") || !m.net.set_kernel(k)) {
        std::cerr << "fullback-plugin: kernel '" << kernel << "' is unknown or not supported by this CPU\n";
        return 2;
      }
    }
    std::ifstream in(inputs);
    if (!in) throw dnn::ModelError(inputs + ": cannot open the inputs file");
    dnn::Evaluator ev(m);
    std::vector<float> x(m.input_size()), y(m.output_size());
    std::string line;
    for (std::size_t line_no = 1; std::getline(in, line); ++line_no) {
      if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t\r")] == '#') continue;
      std::istringstream ls(line);
      std::size_t n = 0;
      for (float v; ls >> v;) {
        if (n < x.size()) x[n] = v;
        ++n;
      }
      if (!ls.eof() || n != x.size())
        throw dnn::ModelError(inputs + ":" + std::to_string(line_no) + ": expected " + std::to_string(x.size()) +
                              " numbers (the network's inputs), found " + (ls.eof() ? std::to_string(n) : "a non-number"));
      ev.run(x, 1, y);
      for (std::size_t k = 0; k < y.size(); ++k) std::printf(k ? " %.9g" : "%.9g", static_cast<double>(y[k]));
      std::printf("\n");
    }
    return 0;
  } catch (const dnn::ModelError& e) {
    std::cerr << "fullback-plugin: " << e.what() << "\n";
    return 1;
  }
}

void print(const PluginInfo& info) {
  std::cout << "file:       " << info.file.string() << "\n"
            << "name:       " << info.name << "\n"
            << "kind:       " << plugin_kind_name(info.kind) << "\n"
            << "sdk:        " << info.sdk_major << "." << info.sdk_minor << "." << info.sdk_patch << " (host "
            << FULLBACK_SDK_VERSION_MAJOR << "." << FULLBACK_SDK_VERSION_MINOR << "." << FULLBACK_SDK_VERSION_PATCH << ")\n"
            << "build tag:  " << info.build_tag << "\n"
            << "parameters:" << (info.params.empty() ? " none declared\n" : "\n");
  for (const auto& p : info.params) {
    std::cout << "  " << p.name << " (" << p.type << (p.default_text.empty() ? ", required" : ", default " + p.default_text)
              << ")" << (p.doc.empty() ? "" : ": " + p.doc) << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "-h" || args[0] == "--help") return usage(std::cout, args.empty() ? 2 : 0);
  if (args[0] == "eval-dnn") return eval_dnn(args);
  if (args[0] != "info" || args.size() < 2) return usage(std::cerr, 2);
  PluginRegistry::Options opt;
  std::string target;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--plugin-path" && i + 1 < args.size()) opt.search_dirs.push_back(args[++i]);
    else if (target.empty()) target = args[i];
    else return usage(std::cerr, 2);
  }
  if (!target.ends_with(".so") && std::filesystem::is_regular_file(target) && is_weights_file(target)) {
    try {
      std::cout << dnn::describe(dnn::load_model(target));
      return 0;
    } catch (const dnn::ModelError& e) {
      std::cerr << "fullback-plugin: " << e.what() << "\n";
      return 1;
    }
  }
  PluginRegistry reg(opt);
  try {
    if (target.find('/') != std::string::npos || (target.size() > 3 && target.ends_with(".so"))) {
      print(reg.load_file(target)->info());
      return 0;
    }
    // A bare name: try every kind; print each match.
    int found = 0;
    for (PluginKind k : {PluginKind::Move, PluginKind::Kick, PluginKind::View, PluginKind::Predictor}) {
      try {
        const auto lib = reg.load(k, target);
        if (found++) std::cout << "\n";
        print(lib->info());
      } catch (const PluginLoadError& e) {
        if (e.stage() != LoadStage::NotFound) throw;
      }
    }
    if (!found) {
      std::cerr << "fullback-plugin: no plugin named '" << target << "' of any kind (searched:";
      for (const auto& d : reg.search_dirs()) std::cerr << " " << d.string();
      std::cerr << ")\n";
      return 1;
    }
    return 0;
  } catch (const PluginLoadError& e) {
    std::cerr << "fullback-plugin: " << e.what() << " [" << load_stage_name(e.stage()) << "]\n";
    return 1;
  }
}
