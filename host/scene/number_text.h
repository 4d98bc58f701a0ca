// Numbers as messages and reports print them: the shortest of %g at the digits asked, so a value a
// user typed reads back as typed (0.5, not 0.500000).
#pragma once

#include <string>

#include <glm/vec3.hpp>

namespace radbake::scene {

std::string number_text(double value, int significant_digits = 6);
std::string rgb_text(const glm::dvec3& c);  // "(r, g, b)", 6 significant digits each

}  // namespace radbake::scene
