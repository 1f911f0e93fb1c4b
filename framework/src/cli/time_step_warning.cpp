#include "cli/time_step_warning.hpp"

#include <fmt/format.h>

namespace millsim::cli {

bool warn_if_coarse_time_step(const SceneSpec& scene, const MillModel& model) {
  const TimeStepAdvice& a = model.time_steps;
  if (!(scene.time_step > a.recommended)) return false;
  fmt::print(stderr,
             "millsim: warning: run.time_step {:.3g} s is stable (critical {:.3g} s) but above "
             "the recommended {:.3g} s: the shortest contact ({:.3g} s) gets only {:.1f} steps; "
             "set run.time_step <= {:.3g} for accurate contacts\n",
             scene.time_step, a.critical, a.recommended, a.shortest_contact_time,
             a.shortest_contact_time / scene.time_step, a.recommended);
  return true;
}

double seconds_per_particle_step(ModelKind kind) {
  return is_3d(kind) ? 7e-8 : 2e-8;
}

bool warn_if_long_run(double particle_steps, double wall_s) {
  if (!(wall_s > 600.0)) return false;
  fmt::print(stderr,
             "millsim: warning: about {:.3g} particle-steps (balls x time steps): roughly {:.3g} "
             "hours of wall time on one core; shorten the run (run.revolutions, run.time_step, "
             "fewer or larger balls) if that is not meant\n",
             particle_steps, wall_s / 3600.0);
  return true;
}

} // namespace millsim::cli
