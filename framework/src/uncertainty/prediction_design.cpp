#include "uncertainty/prediction_design.hpp"

#include "scene/scene_reader.hpp"
#include "uncertainty/latin_hypercube.hpp"

#include <fmt/format.h>

#include <charconv>
#include <optional>

namespace millsim {

std::vector<UncertainInput> checked_uncertain_inputs(const std::filesystem::path& scene_file,
                                                     const std::vector<std::string>& overrides) {
  const std::string source = scene_file.string();
  toml::table nominal = parse_scene_file(scene_file);
  const std::vector<UncertainInput> inputs = read_uncertain_inputs(nominal, source);
  nominal.erase(uncertain_table);
  for (const std::string& o : overrides) apply_override(nominal, o);
  const auto base_dir = std::filesystem::absolute(scene_file).parent_path();
  if (inputs.empty()) return inputs;
  resolve_scene(nominal, source, base_dir); // a fault of the scene itself is not an input's
  for (const UncertainInput& input : inputs)
    for (const std::string& value : uncertain_extremes(input)) {
      toml::table doc = nominal;
      try {
        apply_override(doc, input.key + "=" + value);
        resolve_scene(doc, source, base_dir);
      } catch (const SceneError& e) {
        throw SceneError(input.place, std::string(uncertain_table) + "." + input.key,
                         fmt::format("the distribution reaches {}, which the scene refuses: {}",
                                     value, e.what()));
      }
    }
  return inputs;
}

StudyAxis paired_axis(std::string key, const SourcePlace& place, std::vector<std::string> values) {
  StudyAxis axis;
  axis.key = std::move(key);
  axis.place = place;
  for (const std::string& v : values) {
    double x = 0.0;
    const auto [end, error] = std::from_chars(v.data(), v.data() + v.size(), x);
    axis.numbers.push_back(error == std::errc() && end == v.data() + v.size()
                               ? std::optional<double>(x)
                               : std::nullopt);
    axis.places.push_back(place);
  }
  axis.labels = values;
  axis.values = std::move(values);
  return axis;
}

StudySpec paired_study(const std::filesystem::path& scene_file,
                       const std::vector<std::string>& overrides) {
  StudySpec study;
  study.source = scene_file.string();
  study.base_source = scene_file.string();
  study.base_dir = std::filesystem::absolute(scene_file).parent_path();
  study.base = parse_scene_file(scene_file);
  study.base.erase(uncertain_table);
  for (const std::string& o : overrides) {
    study.overrides.push_back(o);
    study.override_places.push_back({"--set " + o.substr(0, o.find('=')), 0, 0});
  }
  study.mode = StudyMode::paired;
  return study;
}

PredictionDesign prediction_design(const std::filesystem::path& scene_file,
                                   const std::vector<std::string>& overrides, int samples,
                                   uint64_t seed) {
  PredictionDesign design;
  design.inputs = checked_uncertain_inputs(scene_file, overrides);
  design.study = paired_study(scene_file, overrides);
  StudySpec& study = design.study;
  design.coordinates = latin_hypercube(samples, static_cast<int>(design.inputs.size()), seed);
  for (size_t i = 0; i < design.inputs.size(); ++i) {
    std::vector<std::string> values;
    for (int p = 0; p < samples; ++p)
      values.push_back(value_text_at(design.inputs[i], design.coordinates[p][i]));
    study.axes.push_back(paired_axis(design.inputs[i].key, design.inputs[i].place, values));
  }
  std::vector<std::string> seeds;
  for (int p = 0; p < samples; ++p) seeds.push_back(std::to_string(seed + static_cast<uint64_t>(p)));
  study.axes.push_back(paired_axis("run.seed", {study.source, 0, 0}, seeds));
  return design;
}

} // namespace millsim
