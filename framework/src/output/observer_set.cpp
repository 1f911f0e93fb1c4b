#include "output/observer_set.hpp"

#include "draw/observer_pictures.hpp"
#include "io/atomic_file.hpp"
#include "observe/morrell_angles.hpp"
#include "observe/observe_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numbers>

namespace millsim::observe {

namespace {

double largest_diameter(const SceneSpec& scene) {
  double d = 0.0;
  for (const auto& s : scene.charge.sizes)
    d = std::max(d, s.diameter);
  return d;
}

std::string scaling_text(ModelKind kind, double scale) {
  switch (kind) {
  case ModelKind::slice_2d:
    return fmt::format("slice x {:.6g}", scale);
  case ModelKind::slab_3d:
    return fmt::format("slab x {:.6g}, mill length over slab thickness", scale);
  case ModelKind::mill_3d:
    break;
  }
  return "not scaled: the whole mill";
}

// summary.json's key for the model's own (unscaled) power.
const char* own_power_key(ModelKind kind) {
  return kind == ModelKind::slice_2d  ? "slice_power_w"
         : kind == ModelKind::slab_3d ? "slab_power_w"
                                      : "mill_power_w";
}

double degrees(double radians) {
  return radians * 180.0 / std::numbers::pi;
}

// Angles in [0, 2 pi).
double wrapped(double a) {
  const double two_pi = 2.0 * std::numbers::pi;
  return std::fmod(std::fmod(a, two_pi) + two_pi, two_pi);
}

} // namespace

ObserverSet::ObserverSet(const SceneSpec& scene, const MillModel& model, std::filesystem::path dir)
    : dir_(std::move(dir)), kind_(model.kind), scaling_(scaling_text(model.kind, model.mass_scale)),
      mass_scale_(model.mass_scale), mill_length_(scene.mill_length),
      shell_radius_(0.5 * scene.mill_diameter),
      probe_radius_(0.5 * scene.mill_diameter - largest_diameter(scene)),
      critical_speed_fraction_(scene.critical_speed_fraction), filling_(scene.charge.filling),
      outline_(model.setup_3d ? model.setup_3d->liner : model.setup.liner) {
  const OutputOptions& o = scene.output;
  const uint64_t start =
      revolution_end_step(model.schedule, scene.time_step, model.schedule.settle_revolutions);
  const bool end_walls = model.kind == ModelKind::mill_3d;
  if (o.impact_spectra)
    spectra_ = std::make_unique<ImpactSpectra>(start, o.spectra_bins_per_decade,
                                               end_walls ? pair_class_count_3d : pair_class_count);
  if (o.wear_map) wear_ = std::make_unique<WearMap>(outline_, start, o.wear_bin_length);
  if (o.wear_map && end_walls)
    end_wear_ = std::make_unique<EndWallWear>(shell_radius_, start, o.wear_bin_length);
  if (o.charge_profile)
    profile_ =
        std::make_unique<ChargeProfile>(shell_radius_, o.profile_cell, o.profile_every, start);
  if (o.vtk_every > 0.0)
    vtk_ = std::make_unique<VtkSeries>(dir_, o.vtk_every, outline_, shell_radius_);
  for (ContactObserver* p : std::initializer_list<ContactObserver*>{spectra_.get(), wear_.get(),
                                                                    profile_.get(), vtk_.get()})
    if (p != nullptr) active_.push_back(p);
  for (ContactObserver3d* p : std::initializer_list<ContactObserver3d*>{
           spectra_.get(), wear_.get(), end_wear_.get(), profile_.get(), vtk_.get()})
    if (p != nullptr) active_3d_.push_back(p);
}

void ObserverSet::observe(const StepContacts& step) {
  for (ContactObserver* p : active_)
    p->observe(step);
}

void ObserverSet::observe(const StepContacts3d& step) {
  for (ContactObserver3d* p : active_3d_)
    p->observe(step);
}

void ObserverSet::renumbered(std::span<const uint32_t> new_slot) {
  for (ContactObserver3d* p : active_3d_)
    p->renumbered(new_slot);
}

void ObserverSet::write_results() const {
  if (spectra_) {
    const SpectraResult r = spectra_->result();
    if (r.window_s > 0.0) {
      write_file_atomically(dir_ / "impact_spectra.csv", spectra_csv(r, mass_scale_, scaling_));
      write_spectra_pngs(r, mass_scale_, dir_);
    }
  }
  if (wear_) {
    const WearResult r = wear_->result();
    if (r.window_s > 0.0) {
      write_file_atomically(dir_ / "wear_map.csv",
                            wear_csv(r, mass_scale_, scaling_, mill_length_));
      write_wear_png(r, *wear_, mass_scale_, mill_length_, shell_radius_, dir_ / "wear_map.png");
      write_wear_profile_png(r, mass_scale_, mill_length_, dir_ / "wear_profile.png");
    }
  }
  if (end_wear_) {
    const EndWallWearResult r = end_wear_->result();
    if (r.window_s > 0.0) {
      write_file_atomically(dir_ / "end_wall_wear.csv", end_wall_wear_csv(r));
      write_file_atomically(dir_ / "end_wall_wear_by_angle.csv", end_wall_wear_by_angle_csv(r));
      write_end_wall_wear_png(r, dir_ / "end_wall_wear.png");
      write_end_wall_wear_by_angle_png(r, dir_ / "end_wall_wear_by_angle.png");
    }
  }
  if (profile_ && profile_->samples() > 0) {
    const OccupancyGrid g = profile_->occupancy();
    write_file_atomically(dir_ / "charge_occupancy.csv",
                          occupancy_csv(g, is_3d(kind_) ? "volume" : "area"));
    write_profile_png(g, charge_shape(g, probe_radius_),
                      morrell_angles(critical_speed_fraction_, filling_), shell_radius_,
                      dir_ / "charge_profile.png");
  }
}

std::vector<std::string> ObserverSet::files() const {
  std::vector<std::string> f;
  if (spectra_)
    f.insert(f.end(),
             {"impact_spectra.csv", "impact_energy_density.png", "impact_energy_cumulative.png",
              "impact_velocity_density.png", "impact_velocity_cumulative.png"});
  if (wear_) f.insert(f.end(), {"wear_map.csv", "wear_map.png", "wear_profile.png"});
  if (end_wear_)
    f.insert(f.end(), {"end_wall_wear.csv", "end_wall_wear_by_angle.csv", "end_wall_wear.png",
                       "end_wall_wear_by_angle.png"});
  if (profile_) f.insert(f.end(), {"charge_occupancy.csv", "charge_profile.png"});
  if (vtk_) f.insert(f.end(), {"vtk/balls.pvd", "vtk/liner.pvd"});
  return f;
}

toml::table ObserverSet::summary() const {
  toml::table out;
  if (spectra_) {
    const SpectraResult r = spectra_->result();
    toml::table t{{"window_s", r.window_s},
                  {"scaling", kind_ == ModelKind::slice_2d
                                  ? std::string("slice rates x mass_scale, as the power")
                                  : scaling_ + ", as the power"},
                  {"collision", "one contact key (ball pair, or ball and one liner feature) "
                                "from its first to its last step; impact velocity = normal "
                                "approach speed in its first step"}};
    double total = 0.0;
    for (int c = 0; c < r.classes; ++c) {
      double events = 0.0, energy = 0.0;
      for (size_t b = 0; b < r.energy_bins.size(); ++b) {
        events += r.by_energy[c].events[b];
        energy += r.by_energy[c].energy[b];
      }
      total += energy;
      const double per_s = r.window_s > 0 ? 1.0 / r.window_s : 0.0;
      t.insert(pair_class_names[c],
               toml::table{{"events_per_s", events * per_s * mass_scale_},
                           {"power_w", energy * per_s * mass_scale_},
                           {"mean_energy_j", events > 0 ? energy / events : 0.0}});
    }
    t.insert(own_power_key(kind_), r.window_s > 0 ? total / r.window_s : 0.0);
    out.insert("impact_spectra", std::move(t));
  }
  if (wear_) {
    const WearResult r = wear_->result();
    double normal = 0.0, shear = 0.0;
    for (const WearBin& b : r.bins) {
      normal += b.normal;
      shear += b.shear;
    }
    const double per_s = r.window_s > 0 ? 1.0 / r.window_s : 0.0;
    toml::table t{{"window_s", r.window_s},
                  {"lifter_periods", r.periods},
                  {"normal_power_w", normal * per_s * mass_scale_},
                  {"shear_power_w", shear * per_s * mass_scale_},
                  {own_power_key(kind_), (normal + shear) * per_s}};
    if (end_wear_) {
      double end_normal = 0.0, end_shear = 0.0;
      for (const EndWallBin& b : end_wear_->result().bins) {
        end_normal += b.normal;
        end_shear += b.shear;
      }
      t.insert("end_wall_normal_power_w", end_normal * per_s);
      t.insert("end_wall_shear_power_w", end_shear * per_s);
    }
    out.insert("wear_map", std::move(t));
  }
  if (profile_ && profile_->samples() > 0) {
    const ChargeShape s = charge_shape(profile_->occupancy(), probe_radius_);
    const MorrellAngles m = morrell_angles(critical_speed_fraction_, filling_);
    out.insert(
        "charge_profile",
        toml::table{
            {"frame", "lab (not turning); angles counter-clockwise from the horizontal to the "
                      "right of the axis, the mill turning counter-clockwise"},
            {"method", "toe and shoulder: ends of the arc through the bottom where the "
                       "time-averaged occupancy on a circle of shell radius minus the largest "
                       "ball diameter is at least half its largest value on that circle"},
            {"samples", static_cast<int64_t>(profile_->samples())},
            {"probe_radius_m", s.probe_radius},
            {"toe_deg", degrees(s.toe)},
            {"shoulder_deg", degrees(s.shoulder)},
            {"morrell_toe_deg", degrees(wrapped(m.toe))},
            {"morrell_shoulder_deg", degrees(wrapped(m.shoulder))},
            {"morrell_reference", "Morrell 1993; Napier-Munn et al. 1996, Mineral comminution "
                                  "circuits, C-model toe and shoulder correlation"},
            {"cog_x_m", s.cog_x},
            {"cog_y_m", s.cog_y},
            {"cog_radius_m", s.cog_radius},
            {"cog_angle_deg", degrees(s.cog_angle)},
        });
  }
  if (vtk_) out.insert("vtk", toml::table{{"frames", vtk_->frames()}, {"series", "vtk/balls.pvd"}});
  return out;
}

} // namespace millsim::observe
