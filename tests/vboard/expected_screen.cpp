// Writes the screen the virtual board should show: the firmware component's frame of the linked
// pack (boards/firmware/sequence.h: its first frame, which the board holds with --still), drawn
// here at the board
// profile's size into the guest framebuffer's layout, at the top left of an otherwise black
// canvas, as 8-bit RGB in a binary PPM (what QEMU's screendump writes).
//   vboard_expected_screen OUT.ppm XRES YRES BPP R_OFF R_LEN G_OFF G_LEN B_OFF B_LEN
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "boards/board_profile.h"
#include "boards/runtime_display.h"
#include "platform/pixel_format.h"

extern const uint8_t kSequencePack[];
extern const uint32_t kSequencePack_bytes;

int main(int argc, char** argv) {
  using namespace spectrast;
  if (argc != 11) {
    std::fprintf(stderr, "usage: %s OUT.ppm XRES YRES BPP R_OFF R_LEN G_OFF G_LEN B_OFF B_LEN\n",
                 argv[0]);
    return 2;
  }
  int v[9];
  for (int i = 0; i < 9; ++i) v[i] = std::atoi(argv[2 + i]);
  const platform::PixelLayout l{uint8_t(v[2]),
                                {uint8_t(v[3]), uint8_t(v[4])},
                                {uint8_t(v[5]), uint8_t(v[6])},
                                {uint8_t(v[7]), uint8_t(v[8])}};
  if (const char* why = platform::layout_problem(l)) {
    std::fprintf(stderr, "%s: %s\n", argv[0], why);
    return 2;
  }
  const boards::BoardProfile board = boards::load_board(SPECTRAST_VBOARD_PROFILE);
  std::vector<uint64_t> storage;
  runtime::AssetPack pack;
  platform::DisplayGeometry g;
  g.width = board.display.width;
  g.height = board.display.height;
  g.stride = g.width * l.bytes_per_pixel();
  g.layout = l;
  boards::RuntimeDisplay display;
  std::string e = boards::open_pack(
      "the linked pack", {kSequencePack, kSequencePack + kSequencePack_bytes}, &storage, &pack);
  if (e.empty()) e = display.init(pack, g);
  if (!e.empty()) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.c_str());
    return 1;
  }
  std::vector<uint8_t> frame(size_t(g.stride) * g.height);
  // Frame 0: the board runs --still.
  if (display.render_animation(0, frame.data(), nullptr).status != runtime::FrameStatus::kOk) {
    std::fprintf(stderr, "%s: the frame did not complete\n", argv[0]);
    return 1;
  }
  const int w = v[0], h = v[1];
  std::vector<uint8_t> rgb(size_t(w) * h * 3, 0);
  for (int y = 0; y < g.height && y < h; ++y) {
    for (int x = 0; x < g.width && x < w; ++x) {
      platform::unpack_pixel_rgb8(l, &frame[size_t(y) * g.stride + size_t(x) * l.bytes_per_pixel()],
                                  &rgb[3 * (size_t(y) * w + x)]);
    }
  }
  std::ofstream out(argv[1], std::ios::binary);
  out << "P6\n" << w << " " << h << "\n255\n";
  out.write(reinterpret_cast<const char*>(rgb.data()), std::streamsize(rgb.size()));
  return out ? 0 : 1;
}
