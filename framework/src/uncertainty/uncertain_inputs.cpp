#include "uncertainty/uncertain_inputs.hpp"

#include "io/number_text.hpp"
#include "scene/table_reader.hpp"
#include "study/toml_text.hpp"

#include <boost/math/distributions/normal.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace millsim {
namespace {

const std::vector<std::string> distribution_names = {"uniform", "normal", "choice"};

// The distribution's name: the table's one key, beside `within` for a normal.
std::optional<std::string> distribution_name(const toml::table& t) {
  for (auto&& [key, value] : t) {
    const std::string name(key.str());
    const bool bounded_normal = t.size() == 2 && name == "normal" && t.contains("within");
    if ((t.size() == 1 || bounded_normal) &&
        std::find(distribution_names.begin(), distribution_names.end(), name) !=
            distribution_names.end())
      return name;
  }
  return std::nullopt;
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

// The cumulative probabilities that bound a normal: its central 99.9 %, cut to `within`.
void bound_normal(const toml::table& t, UncertainInput& input) {
  input.lowest_probability = normal_truncation / 2;
  input.highest_probability = 1.0 - normal_truncation / 2;
  const toml::node* within = t.get("within");
  if (within == nullptr) return;
  const auto [lo, hi] = number_pair(*within, input, "within = [lo, hi]");
  if (!(lo < hi)) throw SceneError(input.place, input.key, "within = [lo, hi] needs lo < hi");
  const boost::math::normal_distribution<double> normal(input.first, input.second);
  input.lowest_probability = std::max(input.lowest_probability, boost::math::cdf(normal, lo));
  input.highest_probability = std::min(input.highest_probability, boost::math::cdf(normal, hi));
  if (!(input.lowest_probability < input.highest_probability))
    throw SceneError(input.place, input.key,
                     fmt::format("within = [{}, {}] lies outside the central 99.9 % of the normal "
                                 "(mean {} +- 3.29 x sd {}): nothing is left to draw",
                                 lo, hi, input.first, input.second));
}

UncertainInput read_one(const std::string& key, const toml::table& t, const std::string& name,
                        const std::string& source) {
  UncertainInput input;
  input.key = key;
  input.place = place_of(t, source);
  const toml::node& value = *t.get(name);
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
    bound_normal(t, input);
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
    if (const auto name = distribution_name(*t)) {
      out.push_back(read_one(key, *t, *name, source));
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

double truncated_normal_quantile(const UncertainInput& input, double u) {
  const boost::math::normal_distribution<double> normal(input.first, input.second);
  return boost::math::quantile(normal, input.lowest_probability +
                                           (input.highest_probability - input.lowest_probability) * u);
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
    return exact_number_text(truncated_normal_quantile(input, u));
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
