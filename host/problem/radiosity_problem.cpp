#include "problem/radiosity_problem.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace radbake {
namespace {

[[noreturn]] void refuse(const std::string& what) { throw std::invalid_argument("radiosity problem: " + what); }

}  // namespace

void RadiosityProblem::validate() const {
  if (patch_count <= 0) refuse("no patches");
  if (channel_count < 1 || channel_count > 3) refuse("channel count " + std::to_string(channel_count) + " is not 1..3");
  const auto n = static_cast<std::size_t>(patch_count);
  const auto values = n * static_cast<std::size_t>(channel_count);
  if (form_factors.size() != n * n) refuse("form-factor matrix is not " + std::to_string(n) + "×" + std::to_string(n));
  if (area.size() != n) refuse("area has " + std::to_string(area.size()) + " entries for " + std::to_string(n) + " patches");
  if (reflectance.size() != values || emission.size() != values) refuse("reflectance or emission has the wrong size");
  for (std::size_t i = 0; i < n; ++i)
    if (!(area[i] > 0) || !std::isfinite(area[i])) refuse("patch " + std::to_string(i) + " has area " + std::to_string(area[i]));
  for (std::size_t k = 0; k < values; ++k) {
    const auto where = "patch " + std::to_string(k / channel_count) + " channel " + std::to_string(k % channel_count);
    if (!(reflectance[k] >= 0.0 && reflectance[k] < 1.0))
      refuse(where + " has reflectance " + std::to_string(reflectance[k]) + ": it must be in [0, 1)");
    if (!(emission[k] >= 0.0) || !std::isfinite(emission[k])) refuse(where + " has emission " + std::to_string(emission[k]));
  }
  for (std::size_t k = 0; k < n * n; ++k)
    if (!(form_factors[k] >= 0.0 && form_factors[k] <= 1.0))
      refuse("F(" + std::to_string(k / n) + "," + std::to_string(k % n) + ") = " + std::to_string(form_factors[k]) +
             " is not in [0, 1]");
}

}  // namespace radbake
