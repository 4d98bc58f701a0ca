// The one check every writer makes before touching a library: a non-empty image whose pixel array
// matches its size. (Internal to host/image.)
#pragma once

#include "image/image.h"

namespace radbake::image {

// std::invalid_argument, the message starting with `what` ("PNG", "EXR"), for width or height < 1
// or rgb.size() ≠ width · height · 3.
void require_well_formed(const LinearImage& image, const char* what);

}  // namespace radbake::image
