// Reading a report part back from its JSON: read_keys(j, "a", r.a, "b", r.b, ...) takes each key's
// value into its field, so a part's from_json names its keys once, in one statement, beside the
// to_json that writes them. Throws nlohmann::json::exception naming a key that is missing
// (out_of_range) or of the wrong type (type_error).
#pragma once

#include <utility>

#include <nlohmann/json.hpp>

namespace radbake::bake {

inline void read_keys(const nlohmann::json&) {}

template <class T, class... Rest>
void read_keys(const nlohmann::json& j, const char* key, T& field, Rest&&... rest) {
  j.at(key).get_to(field);
  read_keys(j, std::forward<Rest>(rest)...);
}

}  // namespace radbake::bake
