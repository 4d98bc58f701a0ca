// 16 lower-case hex digits: how report.json writes the form-factor key and (its last 8) build ids,
// and the folder state its keys.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace radbake::bake {

inline std::string hex16(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

}  // namespace radbake::bake
