// Gauss–Seidel: like Jacobi, but row i of the sweep already uses the rows before it from this
// sweep (and its own old value for F_ii, which a sphere patch has). One sweep = n row operations.
#include <cstddef>
#include <vector>

#include "reference/reference_methods.h"

namespace radbake::reference {
namespace {

class GaussSeidelIteration final : public Iteration {
 public:
  static constexpr std::string_view kName = "gauss-seidel";

  GaussSeidelIteration(const RadiosityProblem& problem, double emission_norm)
      : problem_(problem),
        emission_norm_(emission_norm),
        radiosity_(problem.emission),
        row_(static_cast<std::size_t>(problem.channel_count)),
        residual_(reference::relative_residual(problem, radiosity_, emission_norm)) {}

  std::int64_t row_ops_per_step() const override { return problem_.patch_count; }
  double relative_residual() const override { return residual_; }
  std::span<const double> radiosity() const override { return radiosity_; }

  void step() override {
    const auto channels = static_cast<std::size_t>(problem_.channel_count);
    for (int i = 0; i < problem_.patch_count; ++i) {
      // Gathered into a scratch row first: writing into B while summing would let B_i's new
      // value leak into its own F_ii term.
      gather_row(problem_, i, radiosity_, row_);
      for (std::size_t c = 0; c < channels; ++c) radiosity_[static_cast<std::size_t>(i) * channels + c] = row_[c];
    }
    // Unlike Jacobi, no product of the sweep is the residual of its result: one more product.
    residual_ = reference::relative_residual(problem_, radiosity_, emission_norm_);
  }

 private:
  const RadiosityProblem& problem_;
  double emission_norm_;
  std::vector<double> radiosity_;  // B, updated in place, starting at E
  std::vector<double> row_;        // one patch's gathered channels
  double residual_;
};

}  // namespace

std::unique_ptr<ReferenceSolver> make_gauss_seidel() { return std::make_unique<IterativeSolver<GaussSeidelIteration>>(); }

}  // namespace radbake::reference
