// The observers a scene's [output] switches on, fed by the engine's per-step hook, and the
// files and summary entries they produce.
#pragma once

#include "core/contact_observer.hpp"
#include "observe/charge_profile.hpp"
#include "observe/end_wall_wear.hpp"
#include "observe/impact_spectra.hpp"
#include "observe/vtk_series.hpp"
#include "observe/wear_map.hpp"
#include "scene/scene.hpp"
#include "setup/mill_setup.hpp"

#include <toml++/toml.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

namespace millsim::observe {

// The same observers run on the 3D engine (slab_3d and mill_3d), fed by its 3D contacts, and
// write the same files; a whole mill adds its end walls' wear map. Figures are the whole
// mill's: the slice's times mass_scale, the slab's times mill length over slab thickness (its
// mass_scale), the whole mill's as they are.
class ObserverSet : public ContactObserver, public ContactObserver3d {
public:
  // Measures from the start of the measured revolutions (or from the first step observed
  // after it, for a resumed run); VTK frames from the first step on. Writes into `dir`.
  ObserverSet(const SceneSpec& scene, const MillModel& model, std::filesystem::path dir);
  void observe(const StepContacts& step) override;
  void observe(const StepContacts3d& step) override;
  void renumbered(std::span<const uint32_t> new_slot) override;

  // Rewrites every result file (CSV, PNG) atomically with what is measured so far.
  void write_results() const;
  // The observers' figures for summary.json.
  toml::table summary() const;
  // File names written, for the terminal.
  std::vector<std::string> files() const;

private:
  std::filesystem::path dir_;
  ModelKind kind_;
  std::string scaling_; // the scaling as the files' headers state it
  double mass_scale_, mill_length_, shell_radius_, probe_radius_;
  double critical_speed_fraction_, filling_;
  std::vector<millsim_primitive> outline_;
  std::unique_ptr<ImpactSpectra> spectra_;
  std::unique_ptr<WearMap> wear_;
  std::unique_ptr<EndWallWear> end_wear_; // mill_3d only
  std::unique_ptr<ChargeProfile> profile_;
  std::unique_ptr<VtkSeries> vtk_;
  std::vector<ContactObserver*> active_;
  std::vector<ContactObserver3d*> active_3d_;
};

} // namespace millsim::observe
