#include "calibrate/restitution_calibration.hpp"

#include "calibrate/reference_impact.hpp"
#include "plugins/contact_model.hpp"

#include <boost/math/tools/roots.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace millsim {

std::optional<size_t> restitution_parameter(const Plugin& law) {
  if (law.kind() != MILLSIM_KIND_CONTACT_LAW || law.manifest().abi_minor < 1) return std::nullopt;
  const auto params = law.params();
  for (size_t i = 0; i < params.size(); ++i)
    if (params[i].flags & MILLSIM_PARAM_RESTITUTION) return i;
  return std::nullopt;
}

RestitutionCalibration calibrate_restitution(const PluginHandle& law,
                                             const std::vector<double>& values, size_t index,
                                             const ImpactCase& impact, bool cvode) {
  const millsim_param_spec& spec = law->params()[index];
  RestitutionCalibration c{spec.name, values[index], values[index], 0.0, 0, {}};
  std::vector<double> trial = values;
  const double target = c.target;
  double best_error = HUGE_VAL;
  // Every evaluation; the best input seen so far is kept in c.
  auto realised = [&](double input) {
    trial[index] = input;
    const ContactModel model(law, trial);
    const ImpactResult r =
        cvode ? reference_impact(model, impact) : runge_kutta_impact(model, impact);
    ++c.impacts;
    c.integrator = r.integrator;
    if (std::abs(r.restitution - target) < best_error) {
      best_error = std::abs(r.restitution - target);
      c.input = input;
      c.realised = r.restitution;
    }
    return r.restitution;
  };
  const double at_target = realised(target);
  if (best_error < restitution_tolerance) return c;

  // The realised restitution rises with the input (less damping). Bracket the root between
  // the target and a point moved towards the bound, halving the distance left each time. A
  // trial that the law's prepare() refuses lies outside its domain: it becomes the edge to
  // halve towards, from the last accepted trial, so the bracket ends at the domain's edge.
  const bool lower = at_target > target;
  double edge = lower ? spec.min_value : spec.max_value;
  double anchor = target; // the last accepted trial the halving starts from
  double a = target, fa = at_target - target;
  double b = target, fb = fa;
  std::string refusal;
  for (int k = 1, halvings = 1; k <= 120 && halvings <= 60 && fa * fb > 0.0; ++k, ++halvings) {
    const double trial_input = edge + (anchor - edge) * std::ldexp(1.0, -halvings);
    try {
      const double f = realised(trial_input) - target;
      a = b;
      fa = fb;
      b = trial_input;
      fb = f;
    } catch (const PluginError& e) {
      refusal = e.what();
      edge = trial_input;
      anchor = b;
      halvings = 0;
    }
  }
  if (fa * fb > 0.0) {
    std::ostringstream why;
    why << "no value of '" << spec.name << "' ";
    if (refusal.empty())
      why << "within its bounds";
    else
      why << "that the law accepts (its valid values end at about " << b << "; beyond it "
          << refusal << ")";
    why << " realises the restitution " << target << " (the nearest reachable is "
        << fb + target << ")";
    throw std::runtime_error(why.str());
  }
  if (a > b) {
    std::swap(a, b);
    std::swap(fa, fb);
  }
  // Stop when the bracket is narrow enough that either end realises the target.
  auto narrow = [](double lo, double hi) { return hi - lo < 1e-10; };
  std::uintmax_t iterations = 100;
  boost::math::tools::toms748_solve([&](double x) { return realised(x) - target; }, a, b, fa, fb,
                                    narrow, iterations);
  if (!(best_error < restitution_tolerance)) {
    std::ostringstream why;
    why << "could not realise the restitution " << target << " with '" << spec.name
        << "': the best input " << c.input << " gives " << c.realised;
    throw std::runtime_error(why.str());
  }
  return c;
}

} // namespace millsim
