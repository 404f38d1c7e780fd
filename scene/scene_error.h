// The one exception the scene and board readers throw: its message names the file and the place
// (line:column or JSON path) and what was expected.
#pragma once

#include <stdexcept>

namespace spectrast::scene {

struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace spectrast::scene
