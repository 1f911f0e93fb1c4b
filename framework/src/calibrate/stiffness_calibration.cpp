#include "calibrate/stiffness_calibration.hpp"

#include "calibrate/reference_impact.hpp"
#include "plugins/contact_model.hpp"

#include <boost/math/tools/roots.hpp>

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace millsim {

namespace {

// ln(quantity / target) at parameter value exp(u), with the restitution realised at each
// trial; every evaluation leaves its figures in `c`.
struct Misfit {
  const PluginHandle& law;
  const std::vector<double>& values;
  size_t index;
  const ImpactCase& impact;
  bool cvode;
  ParameterCalibration& c;
  std::optional<size_t> e_index; // the flagged restitution
  std::vector<double> trial;     // the values of the last evaluation
  std::string refusal; // why the law refused the last trial it refused

  double operator()(double u) {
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
    c.achieved = c.target_kind == ImpactTarget::max_overlap ? r.max_overlap : r.contact_time;
    return std::log(c.achieved / c.target);
  }

  // A trial value whose prepare() refuses it lies outside the law's domain: nullopt, and the
  // message is kept for the report.
  std::optional<double> trial_at(double u) {
    try {
      return (*this)(u);
    } catch (const PluginError& e) {
      refusal = e.what();
      return std::nullopt;
    }
  }
};

struct Bracket {
  double a, fa, b, fb;
};

// A bracket of the root in u = ln(value), from u0 by factors of 4; a refused trial halves the
// factor, so the bracket ends at the edge of the domain when the root is not inside it.
// Throws std::runtime_error when there is none.
Bracket bracket_root(Misfit& misfit, double u0) {
  const double f0 = misfit(u0);
  // Which way the quantity moves: probe a little above the scene's value (below, when the law
  // refuses that).
  double probe = 0.01;
  auto f_probe = misfit.trial_at(u0 + probe);
  if (!f_probe) f_probe = misfit.trial_at(u0 - (probe = -0.01));
  if (!f_probe) throw std::runtime_error(misfit.refusal);
  const double rising = (*f_probe > f0) == (probe > 0.0) ? 1.0 : -1.0;
  double step = std::log(4.0) * (f0 > 0.0 ? -rising : rising);
  Bracket r{u0, f0, u0, f0};
  const double u_limit = std::log(1e30);
  while (r.fa * r.fb > 0.0 && std::abs(r.b + step) < u_limit && std::abs(step) > 1e-9) {
    const auto f = misfit.trial_at(r.b + step);
    if (!f) {
      step *= 0.5;
      continue;
    }
    r.a = r.b;
    r.fa = r.fb;
    r.b += step;
    r.fb = *f;
  }
  if (r.fa * r.fb > 0.0) {
    const ParameterCalibration& c = misfit.c;
    std::ostringstream why;
    if (std::abs(step) <= 1e-9) {
      why << "no value of '" << c.parameter << "' that the law accepts gives the target "
          << c.target << ": the valid values end at about " << std::exp(r.b) << " (which gives "
          << c.achieved << "); beyond it " << misfit.refusal;
    } else {
      why << "no value of '" << c.parameter << "' between 1e-30 and 1e30 gives the target "
          << c.target;
    }
    throw std::runtime_error(why.str());
  }
  if (r.a > r.b) {
    std::swap(r.a, r.b);
    std::swap(r.fa, r.fb);
  }
  return r;
}

} // namespace

ParameterCalibration calibrate_parameter(const PluginHandle& law,
                                         const std::vector<double>& values, size_t index,
                                         const ImpactCase& impact, ImpactTarget kind,
                                         double target, bool cvode) {
  if (!(target > 0.0) || !(values[index] > 0.0))
    throw std::invalid_argument("the target and the parameter's value must be positive");
  ParameterCalibration c{law->params()[index].name, kind, target, values[index], values[index],
                         0.0, std::nullopt, 0};
  Misfit misfit{law, values, index, impact, cvode, c, restitution_parameter(*law), values, {}};
  const Bracket br = bracket_root(misfit, std::log(values[index]));
  std::uintmax_t iterations = 100;
  const auto root = boost::math::tools::toms748_solve(
      [&](double u) { return misfit(u); }, br.a, br.b, br.fa, br.fb,
      [](double lo, double hi) { return hi - lo < 1e-10; }, iterations);
  c.value = std::exp(0.5 * (root.first + root.second));
  misfit(std::log(c.value)); // leaves achieved and restitution at the value returned
  return c;
}

} // namespace millsim
