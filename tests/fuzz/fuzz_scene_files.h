// The scene fuzz targets' files, held in memory: load_scene(InMemoryScene) runs the loaders
// load_scene(path) runs, without a file per input. An input is split at its first NUL byte: the
// scene file before it, the side file after it (the OBJ's scene.mtl, the glTF's buffer.bin), so
// one input varies both and the seeds name those side files.
#pragma once

#include <cstdint>
#include <string>

#include "scene/load_scene.h"

namespace radbake::fuzz {

// data[0, first NUL) as the file `main`, the rest (empty without a NUL) as the file `side` beside it.
inline scene::InMemoryScene split(const char* main, const char* side, const std::uint8_t* data, std::size_t size) {
  std::size_t cut = 0;
  while (cut < size && data[cut] != 0) ++cut;
  const std::size_t rest = cut < size ? cut + 1 : size;
  const char* bytes = reinterpret_cast<const char*>(data);
  return {main, std::string(bytes, cut), {{side, std::string(bytes + rest, size - rest)}}};
}

}  // namespace radbake::fuzz
