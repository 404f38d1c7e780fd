// Writes the screen the virtual board should show: the host renderer's frame of the firmware scene
// (fixed point) packed in the guest framebuffer's layout at the top left of an otherwise black
// canvas, as 8-bit RGB in a binary PPM (what QEMU's screendump writes).
//   vboard_expected_screen OUT.ppm XRES YRES BPP R_OFF R_LEN G_OFF G_LEN B_OFF B_LEN
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "platform/pixel_format.h"
#include "tests/support/firmware_reference.h"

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
  const test::PackedFrame f = test::host_firmware_frame(SPECTRAST_FIRMWARE_SCENE, l);
  const int w = v[0], h = v[1];
  std::vector<uint8_t> rgb(size_t(w) * h * 3, 0);
  for (int y = 0; y < f.height && y < h; ++y) {
    for (int x = 0; x < f.width && x < w; ++x) {
      platform::unpack_pixel_rgb8(l,
                                  &f.bytes[size_t(y) * f.stride + size_t(x) * l.bytes_per_pixel()],
                                  &rgb[3 * (size_t(y) * w + x)]);
    }
  }
  std::ofstream out(argv[1], std::ios::binary);
  out << "P6\n" << w << " " << h << "\n255\n";
  out.write(reinterpret_cast<const char*>(rgb.data()), std::streamsize(rgb.size()));
  return out ? 0 : 1;
}
