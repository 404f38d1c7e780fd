// The fbdev display against a fake driver (layouts, panning, the vsync timeout, errors), and the
// bitfield packer against pixels computed by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <vector>

#include "platform/fbdev_display.h"
#include "platform/pixel_format.h"

namespace spectrast::platform {
namespace {

// --- the packer, by hand ------------------------------------------------------------------

uint32_t pack(const PixelLayout& l, uint16_t r, uint16_t g, uint16_t b, int x = 0, int y = 0) {
  const uint16_t code[3] = {r, g, b};
  return pack_pixel(l, code, x, y);
}

TEST(PixelLayout, FullChannelsLandInTheirBitfields) {
  struct Case {
    PixelLayout layout;
    uint32_t red, green, blue, white;
  };
  const PixelLayout argb1555{16, {10, 5}, {5, 5}, {0, 5}};
  const PixelLayout rgbx8888{32, {24, 8}, {16, 8}, {8, 8}};
  const PixelLayout xrgb2101010{32, {20, 10}, {10, 10}, {0, 10}};
  const PixelLayout bgr888{24, {16, 8}, {8, 8}, {0, 8}};
  const Case cases[] = {
      {kLayoutRgb565, 0xF800, 0x07E0, 0x001F, 0xFFFF},
      {kLayoutBgr565, 0x001F, 0x07E0, 0xF800, 0xFFFF},
      {argb1555, 0x7C00, 0x03E0, 0x001F, 0x7FFF},
      {kLayoutRgb888, 0x0000FF, 0x00FF00, 0xFF0000, 0xFFFFFF},
      {bgr888, 0xFF0000, 0x00FF00, 0x0000FF, 0xFFFFFF},
      {kLayoutXrgb8888, 0x00FF0000, 0x0000FF00, 0x000000FF, 0x00FFFFFF},
      {kLayoutXbgr8888, 0x000000FF, 0x0000FF00, 0x00FF0000, 0x00FFFFFF},
      {rgbx8888, 0xFF000000, 0x00FF0000, 0x0000FF00, 0xFFFFFF00},
      {xrgb2101010, 0x3FF00000, 0x000FFC00, 0x000003FF, 0x3FFFFFFF},
  };
  for (const Case& c : cases) {
    ASSERT_EQ(layout_problem(c.layout), nullptr) << describe(c.layout);
    EXPECT_EQ(pack(c.layout, 65535, 0, 0), c.red) << describe(c.layout);
    EXPECT_EQ(pack(c.layout, 0, 65535, 0), c.green) << describe(c.layout);
    EXPECT_EQ(pack(c.layout, 0, 0, 65535), c.blue) << describe(c.layout);
    EXPECT_EQ(pack(c.layout, 65535, 65535, 65535), c.white) << describe(c.layout);
    EXPECT_EQ(pack(c.layout, 0, 0, 0), 0u) << describe(c.layout);
  }
}

TEST(PixelLayout, EightBitChannelsRoundToNearest) {
  // 0x8000 / 65535 * 255 = 127.50 -> 128; 0x7F7F / 65535 * 255 = 127.0 -> 127; 257 -> 1.
  EXPECT_EQ(pack(kLayoutXrgb8888, 0x8000, 0x7F7F, 257), 0x00807F01u);
  // Bytes in memory: XRGB8888 is B, G, R, X; RGB888 is R, G, B.
  uint8_t bytes[4] = {9, 9, 9, 9};
  store_pixel(kLayoutXrgb8888, 0x00807F01u, bytes);
  EXPECT_EQ(std::vector<uint8_t>(bytes, bytes + 4), (std::vector<uint8_t>{0x01, 0x7F, 0x80, 0}));
  uint8_t rgb[3] = {};
  store_pixel(kLayoutRgb888, pack(kLayoutRgb888, 0x8000, 0x7F7F, 257), rgb);
  EXPECT_EQ(std::vector<uint8_t>(rgb, rgb + 3), (std::vector<uint8_t>{0x80, 0x7F, 0x01}));
  // Ten bits: 0x8000 * 1023 / 65535 = 511.52 -> 512.
  const PixelLayout xrgb2101010{32, {20, 10}, {10, 10}, {0, 10}};
  EXPECT_EQ(pack(xrgb2101010, 0, 0, 0x8000), 512u);
}

TEST(PixelLayout, NarrowChannelsDitherWithTheBayerThreshold) {
  // 0x8000 in 5 bits: 32768 * 31 / 65535 = 15.5002, fraction 0.5002. It rounds up where the
  // Bayer threshold (b + 1/2) / 16 is below it: b <= 7.
  const int bayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      const uint32_t want = bayer[y][x] <= 7 ? 16 : 15;
      EXPECT_EQ(pack(kLayoutRgb565, 0, 0, 0x8000, x, y), want) << x << "," << y;
      EXPECT_EQ(pack(kLayoutRgb565, 0, 0, 0x8000, x + 4, y + 8), want) << "period 4";
      EXPECT_EQ(pack(kLayoutRgb565, 0x8000, 0, 0, x, y), want << 11);
    }
  }
  // 6-bit green, 0x4000: 16384 * 63 / 65535 = 15.75, fraction 0.75: up for b <= 11.
  EXPECT_EQ(pack(kLayoutRgb565, 0, 0x4000, 0, 1, 1), 16u << 5);  // b = 4
  EXPECT_EQ(pack(kLayoutRgb565, 0, 0x4000, 0, 0, 1), 15u << 5);  // b = 12
  // The ends never dither.
  EXPECT_EQ(pack(kLayoutRgb565, 0, 0, 0, 3, 3), 0u);
  EXPECT_EQ(pack(kLayoutRgb565, 65535, 65535, 65535, 2, 0), 0xFFFFu);
}

TEST(PixelLayout, PreviewWidensChannelsByRepeatingBits) {
  uint8_t rgb[3];
  const uint8_t px[2] = {0x1F, 0xF8};  // 0xF81F: red 31, green 0, blue 31
  unpack_pixel_rgb8(kLayoutRgb565, px, rgb);
  EXPECT_EQ(rgb[0], 255);
  EXPECT_EQ(rgb[1], 0);
  EXPECT_EQ(rgb[2], 255);
  const uint8_t half[2] = {0x00, 0x84};  // red 16 -> 0b10000100 = 132, green 32 -> 130
  unpack_pixel_rgb8(kLayoutRgb565, half, rgb);
  EXPECT_EQ(rgb[0], 132);
  EXPECT_EQ(rgb[1], 130);
}

TEST(PixelLayout, UnusableLayoutsAreRefused) {
  EXPECT_NE(layout_problem({8, {5, 3}, {2, 3}, {0, 2}}), nullptr);    // palette depth
  EXPECT_NE(layout_problem({16, {8, 8}, {4, 8}, {0, 4}}), nullptr);   // overlap
  EXPECT_NE(layout_problem({16, {11, 6}, {5, 6}, {0, 5}}), nullptr);  // outside the pixel
  EXPECT_NE(layout_problem({32, {16, 8}, {8, 8}, {0, 0}}), nullptr);  // no blue
}

// --- the display, against a fake driver -------------------------------------------------------

enum class Vsync { kReturns, kUnsupported, kBlocks };

class FakeFb : public FbDevice {
 public:
  FakeFb(uint32_t w, uint32_t h, const PixelLayout& l, uint32_t virtual_h, uint32_t pad = 0) {
    var.xres = var.xres_virtual = w;
    var.yres = h;
    var.yres_virtual = virtual_h;
    var.bits_per_pixel = l.bits_per_pixel;
    var.red = {l.red.offset, l.red.length, 0};
    var.green = {l.green.offset, l.green.length, 0};
    var.blue = {l.blue.offset, l.blue.length, 0};
    fix.type = FB_TYPE_PACKED_PIXELS;
    fix.visual = FB_VISUAL_TRUECOLOR;
    fix.line_length = w * l.bytes_per_pixel() + pad;
    fix.ypanstep = virtual_h > h ? 1 : 0;
    fix.smem_len = fix.line_length * virtual_h;
    memory.assign(fix.smem_len, 0xAA);
  }
  ~FakeFb() override { release(); }
  const std::string& path() const override { return path_; }
  int get_var(fb_var_screeninfo* v) override { return *v = var, 0; }
  int get_fix(fb_fix_screeninfo* f) override { return *f = fix, 0; }
  int pan(const fb_var_screeninfo& v) override {
    if (refuse_pan) return EINVAL;
    if (v.yoffset + var.yres > var.yres_virtual) return EINVAL;
    pans.push_back(v.yoffset);
    var.yoffset = v.yoffset;
    return 0;
  }
  int wait_for_vsync() override {
    std::unique_lock lock(mutex);
    ++vsync_calls;
    if (vsync == Vsync::kUnsupported) return ENOTTY;
    if (vsync == Vsync::kBlocks) released_cv.wait(lock, [&] { return released; });
    return 0;
  }
  uint8_t* map(size_t bytes, int* error) override {
    if (bytes > memory.size()) return *error = EINVAL, nullptr;
    mapped = bytes;
    return memory.data();
  }
  void unmap(uint8_t*, size_t) override { mapped = 0; }
  void release() {
    std::lock_guard lock(mutex);
    released = true;
    released_cv.notify_all();
  }
  int calls() {
    std::lock_guard lock(mutex);
    return vsync_calls;
  }

  fb_var_screeninfo var{};
  fb_fix_screeninfo fix{};
  std::vector<uint8_t> memory;
  std::vector<uint32_t> pans;
  size_t mapped = 0;
  bool refuse_pan = false;
  Vsync vsync = Vsync::kReturns;

 private:
  std::string path_ = "/dev/fake-fb0";
  std::mutex mutex;
  std::condition_variable released_cv;
  bool released = false;
  int vsync_calls = 0;
};

std::unique_ptr<FbdevDisplay> open(const std::shared_ptr<FakeFb>& fb, FbdevOptions o = {}) {
  std::string error;
  auto d = open_fbdev_display(fb, o, &error);
  EXPECT_NE(d, nullptr) << error;
  return d;
}

TEST(FbdevDisplay, TakesGeometryAndLayoutFromTheDriver) {
  const PixelLayout bgr565 = kLayoutBgr565;
  auto fb = std::make_shared<FakeFb>(100, 50, bgr565, 50, 24);
  auto d = open(fb);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->geometry().width, 100);
  EXPECT_EQ(d->geometry().height, 50);
  EXPECT_EQ(d->geometry().stride, 224);  // line_length, not width * 2
  EXPECT_EQ(d->geometry().layout, bgr565);
  EXPECT_FALSE(d->double_buffered());
}

TEST(FbdevDisplay, OneBufferDrawsOffScreenAndCopiesOnPresent) {
  auto fb = std::make_shared<FakeFb>(8, 4, kLayoutXrgb8888, 4);
  auto d = open(fb);
  ASSERT_NE(d, nullptr);
  ASSERT_NE(d->pixels(), fb->memory.data());
  std::memset(d->pixels(), 0x5C, 8 * 4 * 4);
  EXPECT_EQ(fb->memory[0], 0xAA) << "nothing reaches the screen before present";
  EXPECT_EQ(d->present(), "");
  EXPECT_EQ(fb->memory[0], 0x5C);
  EXPECT_EQ(fb->memory[8 * 4 * 4 - 1], 0x5C);
  EXPECT_TRUE(fb->pans.empty());
  EXPECT_EQ(d->vsync(), VsyncState::kWorking);
  EXPECT_EQ(fb->calls(), 1);
}

TEST(FbdevDisplay, TwoBuffersFlipByPanning) {
  auto fb = std::make_shared<FakeFb>(16, 10, kLayoutRgb565, 20);
  auto d = open(fb);
  ASSERT_NE(d, nullptr);
  ASSERT_TRUE(d->double_buffered()) << d->describe();
  const size_t frame = size_t(fb->fix.line_length) * 10;
  EXPECT_EQ(fb->pans, std::vector<uint32_t>{0});  // the front buffer is the first frame
  EXPECT_EQ(std::count(fb->memory.begin(), fb->memory.begin() + 2 * frame, 0), 2 * frame)
      << "both buffers start black";
  EXPECT_EQ(d->pixels(), fb->memory.data() + frame);
  EXPECT_EQ(d->present(), "");
  EXPECT_EQ(d->shown_buffer(), 1);
  EXPECT_EQ(d->pixels(), fb->memory.data());
  EXPECT_EQ(d->present(), "");
  EXPECT_EQ(d->pixels(), fb->memory.data() + frame);
  EXPECT_EQ(fb->pans, (std::vector<uint32_t>{0, 10, 0}));
  EXPECT_EQ(fb->calls(), 2);  // each flip waited for vertical blank
}

TEST(FbdevDisplay, ADriverThatRefusesPanningGetsOneBuffer) {
  auto fb = std::make_shared<FakeFb>(16, 10, kLayoutRgb565, 20);
  fb->refuse_pan = true;
  auto d = open(fb);
  ASSERT_NE(d, nullptr);
  EXPECT_FALSE(d->double_buffered());
  EXPECT_EQ(d->present(), "");
  FbdevOptions single;
  single.double_buffer = false;
  auto fb2 = std::make_shared<FakeFb>(16, 10, kLayoutRgb565, 20);
  EXPECT_FALSE(open(fb2, single)->double_buffered());
}

TEST(FbdevDisplay, VsyncTheDriverDoesNotOfferIsNotWaitedOn) {
  auto fb = std::make_shared<FakeFb>(8, 8, kLayoutRgb565, 8);
  fb->vsync = Vsync::kUnsupported;
  auto d = open(fb);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->present(), "");
  EXPECT_EQ(d->vsync(), VsyncState::kUnsupported);
  EXPECT_EQ(d->present(), "");
  EXPECT_EQ(fb->calls(), 1);
  EXPECT_NE(d->describe().find("Inappropriate ioctl"), std::string::npos) << d->describe();
}

TEST(FbdevDisplay, AVsyncThatNeverComesTimesOutAndTheFrameIsStillShown) {
  auto fb = std::make_shared<FakeFb>(8, 8, kLayoutRgb565, 8);
  fb->vsync = Vsync::kBlocks;
  FbdevOptions o;
  o.vsync_timeout = std::chrono::milliseconds(20);
  auto d = open(fb, o);
  ASSERT_NE(d, nullptr);
  std::memset(d->pixels(), 0x11, 8 * 8 * 2);
  EXPECT_EQ(d->present(), "");  // returns: the driver is still inside the ioctl
  EXPECT_EQ(d->vsync(), VsyncState::kTimedOut);
  EXPECT_EQ(fb->memory[0], 0x11);
  EXPECT_EQ(d->present(), "");  // not waited on again
  EXPECT_EQ(fb->calls(), 1);
  EXPECT_NE(d->describe().find("within 20 ms"), std::string::npos) << d->describe();
  d.reset();      // the waiting thread is detached, holding what it uses
  fb->release();  // the driver returns later; the thread ends cleanly
}

TEST(FbdevDisplay, UnusableDevicesAreErrorsNamingTheDevice) {
  std::string error;
  auto palette = std::make_shared<FakeFb>(8, 8, kLayoutRgb565, 8);
  palette->fix.visual = FB_VISUAL_PSEUDOCOLOR;
  EXPECT_EQ(open_fbdev_display(palette, {}, &error), nullptr);
  EXPECT_NE(error.find("/dev/fake-fb0"), std::string::npos) << error;
  EXPECT_NE(error.find("true-colour"), std::string::npos) << error;

  auto gray = std::make_shared<FakeFb>(8, 8, kLayoutRgb565, 8);
  gray->var.bits_per_pixel = 8;
  EXPECT_EQ(open_fbdev_display(gray, {}, &error), nullptr);
  EXPECT_NE(error.find("8 bpp"), std::string::npos) << error;

  auto short_lines = std::make_shared<FakeFb>(8, 8, kLayoutXrgb8888, 8);
  short_lines->fix.line_length = 16;
  EXPECT_EQ(open_fbdev_display(short_lines, {}, &error), nullptr);
  EXPECT_NE(error.find("line_length 16"), std::string::npos) << error;

  auto small = std::make_shared<FakeFb>(8, 8, kLayoutXrgb8888, 8);
  small->fix.smem_len = 100;
  EXPECT_EQ(open_fbdev_display(small, {}, &error), nullptr);
  EXPECT_NE(error.find("100 bytes"), std::string::npos) << error;
}

TEST(FbdevDisplay, AMissingDeviceSaysWhatToDo) {
  std::string error;
  EXPECT_EQ(open_fb_device("/dev/no-such-fb9", &error), nullptr);
  EXPECT_NE(error.find("/dev/no-such-fb9"), std::string::npos) << error;
  EXPECT_NE(error.find("spectrast-sim --headless"), std::string::npos) << error;
}

}  // namespace
}  // namespace spectrast::platform
