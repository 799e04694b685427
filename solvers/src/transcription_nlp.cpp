#include "transcription_nlp.hpp"

namespace mintime::detail {

void fill_trajectory(const Transcription& t, const std::vector<double>& z, const std::vector<double>& lambda,
                     SolveResult& r) {
  const int points = t.point_count();
  const int n = t.problem().state_count(), m = t.problem().control_count();
  r.final_time = z[static_cast<std::size_t>(t.final_time_index())];
  r.parameters.resize(t.problem().parameter_count());
  for (int k = 0; k < r.parameters.size(); ++k) r.parameters(k) = z[static_cast<std::size_t>(t.parameter_index(k))];
  r.times.resize(points);
  r.states.resize(points, n);
  r.controls.resize(points, m);
  r.is_node.resize(static_cast<std::size_t>(points));
  for (int p = 0; p < points; ++p) {
    r.times(p) = t.point_fraction(p) * r.final_time;
    r.is_node[static_cast<std::size_t>(p)] = t.is_node(p);
    for (int i = 0; i < n; ++i) r.states(p, i) = z[static_cast<std::size_t>(t.state_index(p, i))];
    for (int j = 0; j < m; ++j) r.controls(p, j) = z[static_cast<std::size_t>(t.control_index(p, j))];
  }
  const int nc = t.problem().path_count();
  r.path_values.resize(points, nc);
  std::vector<double> f(static_cast<std::size_t>(n)), c(static_cast<std::size_t>(std::max(1, nc)));
  for (int p = 0; p < points && nc > 0; ++p) {
    double cost = 0.0;
    t.problem().functions->values(t.point_input(z.data(), p).data(), f.data(), c.data(), &cost);
    for (int i = 0; i < nc; ++i) r.path_values(p, i) = c[static_cast<std::size_t>(i)];
  }
  r.endpoint_values.resize(t.problem().endpoint_count());
  if (r.endpoint_values.size() > 0) {
    double phi = 0.0;
    t.problem().endpoints->values(t.endpoint_values(z.data()).data(), r.endpoint_values.data(), &phi);
  }
  r.costate_times.resize(t.intervals());
  r.costates.resize(t.intervals(), n);
  double start = 0.0;
  for (int k = 0; k < t.intervals(); ++k) {
    const double tau = t.fractions()[static_cast<std::size_t>(k)];
    r.costate_times(k) = (start + 0.5 * tau) * r.final_time;
    start += tau;
    for (int i = 0; i < n; ++i)
      r.costates(k, i) =
          lambda.empty() ? 0.0 : -t.defect_scale(k) * lambda[static_cast<std::size_t>(t.defect_row(k) + i)];
  }
}

}  // namespace mintime::detail
