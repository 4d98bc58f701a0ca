// FNV-1a, 64 bits: a stable hash of bytes for cache and stage keys (the same on every build and run,
// unlike std::hash). Not for anything adversarial.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace radbake {

struct Fnv1a {
  std::uint64_t h = 14695981039346656037ull;
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ p[k]) * 1099511628211ull;
  }
  template <typename T>
  void value(const T& v) {
    bytes(&v, sizeof v);
  }
  void text(std::string_view s) {
    value(static_cast<std::uint64_t>(s.size()));
    bytes(s.data(), s.size());
  }
};

}  // namespace radbake
