#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "plugins/plugin_registry.hpp"
#include "scene/scene_reader.hpp"

#include <fmt/format.h>

#include <cmath>

namespace millsim::cli {

namespace {

std::string bound_text(const millsim_param_spec& p) {
  const bool lo = std::isfinite(p.min_value);
  const bool hi = std::isfinite(p.max_value);
  if (!lo && !hi) return "any";
  std::string out;
  if (lo)
    out += fmt::format("{}{:g}", (p.flags & MILLSIM_PARAM_MIN_EXCLUSIVE) ? ">" : ">=", p.min_value);
  if (lo && hi) out += ", ";
  if (hi)
    out += fmt::format("{}{:g}", (p.flags & MILLSIM_PARAM_MAX_EXCLUSIVE) ? "<" : "<=", p.max_value);
  return out;
}

// " (material: ...)" for a parameter a scene's [materials.NAME] may give (ABI 1.3), else "".
std::string material_note(const Plugin& law, const millsim_param_spec& p) {
  const uint32_t flags = material_flags(law, p);
  if (!(flags & MILLSIM_PARAM_MATERIAL)) return {};
  if (law.combine_materials() != nullptr) return " (material: the law combines two)";
  if (flags & MILLSIM_PARAM_COMBINE_HARMONIC) return " (material: harmonic mean for a pair)";
  if (flags & MILLSIM_PARAM_COMBINE_GEOMETRIC) return " (material: geometric mean for a pair)";
  return " (material: arithmetic mean for a pair)";
}

} // namespace

int plugins_command() {
  PluginRegistry registry(PluginRegistry::standard_search_path({}));
  std::vector<std::string> problems;
  const auto plugins = registry.discover(problems);
  fmt::print("search path:\n");
  for (const auto& p : registry.search_path())
    fmt::print("  {}\n", p.string());
  for (const auto& plugin : plugins) {
    const auto& m = plugin->manifest();
    fmt::print("\n{} ({} {}, ABI {}.{})\n  {}\n  reference: {}\n  path: {}\n", m.name,
               kind_name(m.kind), m.version, m.abi_major, m.abi_minor, m.summary, m.reference,
               plugin->path().string());
    for (const auto& p : plugin->params()) {
      const std::string fallback = (p.flags & MILLSIM_PARAM_REQUIRED)
                                       ? std::string("required")
                                       : fmt::format("default {:g}", p.default_value);
      const bool realised = (p.flags & MILLSIM_PARAM_RESTITUTION) && m.abi_minor >= 1;
      fmt::print("    {:<20} [{}] {}, {}; {}{}{}\n", p.name, p.unit, fallback, bound_text(p), p.doc,
                 realised ? " (calibrated at start-up to be realised)" : "",
                 material_note(*plugin, p));
    }
    if (m.kind == MILLSIM_KIND_CONTACT_LAW) {
      for (size_t h = 0; h < m.contact_law->n_history; ++h) {
        const auto& spec = m.contact_law->history[h];
        fmt::print("    history: {} [{}], {} under i <-> j\n", spec.name, spec.unit,
                   spec.parity > 0 ? "even" : "odd");
      }
      if (const millsim_contact_law_3d_api* law_3d = plugin->contact_law_3d()) {
        fmt::print("    3D contacts: yes\n");
        for (size_t h = 0; h < law_3d->n_history; ++h) {
          const auto& spec = law_3d->history[h];
          fmt::print("    history 3D: {} [{}], {}, {} under i <-> j\n", spec.name, spec.unit,
                     spec.kind == MILLSIM_HISTORY_TANGENT_VECTOR ? "tangent vector" : "scalar",
                     spec.parity > 0 ? "even" : "odd");
        }
      } else {
        fmt::print("    3D contacts: no (2D scenes only)\n");
      }
    }
  }
  for (const auto& problem : problems)
    fmt::print(stderr, "refused: {}\n", problem);
  return plugins.empty() ? exit_failure : exit_ok;
}

} // namespace millsim::cli
