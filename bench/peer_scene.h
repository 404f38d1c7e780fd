// The frames of the llvmpipe comparison (a UV sphere of 2k, 100k and 1M triangles and a torus, at
// 320x240, 1280x720 and 1920x1080, spectrast baked and sampled:16, float and fixed) and the
// measurement of one: both renderers alternate frame by frame, medians are compared, and the two
// images are compared in CIEDE2000 so the comparison is of equal work.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bench/llvmpipe_peer.h"
#include "platform/spectral_data.h"
#include "scene/renderer.h"

namespace spectrast::bench {

struct PeerMesh {
  std::string name;  // "sphere-100k"
  std::string json;  // the scene's "mesh" object
  bool tilted;       // seen from above (the torus), else head-on
};

struct PeerVariant {
  std::string name;  // "baked float"
  spectral::ModeSpec mode;
  scene::Numeric numeric;
};

struct PeerCase {
  PeerMesh mesh;
  int32_t width, height;
  PeerVariant variant;
};

struct PeerResult {
  PeerCase what;
  uint32_t triangles = 0;
  double spectrast_ms = 0, peer_ms = 0;  // medians
  double delta_e_mean = 0, delta_e_max = 0;
};

// A UV sphere of 2 s (s / 2 - 1) triangles, named `name` or else by its triangle count.
PeerMesh sphere_mesh(uint32_t segments, const std::string& name = {});

// "goal": the 100k sphere at 1280x720 in every variant; "quick": the 2k sphere at 320x240;
// "full": every mesh, size and variant. Throws on another name.
std::vector<PeerCase> cases_of(const std::string& set);

// The scene file of a case: scenes/bench/sphere-100k.json with the case's mesh and size (mode
// and numeric come from the variant at render time).
std::string scene_json(const PeerCase& c);

// The case's scene, parsed, and a spectrast renderer for it in the case's variant (`threads`:
// 1, or 0 for every core; srgb8: RenderOptions::srgb8). The renderer reads the scene, so the
// scene is declared first.
struct CaseRenderer {
  std::unique_ptr<scene::Scene> scene;
  std::unique_ptr<scene::Renderer> renderer;
};
CaseRenderer make_renderer(const PeerCase& c, const platform::SpectralLibrary& lib,
                           unsigned threads, bool srgb8 = false);

// The peer's frame of a scene: its camera, and its one material's baked coefficients per light
// in display RGB (what the baked kernel sums; bake.h). Throws for what the peer cannot draw.
PeerFrame peer_frame(const scene::Scene& s, int32_t width, int32_t height, PeerTarget target);

// Draws until the peer's frame time settles (llvmpipe's first frames after a new mesh or size
// run up to twice as slow as its later ones).
void warm_up(LlvmpipePeer& peer);

// How the two renderers' timed frames are ordered in the one process: kAlternate, frame by frame;
// kBlocks, every spectrast frame, then every peer frame (each renderer then runs back to back, as
// in its own process, and no frame finds its caches filled by the other renderer's).
enum class Order { kAlternate, kBlocks };

// Renders the case with spectrast (`threads`: 1, or 0 for every core) and with the peer: a
// warm-up (the peer's until its frame time settles), then `rounds` frames of each, ordered so.
// With the kSrgb8 target spectrast renders 8-bit sRGB (RenderOptions::srgb8), as the peer's
// target encodes.
PeerResult measure(const PeerCase& c, const platform::SpectralLibrary& lib, LlvmpipePeer& peer,
                   unsigned threads, int rounds, PeerTarget target, Order order);

// Where the goals stand, from the rows of the 100k sphere at 1280x720.
void print_goals(const std::vector<PeerResult>& results);

double median(std::vector<double> v);

}  // namespace spectrast::bench
