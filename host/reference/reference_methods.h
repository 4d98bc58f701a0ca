// Private to host/reference: what the four methods share, and each method's factory.
//
// Every method derives from MethodSolver, which validates the problem and options and answers
// the zero-emission case once for all. The three iterative methods only describe one step
// (an Iteration); run_iterations owns the stopping rule, the history and the observer calls.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

#include "problem/radiosity_problem.h"
#include "reference/reference_solver.h"

namespace radbake::reference {

// ||v||₂ over every patch and channel.
double norm2(std::span<const double> values);

// ||a − b||₂; a and b have the same size.
double distance2(std::span<const double> a, std::span<const double> b);

// One row of the gathering operator G(x) = E + diag(ρ) F x for every channel of patch i:
// out[c] = E_ic + ρ_ic Σ_j F_ij x_jc. `out` has channel_count entries and must not alias x.
// Jacobi's sweep, Gauss–Seidel's sweep and the residual are all built from this row.
void gather_row(const RadiosityProblem& problem, int patch, std::span<const double> x, std::span<double> out);

// ||E − (I − diag(ρ)F) x||₂ / ||E||₂ over all channels; the residual is G(x) − x.
double relative_residual(const RadiosityProblem& problem, std::span<const double> x, double emission_norm);

// The part of solve() every method shares: check the problem and the options, and answer
// "nothing emits" (B = 0 exactly, whatever the method) without running anything.
class MethodSolver : public ReferenceSolver {
 public:
  explicit MethodSolver(std::string_view method_name) : name_(method_name) {}
  std::string_view name() const final { return name_; }
  ReferenceResult solve(const RadiosityProblem& problem, const ReferenceOptions& options) const final;

 protected:
  // Called with a validated problem whose emission norm ||E||₂ is positive.
  virtual ReferenceResult solve_emitting(const RadiosityProblem& problem, const ReferenceOptions& options,
                                         double emission_norm) const = 0;

 private:
  std::string_view name_;
};

// The state of one iterative method, advanced one step (sweep or shot) at a time.
class Iteration {
 public:
  virtual ~Iteration() = default;
  virtual std::int64_t row_ops_per_step() const = 0;
  // The relative residual of the method's own iterate (see reference_solver.h), kept current.
  virtual double relative_residual() const = 0;
  // The radiosity estimate B handed to the observer and returned.
  virtual std::span<const double> radiosity() const = 0;
  virtual void step() = 0;
};

// Records the residual at 0 row operations, then steps while the residual is above the
// tolerance, is finite (a problem whose rows sum above 1/ρ can diverge; stop rather than spin
// until max_row_ops) and one more step fits in max_row_ops. Samples and observer calls follow
// every step.
ReferenceResult run_iterations(Iteration& iteration, const ReferenceOptions& options);

// An iterative method as a solver: builds IterationT(problem, emission_norm) and runs it.
template <class IterationT>
class IterativeSolver final : public MethodSolver {
 public:
  IterativeSolver() : MethodSolver(IterationT::kName) {}

 protected:
  ReferenceResult solve_emitting(const RadiosityProblem& problem, const ReferenceOptions& options,
                                 double emission_norm) const override {
    IterationT iteration(problem, emission_norm);
    return run_iterations(iteration, options);
  }
};

std::unique_ptr<ReferenceSolver> make_jacobi();
std::unique_ptr<ReferenceSolver> make_gauss_seidel();
std::unique_ptr<ReferenceSolver> make_southwell();
std::unique_ptr<ReferenceSolver> make_direct();

}  // namespace radbake::reference
