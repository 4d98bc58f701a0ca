#include "scene/number_text.h"

#include <cstdio>

namespace radbake::scene {

std::string number_text(double value, int significant_digits) {
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", significant_digits, value);
  return text;
}

std::string rgb_text(const glm::dvec3& c) {
  char text[96];  // snprintf rather than concatenation: GCC 12's -Wrestrict misfires on "(" + std::string
  std::snprintf(text, sizeof text, "(%.6g, %.6g, %.6g)", c.x, c.y, c.z);
  return text;
}

}  // namespace radbake::scene
