#include "uncertainty/uncertain_inputs.hpp"

#include "io/number_text.hpp"
#include "scene/table_reader.hpp"
#include "study/toml_text.hpp"

#include <boost/math/distributions/normal.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace millsim {
namespace {

const std::vector<std::string> distribution_names = {"uniform", "normal", "choice"};

bool is_distribution(const toml::table& t) {
  return t.size() == 1 && std::find(distribution_names.begin(), distribution_names.end(),
                                    std::string(t.cbegin()->first.str())) != distribution_names.end();
}

// Two finite numbers [a, b].
std::pair<double, double> number_pair(const toml::node& node, const UncertainInput& input,
                                      const char* what) {
  const toml::array* a = node.as_array();
  if (a == nullptr || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
    throw SceneError(input.place, input.key, fmt::format("expected {} with two numbers", what));
  const double x = (*a)[0].value<double>().value(), y = (*a)[1].value<double>().value();
  if (!std::isfinite(x) || !std::isfinite(y))
    throw SceneError(input.place, input.key, fmt::format("{}: both numbers must be finite", what));
  return {x, y};
}

UncertainInput read_one(const std::string& key, const toml::table& t, const std::string& source) {
  UncertainInput input;
  input.key = key;
  input.place = place_of(t, source);
  const std::string name(t.cbegin()->first.str());
  const toml::node& value = t.cbegin()->second;
  if (name == "uniform") {
    input.kind = DistributionKind::uniform;
    std::tie(input.first, input.second) = number_pair(value, input, "uniform = [lo, hi]");
    if (!(input.first < input.second))
      throw SceneError(input.place, key, "uniform = [lo, hi] needs lo < hi");
  } else if (name == "normal") {
    input.kind = DistributionKind::normal;
    std::tie(input.first, input.second) = number_pair(value, input, "normal = [mean, sd]");
    if (!(input.second > 0.0))
      throw SceneError(input.place, key, "normal = [mean, sd] needs sd > 0");
  } else {
    input.kind = DistributionKind::choice;
    const toml::array* a = value.as_array();
    if (a == nullptr || a->size() < 2)
      throw SceneError(input.place, key, "choice = [...] needs at least two values");
    for (const toml::node& v : *a) input.choices.push_back(toml_value_text(v));
  }
  return input;
}

void collect(const toml::table& table, const std::string& prefix, const std::string& source,
             std::vector<UncertainInput>& out) {
  for (auto&& [k, node] : table) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    const toml::table* t = node.as_table();
    if (t == nullptr)
      throw SceneError(place_of(node, source), std::string(uncertain_table) + "." + key,
                       "expected a distribution: { uniform = [lo, hi] }, { normal = [mean, sd] } "
                       "or { choice = [...] }");
    if (is_distribution(*t)) {
      out.push_back(read_one(key, *t, source));
      continue;
    }
    const bool all_tables = !t->empty() && std::all_of(t->cbegin(), t->cend(), [](auto&& entry) {
      return entry.second.is_table();
    });
    if (!all_tables) {
      std::string message = "expected one distribution: uniform, normal or choice";
      if (!t->empty())
        if (auto guess = closest_word(t->cbegin()->first.str(), distribution_names))
          message += "; did you mean '" + *guess + "'?";
      throw SceneError(place_of(node, source), std::string(uncertain_table) + "." + key, message);
    }
      collect(*t, key, source, out);
  }
}

double truncated_normal_quantile(double mean, double sd, double u) {
  const boost::math::normal_distribution<double> normal(mean, sd);
  return boost::math::quantile(normal, normal_truncation / 2 + (1.0 - normal_truncation) * u);
}

} // namespace

std::vector<UncertainInput> read_uncertain_inputs(const toml::table& scene, const std::string& source) {
  std::vector<UncertainInput> inputs;
  const toml::node* node = scene.get(uncertain_table);
  if (node == nullptr) return inputs;
  const toml::table* table = node->as_table();
  if (table == nullptr)
    throw SceneError(place_of(*node, source), uncertain_table, "expected a table [uncertain]");
  collect(*table, "", source, inputs);
  return inputs;
}

std::string value_text_at(const UncertainInput& input, double u) {
  switch (input.kind) {
  case DistributionKind::uniform:
    return exact_number_text(input.first + (input.second - input.first) * u);
  case DistributionKind::normal:
    return exact_number_text(truncated_normal_quantile(input.first, input.second, u));
  case DistributionKind::choice: {
    const auto n = input.choices.size();
    return input.choices[std::min(n - 1, static_cast<size_t>(u * static_cast<double>(n)))];
  }
  }
  return {};
}

std::vector<std::string> uncertain_extremes(const UncertainInput& input) {
  if (input.kind == DistributionKind::choice) return input.choices;
  return {value_text_at(input, 0.0), value_text_at(input, 1.0)};
}

} // namespace millsim
