#include "plugins/plugin_registry.hpp"

#include "plugins/elf_symbols.hpp"
#include "plugins/in_process_law.hpp"

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace millsim {

namespace {

constexpr const char* plugin_suffix = ".so";

std::string joined(const std::vector<fs::path>& paths) {
  std::string out;
  for (const auto& p : paths)
    out += (out.empty() ? "" : ", ") + p.string();
  return out.empty() ? "(nothing)" : out;
}

// What is wrong with a parameter's declared default, or "" (a required one has none).
std::string default_problem(const millsim_param_spec& p) {
  if (p.flags & MILLSIM_PARAM_REQUIRED) return {};
  const double v = p.default_value;
  std::ostringstream why;
  const bool low = (p.flags & MILLSIM_PARAM_MIN_EXCLUSIVE) ? !(v > p.min_value) : !(v >= p.min_value);
  const bool high = (p.flags & MILLSIM_PARAM_MAX_EXCLUSIVE) ? !(v < p.max_value) : !(v <= p.max_value);
  if (std::isnan(v) || low || high) {
    why << "its default " << v << " lies outside its own bounds "
        << ((p.flags & MILLSIM_PARAM_MIN_EXCLUSIVE) ? "(" : "[") << p.min_value << ", "
        << p.max_value << ((p.flags & MILLSIM_PARAM_MAX_EXCLUSIVE) ? ")" : "]");
  } else if ((p.flags & MILLSIM_PARAM_INTEGER) && v != std::round(v)) {
    why << "its default " << v << " is not a whole number but the parameter is integer";
  }
  return why.str();
}

// What is wrong with a parameter's ABI 1.3 material flags, or "".
std::string material_flag_problem(const millsim_param_spec& p) {
  const uint32_t rules = p.flags & (MILLSIM_PARAM_COMBINE_HARMONIC | MILLSIM_PARAM_COMBINE_GEOMETRIC);
  if (rules == 0) return {};
  if (!(p.flags & MILLSIM_PARAM_MATERIAL))
    return "it has a MILLSIM_PARAM_COMBINE flag without MILLSIM_PARAM_MATERIAL (only a "
           "material's property combines)";
  if (rules != MILLSIM_PARAM_COMBINE_HARMONIC && rules != MILLSIM_PARAM_COMBINE_GEOMETRIC)
    return "it has more than one MILLSIM_PARAM_COMBINE flag";
  return {};
}

// What is wrong with a 1.2 contact law's 3D api, or "" (none is fine: the law is 2D only).
std::string law_3d_problem(const millsim_plugin_manifest& m) {
  if (m.abi_minor < 2 || m.contact_law_3d == nullptr) return {};
  const millsim_contact_law_3d_api& api = *m.contact_law_3d;
  if (api.evaluate == nullptr)
    return "the manifest's contact_law_3d has no evaluate(); give the law force_3d and use "
           "MILLSIM_CONTACT_LAW from millsim/sdk.hpp";
  if (api.n_history > 0 && api.history == nullptr)
    return "the manifest's contact_law_3d declares " + std::to_string(api.n_history) +
           " history entries but no specs";
  for (size_t h = 0; h < api.n_history; ++h) {
    const int32_t kind = api.history[h].kind;
    if (kind != MILLSIM_HISTORY_SCALAR && kind != MILLSIM_HISTORY_TANGENT_VECTOR) {
      return "3D history entry '" +
             std::string(api.history[h].name ? api.history[h].name : "") + "' has kind " +
             std::to_string(kind) +
             ", which is neither MILLSIM_HISTORY_SCALAR nor MILLSIM_HISTORY_TANGENT_VECTOR";
    }
  }
  return {};
}

} // namespace

std::string_view kind_name(int32_t kind) {
  switch (kind) {
  case MILLSIM_KIND_CONTACT_LAW:
    return "contact law";
  case MILLSIM_KIND_GEOMETRY:
    return "geometry";
  default:
    return "unknown kind";
  }
}

Plugin::Plugin(std::shared_ptr<boost::dll::shared_library> library,
               const millsim_plugin_manifest* m, fs::path path)
    : library_(std::move(library)), manifest_(m), path_(std::move(path)) {
}

std::span<const millsim_param_spec> Plugin::params() const {
  if (kind() == MILLSIM_KIND_CONTACT_LAW)
    return {manifest_->contact_law->params, manifest_->contact_law->n_params};
  return {manifest_->geometry->params, manifest_->geometry->n_params};
}

const millsim_contact_law_3d_api* Plugin::contact_law_3d() const {
  if (kind() != MILLSIM_KIND_CONTACT_LAW || manifest_->abi_minor < 2) return nullptr;
  return manifest_->contact_law_3d;
}

size_t manifest_size_of_minor(uint32_t abi_minor) {
  // ABI 1.0 and 1.1 manifests end before the 3D members that 1.2 appended, 1.2 manifests
  // before combine_materials (1.3).
  if (abi_minor >= 3) return sizeof(millsim_plugin_manifest);
  return abi_minor == 2 ? offsetof(millsim_plugin_manifest, combine_materials)
                        : offsetof(millsim_plugin_manifest, history_spec_3d_size);
}

uint32_t material_flags(const Plugin& law, const millsim_param_spec& spec) {
  if (law.manifest().abi_minor < 3) return 0;
  return spec.flags & (MILLSIM_PARAM_MATERIAL | MILLSIM_PARAM_COMBINE_HARMONIC |
                       MILLSIM_PARAM_COMBINE_GEOMETRIC);
}

Plugin::combine_materials_fn Plugin::combine_materials() const {
  if (kind() != MILLSIM_KIND_CONTACT_LAW || manifest_->abi_minor < 3) return nullptr;
  return manifest_->combine_materials;
}

namespace {

std::string rebuild_advice() {
  return "rebuild the plugin against this millsim's plugin_api.h (ABI " +
         std::to_string(MILLSIM_ABI_MAJOR) + "." + std::to_string(MILLSIM_ABI_MINOR) + ")";
}

// A manifest of another major ABI, or of a newer minor one, than this host's.
std::string abi_problem(const millsim_plugin_manifest* m, const fs::path& path) {
  std::ostringstream why;
  if (m->abi_major != MILLSIM_ABI_MAJOR) {
    why << path.string() << ": built for plugin ABI " << m->abi_major << "." << m->abi_minor
        << ", this millsim speaks ABI " << MILLSIM_ABI_MAJOR << "." << MILLSIM_ABI_MINOR << "; "
        << rebuild_advice();
  } else if (m->abi_minor > MILLSIM_ABI_MINOR) {
    why << path.string() << ": built for the newer plugin ABI " << m->abi_major << "."
        << m->abi_minor << " than this millsim (" << MILLSIM_ABI_MAJOR << "." << MILLSIM_ABI_MINOR
        << "); update millsim or " << rebuild_advice();
  }
  return why.str();
}

// A struct whose size in the plugin differs from the host's; the 3D structs only from ABI 1.2.
std::string size_problem(const millsim_plugin_manifest* m, const fs::path& path) {
  struct Size {
    const char* what;
    uint32_t plugin;
    size_t host;
  };
  std::vector<Size> sizes = {
      {"millsim_plugin_manifest", m->manifest_size, manifest_size_of_minor(m->abi_minor)},
      {"millsim_param_spec", m->param_spec_size, sizeof(millsim_param_spec)},
      {"millsim_history_spec", m->history_spec_size, sizeof(millsim_history_spec)},
      {"millsim_contact_batch", m->contact_batch_size, sizeof(millsim_contact_batch)},
      {"millsim_contact_law_api", m->contact_law_api_size, sizeof(millsim_contact_law_api)},
      {"millsim_primitive", m->primitive_size, sizeof(millsim_primitive)},
      {"millsim_geometry_api", m->geometry_api_size, sizeof(millsim_geometry_api)},
  };
  if (m->abi_minor >= 2)
    sizes.insert(sizes.end(),
                 {{"millsim_history_spec_3d", m->history_spec_3d_size,
                   sizeof(millsim_history_spec_3d)},
                  {"millsim_contact_batch_3d", m->contact_batch_3d_size,
                   sizeof(millsim_contact_batch_3d)},
                  {"millsim_contact_law_3d_api", m->contact_law_3d_api_size,
                   sizeof(millsim_contact_law_3d_api)}});
  for (const Size& s : sizes) {
    if (s.plugin != s.host) {
      std::ostringstream why;
      why << path.string() << ": struct " << s.what << " is " << s.plugin
          << " bytes in the plugin but " << s.host << " here (toolchain "
          << (m->toolchain ? m->toolchain : "?") << "); " << rebuild_advice();
      return why.str();
    }
  }
  return {};
}

// A name that is not the file's stem, an incomplete law or geometry, or a parameter whose
// default lies outside its own bounds.
std::string content_problem(const millsim_plugin_manifest* m, const fs::path& path) {
  std::ostringstream why;
  if (m->name == nullptr || path.stem().string() != m->name) {
    why << path.string() << ": registers the name '" << (m->name ? m->name : "")
        << "' but a plugin's name must equal its file stem '" << path.stem().string()
        << "'; rename the file or the plugin";
    return why.str();
  }
  const bool law = m->kind == MILLSIM_KIND_CONTACT_LAW && m->contact_law != nullptr &&
                   m->contact_law->evaluate != nullptr && m->contact_law->prepare != nullptr &&
                   m->contact_law->time_scales != nullptr;
  const bool geometry =
      m->kind == MILLSIM_KIND_GEOMETRY && m->geometry != nullptr && m->geometry->build != nullptr;
  if (!law && !geometry) {
    return path.string() +
           ": the manifest declares no complete contact law or geometry (kind or function "
           "pointers missing); use MILLSIM_CONTACT_LAW or MILLSIM_GEOMETRY from millsim/sdk.hpp";
  }
  if (std::string problem = law_3d_problem(*m); law && !problem.empty())
    return path.string() + ": " + problem;
  const millsim_param_spec* params = law ? m->contact_law->params : m->geometry->params;
  const size_t n_params = law ? m->contact_law->n_params : m->geometry->n_params;
  for (size_t i = 0; i < n_params; ++i) {
    std::string problem = default_problem(params[i]);
    if (problem.empty() && law && m->abi_minor >= 3) problem = material_flag_problem(params[i]);
    if (!problem.empty()) {
      why << path.string() << ": plugin '" << m->name << "' declares the parameter '"
          << (params[i].name ? params[i].name : "") << "', but " << problem
          << "; fix the default or the bounds in the plugin's params[]";
      return why.str();
    }
  }
  return {};
}

} // namespace

std::string manifest_problem(const millsim_plugin_manifest* m, const fs::path& path) {
  if (m == nullptr) return path.string() + ": the manifest function returned null";
  if (std::string why = abi_problem(m, path); !why.empty()) return why;
  if (std::string why = size_problem(m, path); !why.empty()) return why;
  return content_problem(m, path);
}

namespace {

// Empty unless a host set it (set_host_plugin_directory).
fs::path& host_plugin_directory() {
  static fs::path dir;
  return dir;
}

} // namespace

PluginRegistry::PluginRegistry(std::vector<fs::path> search_path)
    : search_path_(std::move(search_path)) {
}

std::vector<fs::path> PluginRegistry::standard_search_path(const std::vector<fs::path>& scene) {
  std::vector<fs::path> out(scene.begin(), scene.end());
  if (const char* env = std::getenv("MILLSIM_PLUGIN_PATH")) {
    std::stringstream list(env);
    std::string item;
    while (std::getline(list, item, ':'))
      if (!item.empty()) out.emplace_back(item);
  }
  if (!host_plugin_directory().empty()) {
    out.push_back(host_plugin_directory());
  } else {
    const fs::path exe_dir = boost::dll::program_location().parent_path().string();
    out.push_back((exe_dir / ".." / "lib" / "millsim" / "plugins").lexically_normal());
  }
  return out;
}

void PluginRegistry::set_host_plugin_directory(fs::path dir) {
  host_plugin_directory() = dir.lexically_normal();
}

PluginHandle PluginRegistry::open(const fs::path& file) {
  const fs::path canonical = fs::weakly_canonical(file);
  for (const auto& p : loaded_)
    if (p->path() == canonical) return p;
  // Read before loading: loading runs the file's constructors, which a library that is no
  // plugin must not get to do.
  if (!elf_exports(canonical, MILLSIM_MANIFEST_SYMBOL)) {
    throw PluginError(canonical.string() + ": exports no " + MILLSIM_MANIFEST_SYMBOL +
                      "() (read without loading it) and is not a millsim plugin; end the "
                      "plugin's source with MILLSIM_CONTACT_LAW(...) or MILLSIM_GEOMETRY(...) "
                      "from millsim/sdk.hpp");
  }
  auto library = std::make_shared<boost::dll::shared_library>();
  try {
    library->load(canonical.string(), boost::dll::load_mode::rtld_now);
  } catch (const std::exception& e) {
    throw PluginError(canonical.string() + ": cannot be loaded as a shared library (" + e.what() +
                      ")");
  }
  if (!library->has(MILLSIM_MANIFEST_SYMBOL)) {
    throw PluginError(canonical.string() + ": exports no " + MILLSIM_MANIFEST_SYMBOL +
                      "() and is not a millsim plugin; end the plugin's source with "
                      "MILLSIM_CONTACT_LAW(...) or MILLSIM_GEOMETRY(...) from millsim/sdk.hpp");
  }
  const auto manifest_fn = library->get<const millsim_plugin_manifest*()>(MILLSIM_MANIFEST_SYMBOL);
  const millsim_plugin_manifest* manifest = manifest_fn();
  if (std::string problem = manifest_problem(manifest, canonical); !problem.empty()) {
    // The name is only read from a manifest laid out as this host's.
    const bool readable = manifest && manifest->abi_major == MILLSIM_ABI_MAJOR &&
                          manifest->manifest_size == manifest_size_of_minor(manifest->abi_minor) &&
                          manifest->name;
    throw PluginError(problem, readable ? manifest->name : "");
  }
  auto handle = std::make_shared<const Plugin>(std::move(library), manifest, canonical);
  loaded_.push_back(handle);
  return handle;
}

PluginHandle PluginRegistry::find(std::string_view name) {
  if (PluginHandle law = find_in_process_law(name)) return law; // before any directory
  for (const auto& dir : search_path_) {
    const fs::path file = dir / (std::string(name) + plugin_suffix);
    std::error_code ec;
    const fs::file_status status = fs::status(file, ec);
    if (!fs::exists(status)) continue;
    if (!fs::is_regular_file(status)) // refused, as a bad file is: never passed over silently
      throw PluginError(file.string() + ": is not a regular file; a plugin is a shared library "
                                        "NAME.so");
    return open(file);
  }
  return nullptr;
}

PluginHandle PluginRegistry::load(std::string_view name, int32_t kind) {
  if (PluginHandle plugin = find(name)) {
    if (plugin->kind() != kind) {
      throw PluginError(plugin->path().string() + ": '" + std::string(name) + "' is a " +
                        std::string(kind_name(plugin->kind())) + ", not a " +
                        std::string(kind_name(kind)));
    }
    return plugin;
  }
  not_found(name, kind_name(kind), [&](const Plugin& p) { return p.kind() == kind; });
}

PluginHandle PluginRegistry::load(std::string_view name) {
  if (PluginHandle plugin = find(name)) return plugin;
  not_found(name, "contact law or geometry", [](const Plugin&) { return true; });
}

void PluginRegistry::not_found(std::string_view name, std::string_view what,
                               const std::function<bool(const Plugin&)>& listed) {
  std::vector<std::string> problems;
  std::string available;
  for (const auto& p : discover(problems))
    if (listed(*p)) available += (available.empty() ? "" : ", ") + std::string(p->name());
  for (const auto& [registered, why] : refused_)
    if (registered == name)
      throw PluginError("no " + std::string(what) + " plugin named '" + std::string(name) +
                        "' could be loaded: a file that registers this name was refused: " + why);
  throw PluginError("no " + std::string(what) + " plugin named '" + std::string(name) +
                    "'; available: " + (available.empty() ? "none" : available) +
                    "; searched: " + joined(search_path_));
}

std::vector<PluginHandle> PluginRegistry::discover(std::vector<std::string>& problems) {
  std::vector<PluginHandle> found;
  refused_.clear();
  std::map<std::string, fs::path> names; // registered name -> the file that won it
  for (const PluginHandle& law : in_process_laws()) { // found first, as find() does
    names.emplace(std::string(law->name()), law->path());
    found.push_back(law);
  }
  for (const auto& dir : search_path_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      problems.push_back(dir.string() + ": on the plugin search path but not a directory");
      continue;
    }
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.path().extension() != plugin_suffix) continue;
      if (!fs::is_regular_file(entry.status(ec)))
        problems.push_back(entry.path().string() + ": is not a regular file; a plugin is a "
                                                   "shared library NAME.so");
      else
        files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      if (const auto it = names.find(file.stem().string()); it != names.end()) {
        const fs::path canonical = fs::weakly_canonical(file);
        if (canonical != it->second) {
          problems.push_back(canonical.string() + ": a plugin named '" + it->first +
                             "' was already found earlier on the search path, in " +
                             it->second.string() +
                             ", which wins; rename one of them or remove it from the path");
        }
        continue;
      }
      try {
        PluginHandle p = open(file);
        names.emplace(std::string(p->name()), p->path());
        found.push_back(p);
      } catch (const PluginError& e) {
        problems.emplace_back(e.what());
        if (!e.registered_name().empty()) refused_.emplace_back(e.registered_name(), e.what());
      }
    }
  }
  return found;
}

} // namespace millsim
