#include "mintime/transcription.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "mintime/error.hpp"

namespace mintime {

Transcription::Transcription(Problem problem, MeshOptions mesh)
    : problem_(std::move(problem)), mesh_(std::move(mesh)) {
  validate(problem_);
  if (mesh_.intervals < 1 || mesh_.intervals > 1000000)
    throw InvalidInput("intervals", std::to_string(mesh_.intervals), "must be between 1 and 1000000");
  const auto count = static_cast<std::size_t>(mesh_.intervals);
  if (mesh_.fractions.empty()) {
    fractions_.assign(count, 1.0 / mesh_.intervals);
  } else {
    if (mesh_.fractions.size() != count)
      throw InvalidInput("fractions.size()", std::to_string(mesh_.fractions.size()),
                         "must equal intervals = " + std::to_string(count));
    for (std::size_t k = 0; k < count; ++k)
      require_positive("fractions[" + std::to_string(k) + "]", mesh_.fractions[k]);
    const double sum = std::accumulate(mesh_.fractions.begin(), mesh_.fractions.end(), 0.0);
    if (std::abs(sum - 1.0) > 1e-9)
      throw InvalidInput("fractions", "sum " + format_value(sum), "must sum to 1");
    fractions_ = mesh_.fractions;
    for (double& f : fractions_) f /= sum;
  }
  n_ = problem_.state_count();
  m_ = problem_.control_count();
  nc_ = problem_.path_count();
  nz_ = n_ + m_;
  np_ = problem_.parameter_count();
  timed_ = problem_.time_dependent();
  ny_ = problem_.functions->input_count();
  ne_ = 2 * n_ + np_ + 1;
  nk_ = problem_.endpoint_count();
  build_points();
  build_blocks();
  build_sparsity();
}

double Transcription::defect_scale(int interval) const {
  return 1.0 / fractions_[static_cast<std::size_t>(interval)];
}

double Transcription::row_scale(const DefectBlock& block) const { return defect_scale(block.interval); }

bool Transcription::is_node(int p) const {
  return mesh_.method == CollocationMethod::Trapezoidal || p % 2 == 0;
}

int Transcription::constraint_count() const { return endpoint_row() + nk_; }

int Transcription::endpoint_row() const { return static_cast<int>(blocks_.size()) * n_ + point_count() * nc_; }

int Transcription::endpoint_variable(int a) const {
  if (a < n_) return state_index(0, a);
  if (a < 2 * n_) return state_index(point_count() - 1, a - n_);
  if (a < 2 * n_ + np_) return parameter_index(a - 2 * n_);
  return final_time_index();
}

const double* Transcription::input(const double* z, int p, std::vector<double>& buffer) const {
  if (ny_ == nz_) return z + p * nz_;
  buffer.resize(static_cast<std::size_t>(ny_));
  std::copy(z + p * nz_, z + (p + 1) * nz_, buffer.begin());
  std::copy(z + parameter_index(0), z + parameter_index(0) + np_, buffer.begin() + nz_);
  if (timed_) buffer.back() = point_fraction(p) * z[final_time_index()];
  return buffer.data();
}

std::vector<double> Transcription::point_input(const double* z, int p) const {
  std::vector<double> buffer;
  const double* y = input(z, p, buffer);
  return {y, y + ny_};
}

std::vector<double> Transcription::endpoint_values(const double* z) const {
  std::vector<double> e(static_cast<std::size_t>(ne_));
  for (int a = 0; a < ne_; ++a) e[static_cast<std::size_t>(a)] = z[endpoint_variable(a)];
  return e;
}

int Transcription::defect_row(int interval) const {
  return mesh_.method == CollocationMethod::Trapezoidal ? interval * n_ : 2 * interval * n_;
}

void Transcription::build_points() {
  const bool hs = mesh_.method == CollocationMethod::HermiteSimpson;
  double t = 0.0;
  point_fraction_.clear();
  point_fraction_.push_back(0.0);
  for (const double tau : fractions_) {
    if (hs) point_fraction_.push_back(t + 0.5 * tau);
    t += tau;
    point_fraction_.push_back(t);
  }
  point_fraction_.back() = 1.0;
  quadrature_.assign(point_fraction_.size(), 0.0);
  for (std::size_t k = 0; k < fractions_.size(); ++k) {
    const double tau = fractions_[k];
    if (hs) {
      quadrature_[2 * k] += tau / 6.0;
      quadrature_[2 * k + 1] += 4.0 * tau / 6.0;
      quadrature_[2 * k + 2] += tau / 6.0;
    } else {
      quadrature_[k] += 0.5 * tau;
      quadrature_[k + 1] += 0.5 * tau;
    }
  }
}

void Transcription::build_blocks() {
  blocks_.clear();
  for (int k = 0; k < mesh_.intervals; ++k) {
    if (mesh_.method == CollocationMethod::Trapezoidal) {
      blocks_.push_back({k, k * n_, {{k + 1, 1.0}, {k, -1.0}}, {{k, 0.5}, {k + 1, 0.5}}, {k, k + 1}});
    } else {
      const int a = 2 * k, mid = 2 * k + 1, b = 2 * k + 2;
      blocks_.push_back({k, a * n_, {{b, 1.0}, {a, -1.0}},
                         {{a, 1.0 / 6.0}, {mid, 4.0 / 6.0}, {b, 1.0 / 6.0}}, {a, mid, b}});
      blocks_.push_back({k, mid * n_, {{mid, 1.0}, {a, -0.5}, {b, -0.5}},
                         {{a, 0.125}, {b, -0.125}}, {a, mid, b}});
    }
  }
}

void Transcription::build_sparsity() {
  jac_rows_.clear();
  jac_cols_.clear();
  const int tf = final_time_index();
  const auto add = [&](int row, int col) {
    jac_rows_.push_back(row);
    jac_cols_.push_back(col);
  };
  // Each row's entries: its points' (x, u), then the parameters, then tf.
  for (const DefectBlock& block : blocks_) {
    for (int i = 0; i < n_; ++i) {
      for (const int p : block.points)
        for (int j = 0; j < nz_; ++j) add(block.row + i, p * nz_ + j);
      for (int k = 0; k < np_; ++k) add(block.row + i, parameter_index(k));
      add(block.row + i, tf);
    }
  }
  const int path_row = static_cast<int>(blocks_.size()) * n_;
  for (int p = 0; p < point_count(); ++p)
    for (int i = 0; i < nc_; ++i) {
      for (int j = 0; j < nz_; ++j) add(path_row + p * nc_ + i, p * nz_ + j);
      for (int k = 0; k < np_; ++k) add(path_row + p * nc_ + i, parameter_index(k));
      if (timed_) add(path_row + p * nc_ + i, tf);
    }
  for (int i = 0; i < nk_; ++i)
    for (int a = 0; a < ne_; ++a) add(endpoint_row() + i, endpoint_variable(a));
  hess_rows_.clear();
  hess_cols_.clear();
  const auto entry = [&](int row, int col) {
    hess_rows_.push_back(row);
    hess_cols_.push_back(col);
  };
  // Per point, in hessian_values' order: (x, u)'s lower triangle, tf × (x, u); with parameters,
  // p_k × (x, u) and p_k × p_l (l ≤ k), then tf × p; with t, tf × tf. Ipopt sums the entries of
  // different points that fall on the same (row, column).
  for (int p = 0; p < point_count(); ++p) {
    for (int r = 0; r < nz_; ++r)
      for (int c = 0; c <= r; ++c) entry(p * nz_ + r, p * nz_ + c);
    for (int j = 0; j < nz_; ++j) entry(tf, p * nz_ + j);
    for (int k = 0; k < np_; ++k) {
      for (int j = 0; j < nz_; ++j) entry(parameter_index(k), p * nz_ + j);
      for (int l = 0; l <= k; ++l) entry(parameter_index(k), parameter_index(l));
    }
    for (int k = 0; k < np_; ++k) entry(tf, parameter_index(k));
    if (timed_) entry(tf, tf);
  }
  // The endpoint functions' lower triangle in e, row by row; endpoint_variable increases with a,
  // so each (a, b ≤ a) is a lower-triangle entry of z. Ipopt sums the entries it repeats.
  if (problem_.endpoints)
    for (int a = 0; a < ne_; ++a)
      for (int b = 0; b <= a; ++b) {
        hess_rows_.push_back(endpoint_variable(a));
        hess_cols_.push_back(endpoint_variable(b));
      }
}

void Transcription::variable_bounds(double* lower, double* upper) const {
  const ProblemBounds& b = problem_.bounds;
  const int last = point_count() - 1;
  for (int p = 0; p <= last; ++p) {
    for (int i = 0; i < n_; ++i) {
      double lo = b.states[static_cast<std::size_t>(i)].lower;
      double hi = b.states[static_cast<std::size_t>(i)].upper;
      const auto narrow = [&](const BoundaryCondition& c) {
        lo = std::max(lo, c.lower);
        hi = std::min(hi, c.upper);
      };
      if (p == 0) narrow(b.initial[static_cast<std::size_t>(i)]);
      if (p == last) narrow(b.final[static_cast<std::size_t>(i)]);
      lower[state_index(p, i)] = lo;
      upper[state_index(p, i)] = hi;
    }
    for (int j = 0; j < m_; ++j) {
      lower[control_index(p, j)] = b.controls[static_cast<std::size_t>(j)].lower;
      upper[control_index(p, j)] = b.controls[static_cast<std::size_t>(j)].upper;
    }
  }
  for (int k = 0; k < np_; ++k) {
    lower[parameter_index(k)] = b.parameters[static_cast<std::size_t>(k)].lower;
    upper[parameter_index(k)] = b.parameters[static_cast<std::size_t>(k)].upper;
  }
  lower[final_time_index()] = b.final_time_min;
  upper[final_time_index()] = b.final_time_max;
}

void Transcription::constraint_bounds(double* lower, double* upper) const {
  const int defects = static_cast<int>(blocks_.size()) * n_;
  std::fill(lower, lower + defects, 0.0);
  std::fill(upper, upper + defects, 0.0);
  for (int p = 0; p < point_count(); ++p)
    for (int i = 0; i < nc_; ++i) {
      lower[defects + p * nc_ + i] = problem_.bounds.path[static_cast<std::size_t>(i)].lower;
      upper[defects + p * nc_ + i] = problem_.bounds.path[static_cast<std::size_t>(i)].upper;
    }
  for (int i = 0; i < nk_; ++i) {
    lower[endpoint_row() + i] = problem_.bounds.endpoint[static_cast<std::size_t>(i)].lower;
    upper[endpoint_row() + i] = problem_.bounds.endpoint[static_cast<std::size_t>(i)].upper;
  }
}

void Transcription::jacobian_structure(int* rows, int* cols) const {
  std::copy(jac_rows_.begin(), jac_rows_.end(), rows);
  std::copy(jac_cols_.begin(), jac_cols_.end(), cols);
}

void Transcription::hessian_structure(int* rows, int* cols) const {
  std::copy(hess_rows_.begin(), hess_rows_.end(), rows);
  std::copy(hess_cols_.begin(), hess_cols_.end(), cols);
}

double Transcription::objective(const double* z) const {
  const double tf = z[final_time_index()];
  const ProblemBounds& b = problem_.bounds;
  double value = b.final_time_weight * tf;
  if (problem_.has_running_cost()) {
    std::vector<double> f(static_cast<std::size_t>(n_)), c(static_cast<std::size_t>(nc_)), y;
    double integral = 0.0;
    for (int p = 0; p < point_count(); ++p) {
      double cost = 0.0;
      problem_.functions->values(input(z, p, y), f.data(), c.data(), &cost);
      integral += quadrature_[static_cast<std::size_t>(p)] * cost;
    }
    value = tf * (b.final_time_weight + b.running_cost_weight * integral);
  }
  if (problem_.has_mayer_cost()) {
    std::vector<double> psi(static_cast<std::size_t>(std::max(1, nk_)));
    double phi = 0.0;
    problem_.endpoints->values(endpoint_values(z).data(), psi.data(), &phi);
    value += phi;
  }
  return value;
}

void Transcription::objective_gradient(const double* z, double* gradient) const {
  std::fill(gradient, gradient + variable_count(), 0.0);
  gradient[final_time_index()] = problem_.bounds.final_time_weight;
  if (problem_.has_mayer_cost()) {
    std::vector<double> psi(static_cast<std::size_t>(std::max(1, nk_))),
        jpsi(static_cast<std::size_t>(std::max(1, nk_ * ne_))), g(static_cast<std::size_t>(ne_));
    double phi = 0.0;
    problem_.endpoints->first_derivatives(endpoint_values(z).data(), psi.data(), jpsi.data(), &phi, g.data());
    for (int a = 0; a < ne_; ++a) gradient[endpoint_variable(a)] += g[static_cast<std::size_t>(a)];
  }
  const double w = problem_.bounds.running_cost_weight;
  if (!problem_.has_running_cost()) return;
  const double tf = z[final_time_index()];
  std::vector<double> f(static_cast<std::size_t>(n_)), jf(static_cast<std::size_t>(n_ * ny_)),
      c(static_cast<std::size_t>(nc_)), jc(static_cast<std::size_t>(nc_ * ny_)), g(static_cast<std::size_t>(ny_)), y;
  for (int p = 0; p < point_count(); ++p) {
    double cost = 0.0;
    problem_.functions->first_derivatives(input(z, p, y), f.data(), jf.data(), c.data(), jc.data(), &cost, g.data());
    const double q = quadrature_[static_cast<std::size_t>(p)];
    gradient[final_time_index()] += w * q * cost;
    for (int j = 0; j < nz_; ++j) gradient[p * nz_ + j] += w * tf * q * g[static_cast<std::size_t>(j)];
    for (int k = 0; k < np_; ++k) gradient[parameter_index(k)] += w * tf * q * g[static_cast<std::size_t>(nz_ + k)];
    // t_p = s_p tf: the cost's rate in t enters the tf derivative.
    if (timed_) gradient[final_time_index()] += w * tf * q * point_fraction(p) * g.back();
  }
}

void Transcription::constraints(const double* z, double* values) const {
  const double tf = z[final_time_index()];
  const auto points = static_cast<std::size_t>(point_count());
  std::vector<double> f(points * static_cast<std::size_t>(n_));
  std::vector<double> c(std::max<std::size_t>(1, points * static_cast<std::size_t>(nc_))), y;
  for (int p = 0; p < point_count(); ++p) {
    double cost = 0.0;
    problem_.functions->values(input(z, p, y), f.data() + p * n_, c.data() + p * nc_, &cost);
  }
  for (const DefectBlock& block : blocks_) {
    const double tau = fractions_[static_cast<std::size_t>(block.interval)];
    const double rs = row_scale(block);
    for (int i = 0; i < n_; ++i) {
      double value = 0.0;
      for (const Term& t : block.linear) value += t.coefficient * z[state_index(t.point, i)];
      for (const Term& t : block.dynamics) value -= tf * tau * t.coefficient * f[static_cast<std::size_t>(t.point * n_ + i)];
      values[block.row + i] = rs * value;
    }
  }
  const int defects = static_cast<int>(blocks_.size()) * n_;
  std::copy(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(points * static_cast<std::size_t>(nc_)),
            values + defects);
  if (nk_ > 0) {
    double phi = 0.0;
    problem_.endpoints->values(endpoint_values(z).data(), values + endpoint_row(), &phi);
  }
}

void Transcription::jacobian_values(const double* z, double* values) const {
  const double tf = z[final_time_index()];
  const auto points = static_cast<std::size_t>(point_count());
  const auto n = static_cast<std::size_t>(n_), nz = static_cast<std::size_t>(nz_), ny = static_cast<std::size_t>(ny_),
             nc = static_cast<std::size_t>(nc_);
  std::vector<double> f(points * n), jf(points * n * ny), c(std::max<std::size_t>(1, points * nc)),
      jc(std::max<std::size_t>(1, points * nc * ny)), g(ny), y;
  for (std::size_t p = 0; p < points; ++p) {
    double cost = 0.0;
    problem_.functions->first_derivatives(input(z, static_cast<int>(p), y), f.data() + p * n, jf.data() + p * n * ny,
                                          c.data() + p * nc, jc.data() + p * nc * ny, &cost, g.data());
  }
  const std::size_t t_column = ny - 1;  // ∂/∂t, when the functions take t
  std::size_t k = 0;
  for (const DefectBlock& block : blocks_) {
    const double tau = fractions_[static_cast<std::size_t>(block.interval)];
    const double rs = row_scale(block);
    for (std::size_t i = 0; i < n; ++i) {
      for (const int point : block.points) {
        const auto p = static_cast<std::size_t>(point);
        double linear = 0.0, beta = 0.0;
        for (const Term& t : block.linear)
          if (t.point == point) linear += t.coefficient;
        for (const Term& t : block.dynamics)
          if (t.point == point) beta += t.coefficient;
        for (std::size_t j = 0; j < nz; ++j)
          values[k++] = rs * ((j == i ? linear : 0.0) - tf * tau * beta * jf[(p * n + i) * ny + j]);
      }
      for (std::size_t l = 0; l < static_cast<std::size_t>(np_); ++l) {
        double d_p = 0.0;
        for (const Term& t : block.dynamics)
          d_p -= tf * tau * t.coefficient * jf[(static_cast<std::size_t>(t.point) * n + i) * ny + nz + l];
        values[k++] = rs * d_p;
      }
      double d_tf = 0.0;
      for (const Term& t : block.dynamics) {
        const auto q = static_cast<std::size_t>(t.point);
        d_tf -= tau * t.coefficient * f[q * n + i];
        // Through t_q = s_q tf as well.
        if (timed_) d_tf -= tf * tau * t.coefficient * point_fraction(t.point) * jf[(q * n + i) * ny + t_column];
      }
      values[k++] = rs * d_tf;
    }
  }
  for (std::size_t p = 0; p < points; ++p)
    for (std::size_t i = 0; i < nc; ++i) {
      const double* row = jc.data() + (p * nc + i) * ny;
      for (std::size_t j = 0; j < nz + static_cast<std::size_t>(np_); ++j) values[k++] = row[j];
      if (timed_) values[k++] = point_fraction(static_cast<int>(p)) * row[t_column];
    }
  if (nk_ > 0) {
    std::vector<double> psi(static_cast<std::size_t>(nk_)), ge(static_cast<std::size_t>(ne_));
    double phi = 0.0;
    problem_.endpoints->first_derivatives(endpoint_values(z).data(), psi.data(), values + k, &phi, ge.data());
  }
}

void Transcription::hessian_values(const double* z, double objective_factor,
                                   const double* multipliers, double* values) const {
  const double tf = z[final_time_index()];
  const auto points = static_cast<std::size_t>(point_count());
  const auto n = static_cast<std::size_t>(n_), nz = static_cast<std::size_t>(nz_), ny = static_cast<std::size_t>(ny_),
             nc = static_cast<std::size_t>(nc_), np = static_cast<std::size_t>(np_);
  // Per point: weights on f (from the defects) and the tf cross term Σ −τβ μᵀ∂f/∂z.
  std::vector<double> wf(points * n, 0.0);
  std::vector<double> mu_f(points * n, 0.0);  // Σ −τβ μ, so that cross = J_fᵀ mu_f
  for (const DefectBlock& block : blocks_) {
    const double tau = fractions_[static_cast<std::size_t>(block.interval)];
    const double rs = row_scale(block);
    for (const Term& t : block.dynamics)
      for (std::size_t i = 0; i < n; ++i) {
        const double mu = rs * multipliers[static_cast<std::size_t>(block.row) + i];
        mu_f[static_cast<std::size_t>(t.point) * n + i] -= tau * t.coefficient * mu;
      }
  }
  for (std::size_t i = 0; i < wf.size(); ++i) wf[i] = tf * mu_f[i];
  const bool cost = problem_.has_running_cost();
  const double w = problem_.bounds.running_cost_weight;
  const std::size_t defects = blocks_.size() * n;
  std::vector<double> jf(n * ny), g(ny), h(ny * (ny + 1) / 2), y;
  // The point's Lagrangian is tf·A(z_p) + B(z_p), A = mu_fᵀf + σ w q L and B = μ_cᵀc, with
  // z_p = (x, u, p, s tf): its derivative in tf at fixed z_p is A, and t adds s ∂/∂t.
  const auto packed = [&](std::size_t r, std::size_t c) { return h[r * (r + 1) / 2 + c]; };  // c ≤ r
  std::size_t k = 0;
  for (std::size_t p = 0; p < points; ++p) {
    const double q = quadrature_[p];
    const double s = point_fraction(static_cast<int>(p));
    const double wcost = cost ? objective_factor * w * tf * q : 0.0;
    problem_.functions->weighted_hessian(input(z, static_cast<int>(p), y), wf.data() + p * n,
                                         nc > 0 ? multipliers + defects + p * nc : nullptr, wcost, h.data(), jf.data(),
                                         g.data());
    std::copy(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(nz * (nz + 1) / 2), values + k);
    k += nz * (nz + 1) / 2;
    const auto a_gradient = [&](std::size_t j) {  // ∂A/∂z_j
      double cross = 0.0;
      for (std::size_t i = 0; i < n; ++i) cross += jf[i * ny + j] * mu_f[p * n + i];
      if (cost) cross += objective_factor * w * q * g[j];
      return cross;
    };
    const std::size_t t = ny - 1;
    for (std::size_t j = 0; j < nz; ++j) values[k++] = timed_ ? a_gradient(j) + s * packed(t, j) : a_gradient(j);
    for (std::size_t l = 0; l < np; ++l) {
      for (std::size_t j = 0; j < nz; ++j) values[k++] = packed(nz + l, j);
      for (std::size_t r = 0; r <= l; ++r) values[k++] = packed(nz + l, nz + r);
    }
    for (std::size_t l = 0; l < np; ++l)
      values[k++] = timed_ ? a_gradient(nz + l) + s * packed(t, nz + l) : a_gradient(nz + l);
    if (timed_) values[k++] = 2.0 * s * a_gradient(t) + s * s * packed(t, t);
  }
  if (problem_.endpoints)
    problem_.endpoints->weighted_hessian(endpoint_values(z).data(), nk_ > 0 ? multipliers + endpoint_row() : nullptr,
                                         problem_.has_mayer_cost() ? objective_factor : 0.0, values + k);
}

std::vector<double> Transcription::default_guess(double final_time) const {
  require_positive("final_time", final_time);
  const ProblemBounds& b = problem_.bounds;
  if (problem_.guess) return guess_from(problem_.guess(final_time));
  std::vector<double> z(static_cast<std::size_t>(variable_count()));
  std::vector<double> lower(z.size()), upper(z.size());
  variable_bounds(lower.data(), upper.data());
  const auto end_value = [&](const BoundaryCondition& c, const Bound& s) {
    if (c.is_fixed()) return c.lower;
    if (std::isfinite(c.lower) || std::isfinite(c.upper)) return bound_middle(Bound{c.lower, c.upper});
    return bound_middle(s);
  };
  for (int p = 0; p < point_count(); ++p) {
    const double s = point_fraction(p);
    for (int i = 0; i < n_; ++i) {
      const auto u = static_cast<std::size_t>(i);
      const double x0 = end_value(b.initial[u], b.states[u]);
      const double x1 = end_value(b.final[u], b.states[u]);
      z[static_cast<std::size_t>(state_index(p, i))] = x0 + s * (x1 - x0);
    }
    for (int j = 0; j < m_; ++j) {
      const Bound& c = b.controls[static_cast<std::size_t>(j)];
      z[static_cast<std::size_t>(control_index(p, j))] = bound_middle(c);
    }
  }
  for (int k = 0; k < np_; ++k) z[static_cast<std::size_t>(parameter_index(k))] = parameter_guess(problem_, k);
  z.back() = final_time;
  roll_out_free_states(z);
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = std::clamp(z[i], lower[i], upper[i]);
  return z;
}

void Transcription::roll_out_free_states(std::vector<double>& z) const {
  const ProblemBounds& b = problem_.bounds;
  std::vector<int> free;  // final condition free and unbounded: nothing but the dynamics to go by
  for (int i = 0; i < n_; ++i) {
    const BoundaryCondition& c = b.final[static_cast<std::size_t>(i)];
    if (!std::isfinite(c.lower) && !std::isfinite(c.upper)) free.push_back(i);
  }
  if (free.empty()) return;
  // Classical Runge–Kutta, 4 steps between consecutive points, under the guess's controls (held
  // at each step's start point's); x(0) as the guess has it.
  const double tf = z.back();
  std::vector<double> point = point_input(z.data(), 0), f(static_cast<std::size_t>(n_)),
                      c(static_cast<std::size_t>(std::max(1, nc_)));
  Eigen::VectorXd x(n_), k1(n_), k2(n_), k3(n_), k4(n_);
  for (int i = 0; i < n_; ++i) x(i) = z[static_cast<std::size_t>(state_index(0, i))];
  const auto rate = [&](const Eigen::VectorXd& state, int p, double t, Eigen::VectorXd& out) {
    for (int i = 0; i < n_; ++i) point[static_cast<std::size_t>(i)] = state(i);
    for (int j = 0; j < m_; ++j)
      point[static_cast<std::size_t>(n_ + j)] = z[static_cast<std::size_t>(control_index(p, j))];
    if (timed_) point.back() = t;  // the parameters stay where point_input put them
    double cost = 0.0;
    problem_.functions->values(point.data(), f.data(), c.data(), &cost);
    for (int i = 0; i < n_; ++i) out(i) = f[static_cast<std::size_t>(i)];
  };
  constexpr int steps = 4;
  for (int p = 0; p + 1 < point_count(); ++p) {
    const double h = (point_fraction(p + 1) - point_fraction(p)) * tf / steps;
    for (int k = 0; k < steps; ++k) {
      const double t = point_fraction(p) * tf + k * h;
      rate(x, p, t, k1);
      rate(x + 0.5 * h * k1, p, t + 0.5 * h, k2);
      rate(x + 0.5 * h * k2, p, t + 0.5 * h, k3);
      rate(x + h * k3, p, t + h, k4);
      x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    if (!x.allFinite()) return;  // the dynamics ran away: the points from here keep their values
    for (const int i : free) z[static_cast<std::size_t>(state_index(p + 1, i))] = x(i);
  }
}

std::vector<double> Transcription::guess_from(const TrajectoryGuess& g) const {
  const auto rows = g.times.size();
  if (rows < 2) throw InvalidInput("guess.times.size()", std::to_string(rows), "must be at least 2");
  if (g.states.rows() != rows || g.states.cols() != n_)
    throw InvalidInput("guess.states", std::to_string(g.states.rows()) + "x" + std::to_string(g.states.cols()),
                       "must be times.size() x " + std::to_string(n_));
  if (g.controls.rows() != rows || g.controls.cols() != m_)
    throw InvalidInput("guess.controls", std::to_string(g.controls.rows()) + "x" + std::to_string(g.controls.cols()),
                       "must be times.size() x " + std::to_string(m_));
  require_positive("guess.final_time", g.final_time);
  for (Eigen::Index r = 1; r < rows; ++r)
    if (!(g.times(r) > g.times(r - 1)))
      throw InvalidInput("guess.times[" + std::to_string(r) + "]", format_value(g.times(r)), "must increase");
  if (!g.states.allFinite()) throw InvalidInput("guess.states", "non-finite", "must be finite");
  if (!g.controls.allFinite()) throw InvalidInput("guess.controls", "non-finite", "must be finite");
  if (g.parameters.size() != 0 && g.parameters.size() != np_)
    throw InvalidInput("guess.parameters.size()", std::to_string(g.parameters.size()),
                       "must be 0 (InitialGuess::parameters) or the problem's " + std::to_string(np_));
  if (!g.parameters.allFinite()) throw InvalidInput("guess.parameters", "non-finite", "must be finite");
  std::vector<double> z(static_cast<std::size_t>(variable_count()));
  std::vector<double> lower(z.size()), upper(z.size());
  variable_bounds(lower.data(), upper.data());
  for (int p = 0; p < point_count(); ++p) {
    const double t = std::clamp(point_fraction(p) * g.final_time, g.times(0), g.times(rows - 1));
    Eigen::Index r = 0;
    while (r + 2 < rows && g.times(r + 1) < t) ++r;
    const double a = (t - g.times(r)) / (g.times(r + 1) - g.times(r));
    for (int i = 0; i < n_; ++i)
      z[static_cast<std::size_t>(state_index(p, i))] = (1 - a) * g.states(r, i) + a * g.states(r + 1, i);
    for (int j = 0; j < m_; ++j)
      z[static_cast<std::size_t>(control_index(p, j))] = (1 - a) * g.controls(r, j) + a * g.controls(r + 1, j);
  }
  for (int k = 0; k < np_; ++k)
    z[static_cast<std::size_t>(parameter_index(k))] =
        g.parameters.size() != 0 ? g.parameters(k) : parameter_guess(problem_, k);
  z.back() = g.final_time;
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = std::clamp(z[i], lower[i], upper[i]);
  return z;
}

double Transcription::max_violation(const double* z) const {
  const auto vars = static_cast<std::size_t>(variable_count());
  const auto rows = static_cast<std::size_t>(constraint_count());
  std::vector<double> lo(std::max(vars, rows)), hi(lo.size()), g(rows);
  double worst = 0.0;
  variable_bounds(lo.data(), hi.data());
  for (std::size_t i = 0; i < vars; ++i) worst = std::max({worst, lo[i] - z[i], z[i] - hi[i]});
  constraints(z, g.data());
  for (const DefectBlock& block : blocks_)  // report defects in state units, unscaled
    for (int i = 0; i < n_; ++i) g[static_cast<std::size_t>(block.row + i)] /= row_scale(block);
  constraint_bounds(lo.data(), hi.data());
  for (std::size_t i = 0; i < rows; ++i) worst = std::max({worst, lo[i] - g[i], g[i] - hi[i]});
  return worst;
}

}  // namespace mintime
