// The peer renderer: Mesa's llvmpipe through OSMesa (an off-screen GL 3.3 core context), drawing
// the same mesh with a GLSL Blinn-Phong fragment shader whose colours are spectrast's baked
// per-light coefficients in display RGB, so both renderers do equal work for an equal image:
//   rgb = sum_l  (N.L) K_d,l  +  (N.H)^n K_s,l        (spectral/bake.h, constant k_s)
// into a framebuffer object of the target's format, as spectrast's frame is taken:
//   kLinearHalf  RGBA16F, linear (spectrast's frame before the EXR writer packs it)
//   kSrgb8       SRGB8_ALPHA8 with GL_FRAMEBUFFER_SRGB: GL encodes to sRGB as it stores
//                (spectrast's frame encoded for a display, `spectrast render --repeat-srgb8`)
// Drawing into the framebuffer object spares the copy OSMesa makes of its own buffer into the
// caller's memory at every glFinish, which spectrast's frame does not do.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace spectrast::bench {

struct PeerLight {
  glm::vec3 to_light;  // unit vector towards a directional light
  glm::vec3 kd_rgb;    // K_d,l in linear display RGB, exposure applied
  glm::vec3 ks_rgb;    // K_s,l likewise
};

enum class PeerTarget { kLinearHalf, kSrgb8 };

struct PeerFrame {
  int32_t width = 0, height = 0;
  PeerTarget target = PeerTarget::kSrgb8;
  glm::mat4 view_projection{1};
  glm::vec3 eye{0};
  float shininess = 1;
  std::vector<PeerLight> lights;  // 1 to 4
};

// llvmpipe on the calling thread alone (LP_NUM_THREADS=0), or with its own thread count: llvmpipe
// reads it when the first context is made, so call this before constructing a peer.
void use_peer_threads(bool one_thread);

class LlvmpipePeer {
 public:
  // Throws std::runtime_error when OSMesa cannot make a GL 3.3 core context.
  LlvmpipePeer();
  ~LlvmpipePeer();
  LlvmpipePeer(const LlvmpipePeer&) = delete;
  LlvmpipePeer& operator=(const LlvmpipePeer&) = delete;

  // Uploads a mesh (positions and normals per vertex, three indices per triangle), unless the
  // mesh named `key` is already there.
  void set_mesh(const std::string& key, const std::vector<glm::vec3>& positions,
                const std::vector<glm::vec3>& normals, const std::vector<uint32_t>& indices);
  // Sizes the colour and depth buffers and sets the uniforms.
  void set_frame(const PeerFrame& frame);
  // Clears, draws with depth test and back-face culling, and waits for the GPU thread(s).
  void render();
  // The last frame as sRGB8, three bytes per pixel, top row first (spectrast's order): the
  // target's bytes, or the half-float target's values encoded (spectral/srgb8.h).
  std::vector<uint8_t> read_srgb8() const;
  // "llvmpipe (LLVM 15.0.6, 256 bits)" and the like, from GL_RENDERER.
  std::string renderer_name() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace spectrast::bench
