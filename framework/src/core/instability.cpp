#include "core/instability.hpp"

#include <cmath>
#include <sstream>

namespace millsim {

void check_law_output(double output_sum, const ContactModel& law, const char* contact,
                      double time, const char* law_function) {
  if (std::isfinite(output_sum)) return;
  std::ostringstream why;
  why << "the contact law '" << law.plugin().name() << "' (" << law.plugin().path().string()
      << ") returned a non-finite force, torque or work for a " << contact
      << " contact at t = " << time << " s; the law is broken, fix its " << law_function;
  throw InstabilityError(why.str());
}

std::string state_instability(std::initializer_list<const Eigen::ArrayXd*> state,
                              const Eigen::ArrayXd& x, const Eigen::ArrayXd& y,
                              double escape_radius, double max_overlap_ratio, double time) {
  std::ostringstream why;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    for (const Eigen::ArrayXd* values : state) {
      if (!std::isfinite((*values)[i])) {
        why << "ball " << i << " has a non-finite position or velocity at t = " << time << " s";
        return why.str();
      }
    }
    if (std::hypot(x[i], y[i]) > escape_radius) {
      why << "ball " << i << " left the mill at t = " << time << " s (at " << std::hypot(x[i], y[i])
          << " m from the axis)";
      return why.str();
    }
  }
  if (max_overlap_ratio > 0.5) {
    why << "an overlap reached " << max_overlap_ratio << " of a ball radius by t = " << time
        << " s: the contacts are too soft or the time step too large";
    return why.str();
  }
  return {};
}

} // namespace millsim
