#include <SDL2/SDL.h>

#include <cstdlib>
#include <vector>

#include "platform/display.h"
#include "platform/pixel_format.h"

namespace spectrast::platform {
namespace {

class SdlDisplay : public Display {
 public:
  SdlDisplay(const DisplayGeometry& g, SDL_Window* w, SDL_Renderer* r, SDL_Texture* t)
      : window_(w), renderer_(r), texture_(t), buffer_(size_t(g.stride) * g.height) {
    geometry_ = g;
  }
  ~SdlDisplay() override {
    SDL_DestroyTexture(texture_);
    SDL_DestroyRenderer(renderer_);
    SDL_DestroyWindow(window_);
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
  }
  uint8_t* pixels() override { return buffer_.data(); }
  std::string present() override {
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      if (e.type == SDL_QUIT) return "window closed";
    }
    SDL_UpdateTexture(texture_, nullptr, buffer_.data(), geometry_.stride);
    SDL_RenderClear(renderer_);
    SDL_RenderCopy(renderer_, texture_, nullptr, nullptr);
    SDL_RenderPresent(renderer_);
    return {};
  }

 private:
  SDL_Window* window_;
  SDL_Renderer* renderer_;
  SDL_Texture* texture_;
  std::vector<uint8_t> buffer_;
};

}  // namespace

std::unique_ptr<Display> open_sdl_display(const DisplayGeometry& g, const std::string& title,
                                          std::string* error) {
  // Only a real desktop counts: without X11 or Wayland SDL may still start an offscreen or
  // console driver, which shows nothing to anyone.
  if (std::getenv("DISPLAY") == nullptr && std::getenv("WAYLAND_DISPLAY") == nullptr) {
    *error = "no display (neither DISPLAY nor WAYLAND_DISPLAY is set)";
    return nullptr;
  }
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
    *error = std::string("no video device (") + SDL_GetError() + ")";
    return nullptr;
  }
  auto mask = [](Bitfield b) { return ((1u << b.length) - 1) << b.offset; };
  const uint32_t format = SDL_MasksToPixelFormatEnum(g.layout.bits_per_pixel, mask(g.layout.red),
                                                     mask(g.layout.green), mask(g.layout.blue), 0);
  if (format == SDL_PIXELFORMAT_UNKNOWN) {
    *error = "SDL has no texture format for " + describe(g.layout);
    return nullptr;
  }
  SDL_Window* w = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED,
                                   g.width * 2, g.height * 2, SDL_WINDOW_RESIZABLE);
  SDL_Renderer* r = w ? SDL_CreateRenderer(w, -1, 0) : nullptr;
  SDL_Texture* t =
      r ? SDL_CreateTexture(r, format, SDL_TEXTUREACCESS_STREAMING, g.width, g.height) : nullptr;
  if (t == nullptr) {
    *error = std::string("SDL: ") + SDL_GetError();
    if (r) SDL_DestroyRenderer(r);
    if (w) SDL_DestroyWindow(w);
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
    return nullptr;
  }
  return std::make_unique<SdlDisplay>(g, w, r, t);
}

}  // namespace spectrast::platform
