// Finds, loads and checks plugins (contact laws and liner geometries) by name.
#pragma once

#include <millsim/plugin_api.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace boost::dll {
class shared_library;
}

namespace millsim {

class PluginError : public std::runtime_error {
public:
  // `registered_name`: the name a refused library's manifest registers, when it has one.
  explicit PluginError(const std::string& message, std::string registered_name = {})
      : std::runtime_error(message), registered_name_(std::move(registered_name)) {}
  const std::string& registered_name() const { return registered_name_; }

private:
  std::string registered_name_;
};

std::string_view kind_name(int32_t kind);

// One loaded library with its checked manifest. The library stays loaded while any
// handle to it (or to a model built from it) lives.
class Plugin {
public:
  Plugin(std::shared_ptr<boost::dll::shared_library> library, const millsim_plugin_manifest* m,
         std::filesystem::path path);
  const millsim_plugin_manifest& manifest() const { return *manifest_; }
  const std::filesystem::path& path() const { return path_; }
  std::string_view name() const { return manifest_->name; }
  int32_t kind() const { return manifest_->kind; }
  std::span<const millsim_param_spec> params() const;
  // The 3D api of a contact law, or null: a plugin built for ABI 1.0 or 1.1 (whose manifest
  // ends before that member) or one that offers no 3D contacts.
  const millsim_contact_law_3d_api* contact_law_3d() const;
  // A contact law's combine_materials (ABI 1.3), or null: older plugins, or a law that
  // combines by its parameters' rules.
  using combine_materials_fn = decltype(millsim_plugin_manifest::combine_materials);
  combine_materials_fn combine_materials() const;

private:
  std::shared_ptr<boost::dll::shared_library> library_;
  const millsim_plugin_manifest* manifest_;
  std::filesystem::path path_;
};

using PluginHandle = std::shared_ptr<const Plugin>;

// The manifest size a plugin built for ABI 1.`abi_minor` has [bytes].
size_t manifest_size_of_minor(uint32_t abi_minor);

// The MILLSIM_PARAM_MATERIAL and _COMBINE flags of one of `law`'s parameters (0 for plugins
// built before ABI 1.3, which have no materials).
uint32_t material_flags(const Plugin& law, const millsim_param_spec& spec);

// Checks what a library's manifest says about its ABI before anything else is used.
// Returns an empty string when the manifest is acceptable, else what is wrong and the fix.
std::string manifest_problem(const millsim_plugin_manifest* manifest,
                             const std::filesystem::path& path);

class PluginRegistry {
public:
  explicit PluginRegistry(std::vector<std::filesystem::path> search_path);

  // The scene's [plugins] paths, then MILLSIM_PLUGIN_PATH (colon-separated), then the
  // directory installed or built next to the millsim executable (or the host's, below).
  static std::vector<std::filesystem::path>
  standard_search_path(const std::vector<std::filesystem::path>& scene_paths);

  // For a host that is not a millsim executable (the Python module, loaded by python3): the
  // directory its plugins are installed or built in, which then replaces the one next to
  // the executable in every standard search path of the process.
  static void set_host_plugin_directory(std::filesystem::path dir);

  // Loads NAME.so from the first directory of the search path that has it. Throws
  // PluginError when there is none (saying so when a refused file registers that name), or
  // when it is not of `kind`.
  PluginHandle load(std::string_view name, int32_t kind);
  // The same for a plugin of either kind.
  PluginHandle load(std::string_view name);

  // Every plugin on the search path (first one of each name wins); problems with other
  // libraries, and every later library with a name already found, are appended to
  // `problems`.
  std::vector<PluginHandle> discover(std::vector<std::string>& problems);

  const std::vector<std::filesystem::path>& search_path() const { return search_path_; }

private:
  PluginHandle open(const std::filesystem::path& file);
  PluginHandle find(std::string_view name); // null when no directory has NAME.so
  [[noreturn]] void not_found(std::string_view name, std::string_view what,
                              const std::function<bool(const Plugin&)>& listed);
  std::vector<std::filesystem::path> search_path_;
  std::vector<PluginHandle> loaded_;
  // (registered name, why) of every library discover() refused after reading its manifest
  std::vector<std::pair<std::string, std::string>> refused_;
};

} // namespace millsim
