// When a run cannot go on: the error both engines throw, and the checks of their state and
// of their contact laws' outputs that lead to it.
#pragma once

#include "plugins/contact_model.hpp"

#include <Eigen/Core>

#include <initializer_list>
#include <stdexcept>
#include <string>

namespace millsim {

// The state blew up or a plugin produced non-finite numbers: the run cannot go on.
class InstabilityError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Throws InstabilityError when a batch's outputs summed to a non-finite number, naming the
// law, its file, the contact ("ball-ball", "3D ball-liner"), the time [s] and the law's
// function to fix ("force()", "force_3d()").
void check_law_output(double output_sum, const ContactModel& law, const char* contact,
                      double time, const char* law_function);

// Empty while the state is sane; otherwise what went wrong: the first ball with a non-finite
// value in one of `state` (its position and velocity arrays) or farther than
// `escape_radius` [m] from the axis (x, y), or an overlap of more than half a radius.
std::string state_instability(std::initializer_list<const Eigen::ArrayXd*> state,
                              const Eigen::ArrayXd& x, const Eigen::ArrayXd& y,
                              double escape_radius, double max_overlap_ratio, double time);

} // namespace millsim
