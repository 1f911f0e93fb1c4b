// Parameters fitted jointly to the power measured on several mills: a posterior over the
// parameters' box from DEM runs on a design of parameter values.
//
// Per mill, the runs are fitted by a quadratic response surface in the parameters (weighted
// least squares, weights 1 / (run's standard error)^2); its residual variance, which holds the
// run noise and the surface's misfit, adds to the measurement's variance. The posterior is
// then evaluated on a grid over the box with a uniform prior:
//   log p(theta) = -1/2 sum_m (f_m(theta) - y_m)^2 / (sigma_m^2 + s_m^2) + const.
// A grid (not an optimiser) because with few measurements the posterior is a ridge or has
// several modes, and what the user must see is exactly that: the posterior's spread along each
// principal direction is compared with the prior's, and a direction whose spread stays above
// half the prior's is reported as not identified by the measurements.
#pragma once

#include <string>
#include <vector>

namespace millsim {

struct FitParameter {
  std::string key;
  double lo = 0.0, hi = 1.0;
};

struct MillEvidence {
  std::string name;
  double measured = 0.0, measured_sd = 0.0;   // [kW]
  std::vector<double> power, power_sd;        // [kW] per design point
};

struct UnidentifiedDirection {
  std::vector<double> direction; // unit vector in the box scaled to [0, 1] per parameter
  double spread_ratio = 0.0;     // posterior sd / prior sd along it
};

struct JointFit {
  std::vector<double> mean, sd, map;           // per parameter, in its unit
  std::vector<std::vector<double>> correlation;
  std::vector<double> residual;                // per mill: surface at the mean - measured [kW]
  std::vector<double> surface_sd;              // per mill: residual sd of its surface [kW]
  std::vector<std::vector<double>> surface;    // per mill: its quadratic's coefficients (surface_kw)
  std::vector<UnidentifiedDirection> unidentified;
};

inline constexpr double identified_spread = 0.5; // posterior / prior sd above this: not identified

// design[j][i]: parameter i of design point j (in its unit). Needs at least as many points
// as a quadratic in the parameters has terms plus two, and at most three parameters.
// fitted[m] false leaves mill m out of the posterior while its residual at the fit is still
// reported (a check of how a value fitted on the others carries to it); empty: all fitted.
JointFit fit_jointly(const std::vector<FitParameter>& parameters,
                     const std::vector<std::vector<double>>& design,
                     const std::vector<MillEvidence>& mills, const std::vector<bool>& fitted = {});

// A mill's response surface (JointFit::surface) at the parameter values `at` (in their units).
double surface_kw(const std::vector<FitParameter>& parameters,
                  const std::vector<double>& coefficients, const std::vector<double>& at);

} // namespace millsim
