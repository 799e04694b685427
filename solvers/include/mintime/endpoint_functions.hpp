#pragma once
// Functions of a trajectory's endpoints e = (x(0), x(tf), p, tf), 2n + np + 1 values (p the
// static parameters, none unless the model has them; tf last, as in the NLP's variables): endpoint
// constraints ψ_lo ≤ ψ(e) ≤ ψ_hi (periodicity, a target set such as a circle, a final-energy
// condition) and a Mayer cost Φ(e), with exact derivatives, as a transcription needs them.

namespace mintime {

/// ψ(e) and Φ(e) with first and second derivatives. Matrices are row-major; `weighted_hessian`
/// fills the lower triangle packed row by row, as PointFunctions does.
class EndpointFunctions {
 public:
  virtual ~EndpointFunctions() = default;
  /// n and np (e has 2n + np + 1 components), the number of endpoint constraints, and whether
  /// there is a Φ.
  [[nodiscard]] virtual int state_count() const = 0;
  [[nodiscard]] virtual int parameter_count() const { return 0; }
  [[nodiscard]] virtual int constraint_count() const = 0;
  [[nodiscard]] virtual bool has_mayer_cost() const = 0;
  /// ψ(e) (constraint_count values) and Φ(e) (0 without a Mayer cost).
  virtual void values(const double* e, double* psi, double* phi) const = 0;
  /// Values and first derivatives: jpsi (constraint_count × ne), gphi (ne), ne = 2n + np + 1.
  virtual void first_derivatives(const double* e, double* psi, double* jpsi, double* phi, double* gphi) const = 0;
  /// Lower triangle of Σ wpsi_i ∇²ψ_i + wphi ∇²Φ at e (ne(ne + 1)/2 values).
  virtual void weighted_hessian(const double* e, const double* wpsi, double wphi, double* hessian) const = 0;
};

}  // namespace mintime
