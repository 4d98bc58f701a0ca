#include "render/view_camera.h"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace radbake::render {

namespace {

constexpr std::array<const char*, 10> kFieldNames = {"eye x",    "eye y", "eye z", "target x", "target y",
                                                     "target z", "up x",  "up y",  "up z",     "fov (degrees)"};

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

}  // namespace

void validate(const ViewCamera& camera) {
  if (!finite(camera.eye) || !finite(camera.target) || !finite(camera.up) || !std::isfinite(camera.vertical_fov_degrees))
    throw std::invalid_argument("camera: every number must be finite");
  if (!(camera.vertical_fov_degrees > 0.0 && camera.vertical_fov_degrees < 180.0))
    throw std::invalid_argument("camera: the vertical field of view must lie strictly between 0 and 180 degrees, not " +
                                std::to_string(camera.vertical_fov_degrees));
  const glm::dvec3 view = camera.target - camera.eye;
  const double view_length = glm::length(view);
  if (!(view_length > 0.0)) throw std::invalid_argument("camera: the eye and the target are the same point");
  const double up_length = glm::length(camera.up);
  if (!(up_length > 0.0)) throw std::invalid_argument("camera: the up vector has length zero");
  if (glm::length(glm::cross(view / view_length, camera.up / up_length)) < 1e-9)
    throw std::invalid_argument("camera: the up vector lies along the view direction, so it cannot say which way is up");
}

ViewCamera parse_camera(std::string_view text) {
  const std::string quoted = "--camera \"" + std::string(text) + "\": ";
  std::array<double, 10> values{};
  std::size_t field = 0;
  std::string_view rest = text;
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view part = trimmed(rest.substr(0, comma));
    if (field >= values.size())
      throw std::invalid_argument(quoted + "more than 10 numbers (expected eye x,y,z, target x,y,z, up x,y,z, fov)");
    const char* first = part.data();
    const char* last = part.data() + part.size();
    const auto [end, error] = std::from_chars(first, last, values[field]);
    if (part.empty() || error != std::errc() || end != last || !std::isfinite(values[field]))
      throw std::invalid_argument(quoted + "field " + std::to_string(field + 1) + " (" + kFieldNames[field] + ") is \"" +
                                  std::string(part) + "\", not a finite number");
    ++field;
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (field != values.size())
    throw std::invalid_argument(quoted +
                                "expected 10 comma-separated numbers (eye x,y,z, target x,y,z, up x,y,z, fov in degrees), got " +
                                std::to_string(field));
  const ViewCamera camera{
      {values[0], values[1], values[2]}, {values[3], values[4], values[5]}, {values[6], values[7], values[8]}, values[9]};
  try {
    validate(camera);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(quoted + e.what());
  }
  return camera;
}

std::string to_string(const ViewCamera& c) {
  std::string text;
  const double values[] = {c.eye.x,    c.eye.y, c.eye.z, c.target.x, c.target.y,
                           c.target.z, c.up.x,  c.up.y,  c.up.z,     c.vertical_fov_degrees};
  for (double v : values) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);  // shortest form that reads back exactly
    if (!text.empty()) text += ',';
    text.append(buffer, result.ptr);
  }
  return text;
}

}  // namespace radbake::render
