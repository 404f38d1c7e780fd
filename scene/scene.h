// A scene as the `spectrast` command and the simulator use it: image, camera, spectral mode,
// lights, materials and world-space meshes, with the storage its spectra point into.
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/mesh.h"
#include "platform/spectral_data.h"
#include "scene/kd_texture.h"
#include "scene/scene_error.h"
#include "spectral/color_space.h"
#include "spectral/frame_plan.h"

namespace spectrast::scene {

enum class CameraType { kPerspective, kScreen };

struct Camera {
  CameraType type = CameraType::kPerspective;
  glm::vec3 eye{0, 0, 4}, target{0, 0, 0}, up{0, 1, 0};
  float fov_y_deg = 40, near_plane = 0.05f, far_plane = 1000;
};

struct Image {
  int32_t width = 320, height = 240;
  int32_t samples = 1;  // 1 or 4
  double exposure = 1;
  const spectral::RgbColorSpace* color_space = &spectral::kSrgb;
  bool adapt = false;  // Bradford from the first light's white to the display white
};

// One object's triangles in world space (screen camera: window pixels, z depth).
// How an object turns in the scene's animation: about `axis` (unit, world) through the centre of
// its bounding sphere, `turns` whole turns over the animation's frames.
struct Spin {
  glm::vec3 axis{0, 1, 0};
  double turns = 0;
};

struct Object {
  geometry::Mesh mesh;
  uint32_t material = 0;
  Spin spin;
};

// The scene's animation ("animation" in the file): `frames` frames, over which the camera makes
// `orbit_turns` turns about the vertical through its target and each object its own spin. What
// the firmware component plays (its pack carries it) and spectrast-sim --firmware shows.
struct Animation {
  uint32_t frames = 1;
  double orbit_turns = 0;
};

struct Scene {
  std::string path;  // the file it came from
  Image image;
  Camera camera;
  spectral::ModeSpec mode{spectral::Mode::kSampled, 16};
  std::vector<spectral::Light> lights;
  std::vector<std::string> material_names;
  std::vector<spectral::Material> materials;
  std::vector<Object> objects;
  Animation animation;
  // What the scene's files hold and its frame does not draw (a glTF file's skins, animations,
  // cameras, unsupported extensions...), one line each, for programs to print.
  std::vector<std::string> notes;

  const spectral::Observer* observer = nullptr;  // the library's, for reference integrals

  // Backing storage of tabulated spectra and lines (stable addresses).
  std::deque<platform::TabulatedSpectrum> tables;
  std::deque<std::vector<spectral::Line>> lines;
  std::deque<KdTexture> textures;  // materials' kd_texture point into these

  uint32_t triangle_count() const;
  spectral::Xyz scene_white() const;  // XYZ of the first light alone (for adaptation)
};

// Parses a scene file; relative paths inside resolve against its folder.
std::unique_ptr<Scene> load_scene(const std::string& path, const platform::SpectralLibrary& lib);
std::unique_ptr<Scene> parse_scene(const std::string& text, const std::string& path,
                                   const platform::SpectralLibrary& lib);

}  // namespace spectrast::scene
