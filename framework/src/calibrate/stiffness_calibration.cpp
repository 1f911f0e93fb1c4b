#include "calibrate/stiffness_calibration.hpp"

#include "calibrate/reference_impact.hpp"
#include "plugins/contact_model.hpp"

#include <boost/math/tools/roots.hpp>

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace millsim {

ParameterCalibration calibrate_parameter(const PluginHandle& law,
                                         const std::vector<double>& values, size_t index,
                                         const ImpactCase& impact, ImpactTarget kind,
                                         double target, bool cvode) {
  if (!(target > 0.0) || !(values[index] > 0.0))
    throw std::invalid_argument("the target and the parameter's value must be positive");
  ParameterCalibration c{law->params()[index].name, kind, target, values[index], values[index],
                         0.0, std::nullopt, 0};
  const auto e_index = restitution_parameter(*law);
  std::vector<double> trial = values;
  // ln(quantity / target) at parameter value exp(u)
  auto misfit = [&](double u) {
    trial[index] = std::exp(u);
    if (e_index) {
      trial[*e_index] = values[*e_index];
      c.restitution = calibrate_restitution(law, trial, *e_index, impact, cvode);
      c.impacts += c.restitution->impacts;
      trial[*e_index] = c.restitution->input;
    }
    const ContactModel model(law, trial);
    const ImpactResult r =
        cvode ? reference_impact(model, impact) : runge_kutta_impact(model, impact);
    ++c.impacts;
    c.achieved = kind == ImpactTarget::max_overlap ? r.max_overlap : r.contact_time;
    return std::log(c.achieved / target);
  };
  // A trial value whose prepare() refuses it lies outside the law's domain: nullopt, and
  // the message is kept for the report.
  std::string refusal;
  auto trial_misfit = [&](double u) -> std::optional<double> {
    try {
      return misfit(u);
    } catch (const PluginError& e) {
      refusal = e.what();
      return std::nullopt;
    }
  };
  const double u0 = std::log(values[index]);
  const double f0 = misfit(u0);
  // Which way the quantity moves: probe a little above the scene's value (below, when the law
  // refuses that).
  double probe = 0.01;
  auto f_probe = trial_misfit(u0 + probe);
  if (!f_probe) f_probe = trial_misfit(u0 - (probe = -0.01));
  if (!f_probe) throw std::runtime_error(refusal);
  const double rising = (*f_probe > f0) == (probe > 0.0) ? 1.0 : -1.0;
  double step = std::log(4.0) * (f0 > 0.0 ? -rising : rising);
  double a = u0, fa = f0, b = u0, fb = f0;
  const double u_limit = std::log(1e30);
  // Bracket by factors of 4; a refused trial halves the factor, so the bracket ends at the
  // edge of the domain when the root is not inside it.
  while (fa * fb > 0.0 && std::abs(b + step) < u_limit && std::abs(step) > 1e-9) {
    const auto f = trial_misfit(b + step);
    if (!f) {
      step *= 0.5;
      continue;
    }
    a = b;
    fa = fb;
    b += step;
    fb = *f;
  }
  if (fa * fb > 0.0) {
    std::ostringstream why;
    if (std::abs(step) <= 1e-9) {
      why << "no value of '" << c.parameter << "' that the law accepts gives the target "
          << target << ": the valid values end at about " << std::exp(b) << " (which gives "
          << c.achieved << "); beyond it " << refusal;
    } else {
      why << "no value of '" << c.parameter << "' between 1e-30 and 1e30 gives the target "
          << target;
    }
    throw std::runtime_error(why.str());
  }
  if (a > b) {
    std::swap(a, b);
    std::swap(fa, fb);
  }
  std::uintmax_t iterations = 100;
  const auto root = boost::math::tools::toms748_solve(
      misfit, a, b, fa, fb, [](double lo, double hi) { return hi - lo < 1e-10; }, iterations);
  c.value = std::exp(0.5 * (root.first + root.second));
  misfit(std::log(c.value)); // leaves achieved and restitution at the value returned
  return c;
}

} // namespace millsim
