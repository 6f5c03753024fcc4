#pragma once
// Loads plugin libraries and creates plugin objects. A PluginRegistry belongs to one player
// (never a static). Each library is opened once (cached by canonical path, weakly); every object
// handed out owns a share of its library, so objects may outlive the registry and the library
// is released only after its last object is gone.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fullback/plugin_host/load_error.h>
#include <fullback/sdk/plugin.h>

namespace fullback::host {

/// The descriptor as copied into host-owned strings at load (nothing points into the plugin).
struct PluginInfo {
  std::filesystem::path file;
  std::string name;
  PluginKind kind = PluginKind::Move;
  std::uint16_t sdk_major = 0, sdk_minor = 0, sdk_patch = 0;
  std::string build_tag;
  struct Param { std::string name, type, default_text, doc; };
  std::vector<Param> params;
  std::vector<std::string> param_names() const;
};

/// One opened plugin library. The handle is type-erased so Boost.DLL stays in one source file.
class LoadedLibrary {
 public:
  LoadedLibrary(std::shared_ptr<void> handle, PluginInfo info, PluginCreateFn create)
      : handle_(std::move(handle)), info_(std::move(info)), create_(create) {}
  const PluginInfo& info() const { return info_; }
  PluginCreateFn create_fn() const { return create_; }

 private:
  std::shared_ptr<void> handle_;  ///< the library; released last
  PluginInfo info_;
  PluginCreateFn create_;
};

/// Deletes the plugin object, then lets go of the library share (in that order).
template <class I>
struct LibraryKeepingDeleter {
  std::shared_ptr<const LoadedLibrary> library;
  void operator()(I* p) const { delete p; }
};
template <class I>
using PluginPtr = std::unique_ptr<I, LibraryKeepingDeleter<I>>;

/// The host's own build tag and SDK version, as a plugin descriptor would carry them.
std::string_view host_build_tag();

class PluginRegistry {
 public:
  struct Options {
    std::vector<std::filesystem::path> search_dirs;  ///< in order; the defaults are appended
    bool unload = false;  ///< false: RTLD_NODELETE (libraries stay mapped until exit)
    bool add_default_dirs = true;  ///< $FULLBACK_PLUGIN_PATH, the build's and the install's plugin dirs
  };
  PluginRegistry() : PluginRegistry(Options{}) {}
  explicit PluginRegistry(Options opt);

  /// The directories a name is looked up in, in order.
  const std::vector<std::filesystem::path>& search_dirs() const { return dirs_; }
  /// "fullback-<kind>-<name>.so"
  static std::string file_name(PluginKind kind, std::string_view name);

  /// Opens a plugin file and checks its descriptor (size, SDK version, build tag, and the kind
  /// when one is expected). Throws PluginLoadError.
  std::shared_ptr<const LoadedLibrary> load_file(const std::filesystem::path& file,
                                                 std::optional<PluginKind> expected = std::nullopt);
  /// `name_or_path` is a plugin name ("chain" for kind kick: fullback-kick-chain.so in the search
  /// directories) or a path (contains '/' or ends in ".so").
  std::shared_ptr<const LoadedLibrary> load(PluginKind kind, std::string_view name_or_path);

  /// Creates an object; the params' unknown keys are an error. Throws PluginLoadError.
  template <class I>
  PluginPtr<I> create(const std::shared_ptr<const LoadedLibrary>& lib, const PluginContext& ctx, const Params& params) {
    std::unique_ptr<Plugin> obj = create_plugin(*lib, I::kKind, ctx, params);
    I* typed = dynamic_cast<I*>(obj.get());
    if (!typed) throw PluginLoadError(lib->info().file.string(), LoadStage::WrongKind, "object does not implement the interface of its kind");
    obj.release();
    return PluginPtr<I>(typed, LibraryKeepingDeleter<I>{lib});
  }

 private:
  std::unique_ptr<Plugin> create_plugin(const LoadedLibrary& lib, PluginKind kind, const PluginContext& ctx,
                                        const Params& params);
  std::vector<std::filesystem::path> dirs_;
  bool unload_;
  std::map<std::string, std::weak_ptr<const LoadedLibrary>> cache_;
};

}  // namespace fullback::host
