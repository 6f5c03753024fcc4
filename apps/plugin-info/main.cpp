// fullback-plugin info <file|name> [--plugin-path DIR]...: what a plugin file provides
// (descriptor, SDK version, build tag, parameters with defaults), for the README and bug reports.
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <fullback/plugin_host/plugin_registry.h>

namespace {

using namespace fullback;
using namespace fullback::host;
namespace fs = std::filesystem;

int usage(std::ostream& os, int code) {
  os << "usage: fullback-plugin info <file.so | name> [--plugin-path DIR]...\n"
        "  A name is looked up as fullback-<kind>-<name>.so for every kind, in the --plugin-path\n"
        "  directories, then $FULLBACK_PLUGIN_PATH, the build tree's and the installed plugin directory.\n";
  return code;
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
  if (args[0] != "info" || args.size() < 2) return usage(std::cerr, 2);
  PluginRegistry::Options opt;
  std::string target;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--plugin-path" && i + 1 < args.size()) opt.search_dirs.push_back(args[++i]);
    else if (target.empty()) target = args[i];
    else return usage(std::cerr, 2);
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
