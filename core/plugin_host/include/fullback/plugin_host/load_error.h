#pragma once
// Why a plugin could not be loaded or created. One type, with the stage that failed, so a
// caller can react (and a test can check) without parsing text.
#include <stdexcept>
#include <string>
#include <string_view>

namespace fullback::host {

enum class LoadStage {
  NotFound,        ///< no such file (by name: in none of the searched directories)
  NotLoadable,     ///< dlopen failed (junk file, undefined symbol, missing dependency)
  NotAPlugin,      ///< no fullback_plugin_v1 symbol, or it returned no descriptor
  DescriptorSize,  ///< descriptor layout differs (built against another SDK layout)
  SdkVersion,      ///< SDK major.minor mismatch
  BuildTag,        ///< compiler / C++ ABI / RTTI / exceptions / alignment differ
  WrongKind,       ///< a view plugin where a kick plugin was asked for, or another name
  FactoryThrew,    ///< the constructor threw something else than a parameter error
  BadParams,       ///< a missing, mistyped, out-of-range or unknown parameter
};
std::string_view load_stage_name(LoadStage s);

class PluginLoadError : public std::runtime_error {
 public:
  /// what(): "<file name>: <detail>"; for BadParams just the detail (it starts with file:line:col).
  PluginLoadError(std::string file, LoadStage stage, std::string detail);
  /// Same error, placed in the configuration that asked for the plugin ("<where>: <what()>").
  PluginLoadError with_config_context(const std::string& where) const;

  const std::string& file() const { return file_; }
  LoadStage stage() const { return stage_; }
  const std::string& detail() const { return detail_; }

 private:
  PluginLoadError(std::string file, LoadStage stage, std::string detail, std::string message);
  std::string file_;
  LoadStage stage_;
  std::string detail_;
};

}  // namespace fullback::host
