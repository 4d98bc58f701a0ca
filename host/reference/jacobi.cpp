// Jacobi: B_new = E + diag(ρ) F B_old for every patch, one sweep = n row operations.
//
// The sweep that produces B_new is exactly the product G(B_old) = E + diag(ρ) F B_old that the
// residual of B_old needs (r = G(B) − B), so each iterate's residual comes from the next
// sweep's output: one product per sweep instead of two.
#include <cstddef>
#include <utility>
#include <vector>

#include "reference/reference_methods.h"

namespace radbake::reference {
namespace {

class JacobiIteration final : public Iteration {
 public:
  static constexpr std::string_view kName = "jacobi";

  JacobiIteration(const RadiosityProblem& problem, double emission_norm)
      : problem_(problem), emission_norm_(emission_norm), current_(problem.emission), next_(current_.size()) {
    gather_next();
  }

  std::int64_t row_ops_per_step() const override { return problem_.patch_count; }
  double relative_residual() const override { return residual_; }
  std::span<const double> radiosity() const override { return current_; }

  void step() override {
    std::swap(current_, next_);
    gather_next();
  }

 private:
  // next_ = G(current_), and the residual of current_ with it.
  void gather_next() {
    const auto channels = static_cast<std::size_t>(problem_.channel_count);
    for (int i = 0; i < problem_.patch_count; ++i)
      gather_row(problem_, i, current_, std::span<double>(next_).subspan(static_cast<std::size_t>(i) * channels, channels));
    residual_ = distance2(next_, current_) / emission_norm_;
  }

  const RadiosityProblem& problem_;
  double emission_norm_;
  std::vector<double> current_;  // B_k, starting at E
  std::vector<double> next_;     // B_{k+1} = G(B_k)
  double residual_ = 0.0;        // ||G(B_k) − B_k||₂ / ||E||₂
};

}  // namespace

std::unique_ptr<ReferenceSolver> make_jacobi() { return std::make_unique<IterativeSolver<JacobiIteration>>(); }

}  // namespace radbake::reference
