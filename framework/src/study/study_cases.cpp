#include "study/study_cases.hpp"

#include "scene/resource_limits.hpp"
#include "scene/scene_reader.hpp"
#include "study/toml_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

namespace millsim {

namespace {

// Memory a resolved case holds beyond its balls, and per placed ball [bytes]: above the
// growth reported for a study of 100 000 small cases (2.4 GB in a minute, 24 kB a case).
constexpr double bytes_per_case = 32768.0;
constexpr double bytes_per_placed_ball = 160.0;

uint64_t fnv1a(std::string_view text) {
  uint64_t h = 14695981039346656037ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

// Which value of each axis every case takes (-1: the base scene's), in study order.
std::vector<std::pair<std::vector<int>, int>> combinations(const StudySpec& study) {
  const int axes = static_cast<int>(study.axes.size());
  std::vector<std::pair<std::vector<int>, int>> out;
  if (study.mode == StudyMode::one_at_a_time) {
    for (int a = 0; a < axes; ++a)
      for (int v = 0; v < static_cast<int>(study.axes[a].values.size()); ++v) {
        std::vector<int> index(axes, -1);
        index[a] = v;
        out.emplace_back(index, a);
      }
    return out;
  }
  if (study.mode == StudyMode::paired) {
    const int samples = axes == 0 ? 0 : static_cast<int>(study.axes.front().values.size());
    for (int p = 0; p < samples; ++p) out.emplace_back(std::vector<int>(axes, p), -1);
    return out;
  }
  std::vector<int> index(axes, 0);
  for (;;) {
    out.emplace_back(index, -1);
    int a = axes - 1; // the last axis varies fastest
    while (a >= 0 && ++index[a] == static_cast<int>(study.axes[a].values.size()))
      index[a--] = 0;
    if (a < 0) return out;
  }
}

// The message of an error raised by an override, without its "--set KEY: " place.
std::string override_message(const SceneError& e) {
  const std::string text = e.what();
  const std::string prefix = e.where().source + ": ";
  return text.starts_with(prefix) ? text.substr(prefix.size()) : text;
}

// Resolves one case; a SceneError raised by a value of an axis (or a study override) is
// moved to that value's place in the study file.
SceneSpec resolve_case(const StudySpec& study, const std::vector<std::string>& assignments,
                       const std::vector<SourcePlace>& places) {
  toml::table doc = study.base;
  for (size_t k = 0; k < assignments.size(); ++k) {
    try {
      apply_override(doc, assignments[k]);
    } catch (const SceneError& e) {
      throw SceneError(places[k], e.key(), override_message(e));
    }
  }
  try {
    return resolve_scene(doc, study.base_source, study.base_dir);
  } catch (const SceneError& e) {
    for (size_t k = 0; k < assignments.size(); ++k)
      if (e.where().source == "--set " + e.key() &&
          assignments[k].compare(0, e.key().size() + 1, e.key() + "=") == 0)
        throw SceneError(places[k], e.key(), override_message(e));
    throw;
  }
}

} // namespace

double study_case_count(const StudySpec& study) {
  double count = study.mode == StudyMode::grid ? 1.0 : 0.0;
  for (const StudyAxis& axis : study.axes)
    count = study.mode == StudyMode::grid ? count * static_cast<double>(axis.values.size())
                                          : count + static_cast<double>(axis.values.size());
  return count * static_cast<double>(std::max<size_t>(1, study.seeds.size()));
}

std::vector<StudyCase> expand_study(const StudySpec& study,
                                    const std::function<void(int)>& progress) {
  // A case holds its resolved scene, its canonical text and its built mill (the placed balls):
  // refused up front by the count, then by the running total as the mills are built.
  const double count = study_case_count(study);
  const SourcePlace where{study.source, 0, 0};
  check_resource(Resource::memory, count * bytes_per_case, where, "axis",
                 fmt::format("a study of {:.3g} cases", count));
  std::vector<StudyCase> cases;
  double bytes = 0.0;
  const std::vector<int64_t> no_seed{-1};
  const auto& seeds = study.seeds.empty() ? no_seed : study.seeds;
  for (const auto& [index, swept] : combinations(study)) {
    for (const int64_t seed : seeds) {
      StudyCase c;
      c.number = static_cast<int>(cases.size()) + 1;
      c.value_index = index;
      c.swept_axis = swept;
      std::vector<SourcePlace> places = study.override_places;
      c.assignments = study.overrides;
      for (size_t a = 0; a < study.axes.size(); ++a) {
        if (index[a] < 0) continue;
        c.assignments.push_back(study.axes[a].key + "=" + study.axes[a].values[index[a]]);
        places.push_back(study.axes[a].places[index[a]]);
      }
      if (seed >= 0) {
        c.assignments.push_back("run.seed=" + std::to_string(seed));
        places.push_back({study.source, 0, 0});
      }
      c.scene = resolve_case(study, c.assignments, places);
      try {
        c.model = std::make_shared<const MillModel>(build_mill(c.scene));
      } catch (const SceneError& e) {
        throw SceneError(
            {study.source, 0, 0}, "",
            fmt::format("case {} ({}): {}", c.number, fmt::join(c.assignments, " "), e.what()));
      }
      for (const StudyAxis& axis : study.axes) {
        const toml::node* v = c.scene.resolved.at_path(axis.key).node();
        c.axis_values.push_back(v ? toml_value_text(*v) : std::string());
      }
      c.seed = static_cast<int64_t>(c.scene.seed);
      std::ostringstream canonical;
      canonical << c.scene.resolved;
      c.canonical = canonical.str();
      c.id = fmt::format("{:016x}", fnv1a(c.canonical));
      bytes += bytes_per_case + bytes_per_placed_ball * c.model->balls;
      check_resource(Resource::memory, bytes, where, "axis",
                     fmt::format("the study's cases (at case {} of {:.0f})", c.number, count));
      cases.push_back(std::move(c));
      if (progress) progress(static_cast<int>(cases.size()));
    }
  }
  return cases;
}

} // namespace millsim
