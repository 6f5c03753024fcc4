#include <fullback/plugin_host/load_error.h>

#include <filesystem>

namespace fullback::host {

std::string_view load_stage_name(LoadStage s) {
  switch (s) {
    case LoadStage::NotFound: return "not_found";
    case LoadStage::NotLoadable: return "not_loadable";
    case LoadStage::NotAPlugin: return "not_a_plugin";
    case LoadStage::DescriptorSize: return "descriptor_size";
    case LoadStage::SdkVersion: return "sdk_version";
    case LoadStage::BuildTag: return "build_tag";
    case LoadStage::WrongKind: return "wrong_kind";
    case LoadStage::FactoryThrew: return "factory_threw";
    case LoadStage::BadParams: return "bad_params";
  }
  return "unknown";
}

namespace {
std::string message_for(const std::string& file, LoadStage stage, const std::string& detail) {
  if (stage == LoadStage::BadParams) return detail;
  return std::filesystem::path(file).filename().string() + ": " + detail;
}
}  // namespace

PluginLoadError::PluginLoadError(std::string file, LoadStage stage, std::string detail)
    : PluginLoadError(file, stage, detail, message_for(file, stage, detail)) {}

PluginLoadError::PluginLoadError(std::string file, LoadStage stage, std::string detail, std::string message)
    : std::runtime_error(message), file_(std::move(file)), stage_(stage), detail_(std::move(detail)) {}

PluginLoadError PluginLoadError::with_config_context(const std::string& where) const {
  // Parameter errors already name their file:line:col.
  if (stage_ == LoadStage::BadParams) return *this;
  return PluginLoadError(file_, stage_, detail_, where + ": " + what());
}

}  // namespace fullback::host
