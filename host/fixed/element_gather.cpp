#include "fixed/element_gather.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/gather.h"

namespace radbake {

QuantisedRows quantise_rows(const RowsToQuantise& in) {
  const std::size_t ne = in.element_count, np = in.patch_count;
  const std::size_t c = static_cast<std::size_t>(in.channel_count);
  if (in.channel_count < 1 || in.channel_count > fw::kMaxChannels)
    throw std::invalid_argument("element rows: channel count " + std::to_string(in.channel_count));
  if (in.rows.size() != ne * np || in.reflectance.size() != ne * c || in.emission.size() != ne * c)
    throw std::invalid_argument("element rows: sizes do not match " + std::to_string(ne) + " elements of " + std::to_string(np) +
                                " patches");
  if (!(in.radiosity_scale > 0) || in.bits < 1 || in.bits > 16)
    throw std::invalid_argument("element rows: bad radiosity scale or bits");
  QuantisedRows q;
  q.element_count = in.element_count;
  q.patch_count = in.patch_count;
  q.channel_count = static_cast<std::uint8_t>(in.channel_count);
  q.mantissa.assign(ne * np, 0);
  q.shift.assign(ne, 0);
  std::uint64_t zeros = 0;
  for (std::size_t e = 0; e < ne; ++e) {
    const double* row = in.rows.data() + e * np;
    double sum = 0, largest = 0;
    for (std::size_t s = 0; s < np; ++s) {
      if (!(row[s] >= 0))
        throw std::invalid_argument("element rows: factor " + std::to_string(row[s]) + " of element " + std::to_string(e));
      sum += row[s];
      largest = std::max(largest, row[s]);
    }
    q.max_row_sum = std::max(q.max_row_sum, sum);
    // A row above 1 would gather more than leaves the patches (as the patch solve's rows, brought to 1).
    const double gain = sum > 1.0 ? 1.0 / sum : 1.0;
    if (sum > 1.0) ++q.rows_scaled;
    const std::uint8_t shift = column_shift(largest * gain, in.bits);
    q.shift[e] = shift;
    const double one = std::ldexp(1.0, shift), top = std::ldexp(1.0, in.bits) - 1.0;
    for (std::size_t s = 0; s < np; ++s) {
      const double m = std::min({std::nearbyint(row[s] * gain * one), one, top});
      q.mantissa[e * np + s] = static_cast<std::uint16_t>(m);
      if (m == 0) ++zeros;
    }
  }
  q.zero_fraction = ne * np != 0 ? static_cast<double>(zeros) / static_cast<double>(ne * np) : 0.0;
  q.reflectance.resize(ne * c);
  q.emission.resize(ne * c);
  for (std::size_t k = 0; k < ne * c; ++k) {
    q.reflectance[k] = quantise_reflectance(in.reflectance[k]);
    const double lsb = std::nearbyint(in.emission[k] * in.radiosity_scale);
    if (!(lsb >= 0) || lsb > kRadiosityCeiling)
      throw std::invalid_argument("element rows: emission of element " + std::to_string(k / c) + " out of range");
    q.emission[k] = static_cast<std::uint32_t>(lsb);
  }
  return q;
}

GatherResult gather_fixed(const QuantisedRows& rows, const std::vector<std::uint32_t>& patch_radiosity_lsb) {
  if (patch_radiosity_lsb.size() != static_cast<std::size_t>(rows.patch_count) * rows.channel_count)
    throw std::invalid_argument("gather: " + std::to_string(patch_radiosity_lsb.size()) + " patch radiosities for " +
                                std::to_string(rows.patch_count) + " patches");
  const fw::GatherSource source{patch_radiosity_lsb.data(), rows.patch_count, rows.channel_count};
  GatherResult r;
  r.radiosity_lsb.resize(static_cast<std::size_t>(rows.element_count) * rows.channel_count);
  for (std::uint32_t e = 0; e < rows.element_count; ++e) {
    fw::GatherAccumulator acc{};
    fw::gather_begin(acc, rows.shift[e]);
    const std::size_t at = static_cast<std::size_t>(e) * rows.channel_count;
    fw::GatherError error = fw::gather_add(acc, source, 0, rows.row(e), rows.patch_count);
    if (error == fw::GatherError::none)
      error = fw::gather_finish(acc, source, rows.reflectance.data() + at, rows.emission.data() + at, r.radiosity_lsb.data() + at,
                                &r.saturations);
    if (error != fw::GatherError::none)
      throw std::runtime_error("gather of element " + std::to_string(e) + ": " + fw::gather_error_name(error));
  }
  return r;
}

std::size_t gather_row_bytes(const QuantisedRows& rows) {
  const std::size_t per_row = 1 + 6 * std::size_t{rows.channel_count} + 2 * std::size_t{rows.patch_count};
  return per_row * rows.element_count;
}

std::vector<double> gather_double(const QuantisedRows& rows, const std::vector<std::uint32_t>& patch_radiosity_lsb) {
  const std::size_t c = rows.channel_count;
  std::vector<double> b(static_cast<std::size_t>(rows.element_count) * c);
  for (std::uint32_t e = 0; e < rows.element_count; ++e) {
    const double unit = std::ldexp(1.0, -rows.shift[e]);
    for (std::size_t ch = 0; ch < c; ++ch) {
      double sum = 0;
      for (std::uint16_t s = 0; s < rows.patch_count; ++s) sum += rows.row(e)[s] * unit * patch_radiosity_lsb[s * c + ch];
      const std::size_t k = e * c + ch;
      b[k] = rows.emission[k] + rows.reflectance[k] / 65536.0 * sum;
    }
  }
  return b;
}

}  // namespace radbake
