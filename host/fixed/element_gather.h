// The final gather of a two-level solve in the target's integers (firmware/solver/gather.h), as
// the host prepares it and, in-process, runs it: the element rows F_es over the solved patches in
// block floating point (one shift per row), each element's reflectance and emission in the scene's
// fixed point (the patch solve's radiosity scale), and the gather itself run by the firmware's code
// (the twin of a target's GATHER) or in double precision (the reference the tests compare with).
#pragma once

#include <cstdint>
#include <vector>

#include "fixed/quantise.h"

namespace radbake {

struct QuantisedRows {
  std::uint32_t element_count = 0;
  std::uint16_t patch_count = 0;  // solved patches: the columns of every row
  std::uint8_t channel_count = 0;
  std::vector<std::uint16_t> mantissa;     // row-major [element · patch_count + patch]
  std::vector<std::uint8_t> shift;         // [element]
  std::vector<std::uint16_t> reflectance;  // [element · channels + channel], Q0.16
  std::vector<std::uint32_t> emission;     // [element · channels + channel], LSB
  double max_row_sum = 0;                  // of the rows before quantising (rows above 1 are scaled to 1)
  std::uint32_t rows_scaled = 0;           // rows whose sum was above 1
  double zero_fraction = 0;                // of the quantised entries
  const std::uint16_t* row(std::uint32_t e) const { return mantissa.data() + static_cast<std::size_t>(e) * patch_count; }
};

struct RowsToQuantise {
  std::uint32_t element_count = 0;
  std::uint16_t patch_count = 0;
  int channel_count = 1;
  const std::vector<double>& rows;         // row-major F_es, element_count × patch_count
  const std::vector<double>& reflectance;  // [element · channels + channel], [0, 1)
  const std::vector<double>& emission;     // [element · channels + channel], scene units
  double radiosity_scale = 0;              // LSB per scene unit: the patch solve's
  int bits = 16;                           // 1..16
};

// Throws std::invalid_argument for sizes that do not match, a bad scale or bits, or negative factors.
QuantisedRows quantise_rows(const RowsToQuantise& input);

struct GatherResult {
  std::vector<std::uint32_t> radiosity_lsb;  // [element · channels + channel]
  std::uint32_t saturations = 0;
};

// The firmware's gather (gather_begin/add/finish) over every row, from the solved patches'
// radiosities in LSB ([patch · channels + channel]). Throws std::runtime_error naming the
// firmware's reason if it refuses a row.
GatherResult gather_fixed(const QuantisedRows& rows, const std::vector<std::uint32_t>& patch_radiosity_lsb);

// The bytes of every row as GATHER sends them dense (its per-row header and u16 mantissas).
std::size_t gather_row_bytes(const QuantisedRows& rows);

// The same sum in double precision from the same integers, unrounded (LSB).
std::vector<double> gather_double(const QuantisedRows& rows, const std::vector<std::uint32_t>& patch_radiosity_lsb);

}  // namespace radbake
