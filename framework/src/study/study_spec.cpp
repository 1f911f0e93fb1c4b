#include "study/study_spec.hpp"

#include "io/number_text.hpp"
#include "scene/input_file.hpp"
#include "scene/resource_limits.hpp"

#include "scene/scene_reader.hpp"
#include "scene/table_reader.hpp"
#include "study/toml_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace millsim {

namespace {

// What one axis value or seed holds while the study is read [bytes].
constexpr double bytes_per_value = 128.0;

const std::vector<std::string> study_keys = {"base", "scene", "set", "mode", "seeds", "axis"};
const std::vector<std::string> axis_keys = {"key", "values", "range", "labels"};

void reject_unknown(const toml::table& table, const std::vector<std::string>& allowed,
                    const std::string& prefix, const std::string& source) {
  for (auto&& [k, v] : table) {
    const std::string name(k.str());
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    std::string message = "unknown study key";
    if (auto guess = closest_word(name, allowed)) message += "; did you mean '" + *guess + "'?";
    throw SceneError(place_of(v, source), prefix + name, message);
  }
}

double range_number(const toml::table& range, std::string_view key, const std::string& where_key,
                    const SourcePlace& table_place, const std::string& source) {
  const toml::node* n = range.get(key);
  if (n == nullptr) throw SceneError(table_place, where_key, "range needs from, to and steps");
  if (!n->is_number()) throw SceneError(place_of(*n, source), where_key, "expected a number");
  return *n->value<double>();
}

StudyAxis read_axis(const toml::node& node, size_t index, const std::string& source) {
  const std::string name = "axis[" + std::to_string(index + 1) + "]";
  const toml::table* t = node.as_table();
  if (t == nullptr) throw SceneError(place_of(node, source), name, "expected a [[axis]] table");
  reject_unknown(*t, axis_keys, name + ".", source);
  StudyAxis axis;
  axis.place = place_of(*t, source);
  const toml::node* key = t->get("key");
  if (key == nullptr || !key->is_string())
    throw SceneError(axis.place, name + ".key",
                     "expected the swept scene key, e.g. \"charge.filling\"");
  axis.key = *key->value<std::string>();
  axis.place = place_of(*key, source);
  const toml::node* values = t->get("values");
  const toml::node* range = t->get("range");
  if ((values == nullptr) == (range == nullptr))
    throw SceneError(axis.place, axis.key, "give exactly one of values = [...] and range = {...}");
  if (values != nullptr) {
    const toml::array* list = values->as_array();
    if (list == nullptr || list->empty())
      throw SceneError(place_of(*values, source), axis.key, "values must be a non-empty array");
    for (const toml::node& v : *list) {
      axis.values.push_back(toml_value_text(v));
      axis.numbers.push_back(v.is_number() ? v.value<double>() : std::nullopt);
      axis.places.push_back(place_of(v, source));
    }
  } else {
    const toml::table* r = range->as_table();
    const SourcePlace where = place_of(*range, source);
    if (r == nullptr) throw SceneError(where, axis.key, "range must be { from, to, steps }");
    reject_unknown(*r, {"from", "to", "steps"}, axis.key + ".range.", source);
    const double from = range_number(*r, "from", axis.key, where, source);
    const double to = range_number(*r, "to", axis.key, where, source);
    const toml::node* steps = r->get("steps");
    if (steps == nullptr || !steps->is_integer() || *steps->value<int64_t>() < 2)
      throw SceneError(steps ? place_of(*steps, source) : where, axis.key,
                       "range.steps must be an integer >= 2");
    const int64_t n = *steps->value<int64_t>();
    // Each value is kept as text, number and place, and each makes at least one case.
    check_resource(Resource::memory, static_cast<double>(n) * bytes_per_value,
                   place_of(*steps, source), axis.key, fmt::format("a range of {} steps", n));
    for (int64_t k = 0; k < n; ++k) {
      // Computed as from + k (to - from) / (n - 1), so the ends are exact.
      const double x =
          k + 1 == n ? to
                     : from + static_cast<double>(k) * (to - from) / static_cast<double>(n - 1);
      axis.values.push_back(exact_number_text(x));
      axis.numbers.push_back(x);
      axis.places.push_back(where);
    }
  }
  if (const toml::node* labels = t->get("labels")) {
    const toml::array* list = labels->as_array();
    if (list == nullptr || list->size() != axis.values.size() ||
        !list->is_homogeneous(toml::node_type::string))
      throw SceneError(place_of(*labels, source), axis.key,
                       "labels must be strings, one per value");
    for (const toml::node& l : *list)
      axis.labels.push_back(*l.value<std::string>());
    axis.labelled = true;
  } else {
    axis.labels = axis.values;
  }
  return axis;
}

std::vector<int64_t> read_seeds(const toml::node& node, const std::string& source) {
  const SourcePlace where = place_of(node, source);
  std::vector<int64_t> seeds;
  if (const auto count = node.value_exact<int64_t>()) {
    if (*count < 1) throw SceneError(where, "seeds", "seeds must be >= 1");
    check_resource(Resource::memory, static_cast<double>(*count) * bytes_per_value, where, "seeds",
                   fmt::format("{} seeds", *count));
    for (int64_t s = 1; s <= *count; ++s)
      seeds.push_back(s);
    return seeds;
  }
  const toml::array* list = node.as_array();
  if (list == nullptr || list->empty() || !list->is_homogeneous(toml::node_type::integer))
    throw SceneError(where, "seeds", "seeds must be a count N or a list of integer seeds");
  std::set<int64_t> seen;
  for (const toml::node& s : *list) {
    const int64_t v = *s.value<int64_t>();
    if (v < 0) throw SceneError(place_of(s, source), "seeds", "a seed must be >= 0");
    if (!seen.insert(v).second)
      throw SceneError(place_of(s, source), "seeds", "seed " + std::to_string(v) + " repeats");
    seeds.push_back(v);
  }
  return seeds;
}

} // namespace

StudySpec parse_study_text(std::string_view text, const std::string& source, const fs::path& dir) {
  const toml::table doc = parse_scene_text(text, source);
  reject_unknown(doc, study_keys, "", source);
  StudySpec study;
  study.source = source;

  const toml::node* base = doc.get("base");
  const toml::node* inline_scene = doc.get("scene");
  if ((base == nullptr) == (inline_scene == nullptr))
    throw SceneError({source, 1, 1}, "base",
                     "give exactly one of base = \"scene.toml\" and an inline [scene] table");
  if (base != nullptr) {
    if (!base->is_string())
      throw SceneError(place_of(*base, source), "base", "expected the path of a scene file");
    fs::path file(*base->value<std::string>());
    if (file.is_relative()) file = dir / file;
    file = file.lexically_normal();
    try {
      study.base = parse_scene_file(file);
    } catch (const SceneError& e) {
      if (e.where().line > 0) throw; // an error inside the base scene names its own place
      throw SceneError(place_of(*base, source), "base", e.what());
    }
    study.base_source = file.string();
    study.base_dir = fs::absolute(file).parent_path();
  } else {
    if (!inline_scene->is_table())
      throw SceneError(place_of(*inline_scene, source), "scene", "expected a [scene] table");
    study.base = *inline_scene->as_table();
    study.base_source = source;
    study.base_dir = fs::absolute(dir);
  }

  if (const toml::node* set = doc.get("set")) {
    const toml::array* list = set->as_array();
    if (list == nullptr || !list->is_homogeneous(toml::node_type::string))
      throw SceneError(place_of(*set, source), "set", "expected [\"KEY=VALUE\", ...]");
    for (const toml::node& o : *list) {
      study.overrides.push_back(*o.value<std::string>());
      study.override_places.push_back(place_of(o, source));
    }
  }

  if (const toml::node* mode = doc.get("mode")) {
    const auto m = mode->value_exact<std::string>();
    if (m == "grid")
      study.mode = StudyMode::grid;
    else if (m == "one_at_a_time")
      study.mode = StudyMode::one_at_a_time;
    else
      throw SceneError(place_of(*mode, source), "mode", "expected \"grid\" or \"one_at_a_time\"");
  }

  if (const toml::node* seeds = doc.get("seeds")) study.seeds = read_seeds(*seeds, source);

  const toml::node* axes = doc.get("axis");
  if (axes == nullptr || !axes->is_array_of_tables() || axes->as_array()->empty())
    throw SceneError(axes ? place_of(*axes, source) : SourcePlace{source, 1, 1}, "axis",
                     "a study needs at least one [[axis]] with key and values or range");
  std::set<std::string> keys;
  for (size_t k = 0; k < axes->as_array()->size(); ++k) {
    StudyAxis axis = read_axis((*axes->as_array())[k], k, source);
    if (!keys.insert(axis.key).second)
      throw SceneError(axis.place, axis.key, "this key is swept by two axes");
    if (axis.key == "run.seed" && !study.seeds.empty())
      throw SceneError(axis.place, axis.key, "run.seed is set by seeds; sweep one or the other");
    study.axes.push_back(std::move(axis));
  }
  return study;
}

StudySpec parse_study_file(const fs::path& file) {
  const std::string text =
      read_input_file(file, "", "study file", resource_limit(Resource::input_bytes));
  return parse_study_text(text, file.string(), fs::absolute(file).parent_path());
}

} // namespace millsim
