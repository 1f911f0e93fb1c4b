#include "uncertainty/measured_power.hpp"

#include "scene/table_reader.hpp"

#include <map>

namespace millsim {

std::optional<MeasuredPower> read_measured_power(const toml::table& scene, const std::string& source) {
  const toml::node* node = scene.get(validation_table);
  if (node == nullptr) return std::nullopt;
  if (!node->is_table())
    throw SceneError(place_of(*node, source), validation_table, "expected a table [validation]");
  toml::table resolved;
  std::map<std::string, SourcePlace> places;
  TableReader table(node->as_table(), validation_table, source, resolved, places);
  MeasuredPower m;
  m.kw = table.number("measured_kw", std::nullopt, {0.0, 1e6, true, false}, "kW");
  m.uncertainty_kw = table.number("uncertainty_kw", 0.0, {0.0, 1e6}, "kW");
  m.basis = table.text("basis", std::nullopt, {"net", "gross"});
  table.reject_unknown();
  return m;
}

} // namespace millsim
