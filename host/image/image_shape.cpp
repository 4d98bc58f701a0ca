#include "image/image_shape.h"

#include <stdexcept>
#include <string>

namespace radbake::image {

void require_well_formed(const LinearImage& image, const char* what) {
  if (image.width < 1 || image.height < 1)
    throw std::invalid_argument(std::string(what) + ": empty image (" + std::to_string(image.width) + " × " +
                                std::to_string(image.height) + ")");
  const std::size_t expected = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3;
  if (image.rgb.size() != expected)
    throw std::invalid_argument(std::string(what) + ": a " + std::to_string(image.width) + " × " + std::to_string(image.height) +
                                " image needs " + std::to_string(expected) + " floats, it has " +
                                std::to_string(image.rgb.size()));
}

}  // namespace radbake::image
