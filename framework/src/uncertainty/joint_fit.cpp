#include "uncertainty/joint_fit.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace millsim {
namespace {

// 1, z_i, z_i z_j (i <= j) at a point of the unit box.
Eigen::VectorXd quadratic_terms(const Eigen::VectorXd& z) {
  const auto k = z.size();
  Eigen::VectorXd t(1 + k + k * (k + 1) / 2);
  Eigen::Index n = 0;
  t(n++) = 1.0;
  for (Eigen::Index i = 0; i < k; ++i) t(n++) = z(i);
  for (Eigen::Index i = 0; i < k; ++i)
    for (Eigen::Index j = i; j < k; ++j) t(n++) = z(i) * z(j);
  return t;
}

struct Surface {
  Eigen::VectorXd coefficients;
  double residual_sd;
};

Surface fit_surface(const std::vector<Eigen::VectorXd>& points, const MillEvidence& mill) {
  const auto n = static_cast<Eigen::Index>(points.size());
  const auto terms = quadratic_terms(points.front()).size();
  Eigen::MatrixXd a(n, terms);
  Eigen::VectorXd b(n), w(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    w(j) = 1.0 / std::max(mill.power_sd[j], 1e-12 * std::abs(mill.power[j]) + 1e-300);
    a.row(j) = w(j) * quadratic_terms(points[j]).transpose();
    b(j) = w(j) * mill.power[j];
  }
  Surface s{a.colPivHouseholderQr().solve(b), 0.0};
  double rss = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double r = quadratic_terms(points[j]).dot(s.coefficients) - mill.power[j];
    rss += r * r;
  }
  s.residual_sd = std::sqrt(rss / static_cast<double>(n - terms));
  return s;
}

struct PosteriorMoments {
  Eigen::VectorXd mean, best;
  Eigen::MatrixXd cov;
};

// Mean, covariance and mode of the posterior restricted to the box [lo, hi] of the unit box,
// from its values at the centres of per_axis^k cells.
PosteriorMoments posterior_on_grid(const std::vector<Surface>& surfaces,
                                   const std::vector<MillEvidence>& mills,
                                   const std::vector<bool>& fitted,
                                   const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                                   int per_axis) {
  const auto k = lo.size();
  const auto cells = static_cast<Eigen::Index>(std::pow(per_axis, k));
  std::vector<double> log_p(cells);
  std::vector<Eigen::VectorXd> grid(cells, Eigen::VectorXd(k));
  double best = -std::numeric_limits<double>::infinity();
  Eigen::Index best_cell = 0;
  for (Eigen::Index c = 0; c < cells; ++c) {
    Eigen::Index rest = c;
    for (Eigen::Index i = 0; i < k; ++i) {
      const double u = (static_cast<double>(rest % per_axis) + 0.5) / per_axis;
      grid[c](i) = lo(i) + (hi(i) - lo(i)) * u;
      rest /= per_axis;
    }
    const Eigen::VectorXd t = quadratic_terms(grid[c]);
    double sum = 0.0;
    for (size_t m = 0; m < mills.size(); ++m) {
      if (!fitted[m]) continue;
      const double variance = mills[m].measured_sd * mills[m].measured_sd +
                              surfaces[m].residual_sd * surfaces[m].residual_sd;
      const double r = t.dot(surfaces[m].coefficients) - mills[m].measured;
      sum += -0.5 * r * r / std::max(variance, 1e-300);
    }
    log_p[c] = sum;
    if (sum > best) {
      best = sum;
      best_cell = c;
    }
  }
  double total = 0.0;
  PosteriorMoments out{Eigen::VectorXd::Zero(k), grid[best_cell], Eigen::MatrixXd::Zero(k, k)};
  for (Eigen::Index c = 0; c < cells; ++c) {
    log_p[c] = std::exp(log_p[c] - best); // now the weight, relative to the mode's
    total += log_p[c];
    out.mean += log_p[c] * grid[c];
  }
  out.mean /= total;
  for (Eigen::Index c = 0; c < cells; ++c) {
    const Eigen::VectorXd d = grid[c] - out.mean;
    out.cov += log_p[c] * d * d.transpose();
  }
  out.cov /= total;
  return out;
}

} // namespace

JointFit fit_jointly(const std::vector<FitParameter>& parameters,
                     const std::vector<std::vector<double>>& design,
                     const std::vector<MillEvidence>& mills, const std::vector<bool>& fitted_mills) {
  const auto k = static_cast<Eigen::Index>(parameters.size());
  if (k < 1 || k > 3) throw std::invalid_argument("a joint fit takes one to three parameters");
  const auto terms = 1 + k + k * (k + 1) / 2;
  if (static_cast<Eigen::Index>(design.size()) < terms + 2)
    throw std::invalid_argument("too few design points for a quadratic surface");
  const std::vector<bool> fitted =
      fitted_mills.empty() ? std::vector<bool>(mills.size(), true) : fitted_mills;
  if (fitted.size() != mills.size() || std::find(fitted.begin(), fitted.end(), true) == fitted.end())
    throw std::invalid_argument("a joint fit needs a flag per mill and one fitted mill at least");
  std::vector<Eigen::VectorXd> points;
  for (const auto& p : design) {
    Eigen::VectorXd z(k);
    for (Eigen::Index i = 0; i < k; ++i)
      z(i) = (p[i] - parameters[i].lo) / (parameters[i].hi - parameters[i].lo);
    points.push_back(z);
  }
  std::vector<Surface> surfaces;
  for (const MillEvidence& m : mills) surfaces.push_back(fit_surface(points, m));

  // The posterior on a grid over the unit box, then on grids zoomed onto where its mass is
  // until a cell is small against the posterior's spread along every axis.
  const double per_axis = k == 1 ? 401 : k == 2 ? 101 : 31;
  Eigen::VectorXd lo = Eigen::VectorXd::Zero(k), hi = Eigen::VectorXd::Ones(k);
  PosteriorMoments moments;
  for (int zoom = 0; zoom < 6; ++zoom) {
    moments = posterior_on_grid(surfaces, mills, fitted, lo, hi, static_cast<int>(per_axis));
    bool resolved = true;
    for (Eigen::Index i = 0; i < k; ++i) {
      const double cell = (hi(i) - lo(i)) / per_axis;
      const double sd = std::sqrt(moments.cov(i, i));
      resolved = resolved && cell < sd / 4;
      const double reach = 8 * std::max(sd, cell);
      lo(i) = std::max(0.0, moments.mean(i) - reach);
      hi(i) = std::min(1.0, moments.mean(i) + reach);
    }
    if (resolved) break;
  }
  const Eigen::VectorXd& mean = moments.mean;
  const Eigen::MatrixXd& cov = moments.cov;

  JointFit fit;
  for (Eigen::Index i = 0; i < k; ++i) {
    const double width = parameters[i].hi - parameters[i].lo;
    fit.mean.push_back(parameters[i].lo + width * mean(i));
    fit.sd.push_back(width * std::sqrt(cov(i, i)));
    fit.map.push_back(parameters[i].lo + width * moments.best(i));
    fit.correlation.emplace_back();
    for (Eigen::Index j = 0; j < k; ++j)
      fit.correlation.back().push_back(cov(i, j) / std::sqrt(cov(i, i) * cov(j, j)));
  }
  const Eigen::VectorXd t = quadratic_terms(mean);
  for (size_t m = 0; m < mills.size(); ++m) {
    fit.residual.push_back(t.dot(surfaces[m].coefficients) - mills[m].measured);
    fit.surface_sd.push_back(surfaces[m].residual_sd);
    const Eigen::VectorXd& c = surfaces[m].coefficients;
    fit.surface.emplace_back(c.data(), c.data() + c.size());
  }
  // A uniform prior on [0, 1] has variance 1/12 along every unit direction.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> principal(cov);
  for (Eigen::Index i = 0; i < k; ++i) {
    const double ratio = std::sqrt(std::max(0.0, principal.eigenvalues()(i)) * 12.0);
    if (ratio > identified_spread) {
      const Eigen::VectorXd v = principal.eigenvectors().col(i);
      fit.unidentified.push_back({std::vector<double>(v.data(), v.data() + k), ratio});
    }
  }
  return fit;
}

double surface_kw(const std::vector<FitParameter>& parameters,
                  const std::vector<double>& coefficients, const std::vector<double>& at) {
  const auto k = static_cast<Eigen::Index>(parameters.size());
  Eigen::VectorXd z(k);
  for (Eigen::Index i = 0; i < k; ++i)
    z(i) = (at[i] - parameters[i].lo) / (parameters[i].hi - parameters[i].lo);
  const Eigen::VectorXd t = quadratic_terms(z);
  return t.dot(Eigen::Map<const Eigen::VectorXd>(coefficients.data(), t.size()));
}

} // namespace millsim
