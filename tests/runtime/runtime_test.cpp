// The firmware component against its promises: bad asset buffers get their error code, never a
// crash; memory_bytes is exact; strips and whole frames are the same pixels in every format and
// at every strip height and capacity; two renderers in one program do not meet; changed strips
// are reported; a display that does not finish stops the frame; bad frame input is refused; and
// its frame is the host renderer's float frame to within a level or two of 8-bit sRGB.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "apps/cli_common.h"
#include "boards/firmware/sequence.h"
#include "boards/firmware/sequence_config.h"
#include "geometry/mesh.h"
#include "platform/pixel_layout.h"
#include "runtime/display_pack.h"
#include "tools/asset_packer.h"

namespace spectrast::test {
namespace {

using runtime::AssetPack;
using runtime::PackError;

std::vector<uint32_t> pack_words(const char* scene_file) {
  const auto lib = apps::load_library();
  const auto scene = scene::load_scene(scene_file, *lib);
  const std::vector<uint8_t> bytes = tools::build_pack(*scene);
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), bytes.size());
  return words;
}

const std::vector<uint32_t>& sequence_pack() {
  static const std::vector<uint32_t> words =
      pack_words(SPECTRAST_SOURCE "/scenes/mcu-sequence.json");
  return words;
}

void fix_checksum(std::vector<uint32_t>& w) {
  auto* h = reinterpret_cast<runtime::PackHeader*>(w.data());
  h->checksum = runtime::fnv1a32(runtime::kFnv32Offset,
                                 reinterpret_cast<const uint8_t*>(w.data()) + sizeof *h,
                                 h->total_bytes - uint32_t(sizeof *h));
}

TEST(AssetPack, OpensWhatThePackerWrote) {
  AssetPack p;
  ASSERT_EQ(p.open(sequence_pack().data(), sequence_pack().size() * 4), PackError::kOk);
  EXPECT_EQ(p.mesh_count(), 2u);
  EXPECT_EQ(p.material_count(), 2u);
  EXPECT_EQ(p.light_count(), 1u);
}

TEST(AssetPack, EveryTruncationIsRefused) {
  const auto& w = sequence_pack();
  const size_t total = w.size() * 4;
  AssetPack p;
  // Every length up to the first kilobyte, then a spread of longer ones and the last bytes.
  for (size_t n = 0; n < total; n += n < 1024 ? 1 : 997) {
    std::vector<uint32_t> copy(w.begin(), w.begin() + long((n + 3) / 4));
    EXPECT_NE(p.open(copy.data(), n), PackError::kOk) << n;
    EXPECT_FALSE(p.is_open());
  }
  EXPECT_EQ(p.open(w.data(), total - 1), PackError::kTruncated);
}

TEST(AssetPack, OtherVersionsMagicAndCorruptBytesAreRefused) {
  std::vector<uint32_t> w = sequence_pack();
  AssetPack p;
  auto* h = reinterpret_cast<runtime::PackHeader*>(w.data());
  for (const uint32_t other : {runtime::kPackVersion - 1, runtime::kPackVersion + 1}) {
    h->version = other;
    EXPECT_EQ(p.open(w.data(), w.size() * 4), PackError::kVersion) << other;
  }
  h->version = runtime::kPackVersion;
  h->magic ^= 1;
  EXPECT_EQ(p.open(w.data(), w.size() * 4), PackError::kBadMagic);
  h->magic ^= 1;
  w[w.size() / 2] ^= 0x100;
  EXPECT_EQ(p.open(w.data(), w.size() * 4), PackError::kChecksum);
  w[w.size() / 2] ^= 0x100;
  EXPECT_EQ(p.open(reinterpret_cast<const uint8_t*>(w.data()) + 1, w.size() * 4 - 1),
            PackError::kMisaligned);
  EXPECT_EQ(p.open(w.data(), w.size() * 4), PackError::kOk);
}

TEST(AssetPack, OutOfRangeIndicesAndValuesAreRefusedWithAValidChecksum) {
  AssetPack p;
  const auto with = [&](auto&& change) {
    std::vector<uint32_t> w = sequence_pack();
    AssetPack good;
    EXPECT_EQ(good.open(w.data(), w.size() * 4), PackError::kOk);
    change(w, good);
    fix_checksum(w);
    return p.open(w.data(), w.size() * 4);
  };
  const auto word_of = [](std::vector<uint32_t>& w, const AssetPack& good, const void* at) {
    return &w[size_t(static_cast<const uint8_t*>(at) -
                     reinterpret_cast<const uint8_t*>(&good.header())) /
              4];
  };
  // A meshlet's vertex pointing past its mesh.
  EXPECT_EQ(with([&](std::vector<uint32_t>& w, const AssetPack& g) {
              *word_of(w, g, &g.mesh(0).meshlet_vertices[5]) = g.mesh(0).record->vertex_count;
            }),
            PackError::kIndexRange);
  // A local triangle index past its meshlet's vertices.
  EXPECT_EQ(with([&](std::vector<uint32_t>& w, const AssetPack& g) {
              auto* bytes = reinterpret_cast<uint8_t*>(w.data());
              const auto* base = reinterpret_cast<const uint8_t*>(&g.header());
              bytes[g.mesh(1).meshlet_triangles + 7 - base] = 200;
            }),
            PackError::kIndexRange);
  // A meshlet's normal cone narrower than its normals (a lit pixel would lose its lobe), one
  // that is not a number, and an axis that is not a unit vector.
  const auto cone = [&](float spread, float axis_scale) {
    return with([&](std::vector<uint32_t>& w, const AssetPack& g) {
      const runtime::MeshletRecord& m = g.mesh(0).meshlets[3];
      std::memcpy(word_of(w, g, &m.normal_spread), &spread, 4);
      for (int k = 0; k < 3; ++k) {
        const float a = m.normal_axis[k] * axis_scale;
        std::memcpy(word_of(w, g, &m.normal_axis[k]), &a, 4);
      }
    });
  };
  EXPECT_EQ(cone(1e-4f, 1.0f), PackError::kValueRange);
  EXPECT_EQ(cone(std::nanf(""), 1.0f), PackError::kValueRange);
  EXPECT_EQ(cone(0.5f, 1.01f), PackError::kValueRange);
  EXPECT_EQ(cone(4.0f, 1.0f), PackError::kOk);  // wider than pi/2: bounds nothing, refuses nothing
  // A cos^n table entry outside [0, 1] (Q2.30): power_of's neighbour differences would overflow.
  EXPECT_EQ(with([&](std::vector<uint32_t>& w, const AssetPack& g) {
              *word_of(w, g, &g.power(0).value[3]) = 0x80000000u;
            }),
            PackError::kValueRange);
  // An animation of no frames, an orbit that is not a number, a spin about a non-unit axis.
  const auto header_word = [](std::vector<uint32_t>& w, const void* field) {
    return &w[size_t(static_cast<const uint8_t*>(field) -
                     static_cast<const uint8_t*>(static_cast<const void*>(w.data()))) /
              4];
  };
  EXPECT_EQ(with([&](std::vector<uint32_t>& w, const AssetPack&) {
              reinterpret_cast<runtime::PackHeader*>(w.data())->animation_frames = 0;
            }),
            PackError::kValueRange);
  EXPECT_EQ(with([&](std::vector<uint32_t>& w, const AssetPack&) {
              auto* h = reinterpret_cast<runtime::PackHeader*>(w.data());
              *header_word(w, &h->orbit_turns) = 0x7fc00000u;  // NaN
            }),
            PackError::kValueRange);
  EXPECT_EQ(with([&](std::vector<uint32_t>& w, const AssetPack& g) {
              float two = 2.0f;
              std::memcpy(word_of(w, g, &g.mesh(1).record->spin_axis[1]), &two, 4);
            }),
            PackError::kValueRange);
  // A mesh's vertices reaching past the pack.
  EXPECT_EQ(with([&](std::vector<uint32_t>& w, const AssetPack& g) {
              *word_of(w, g, &g.mesh(0).record->vertex_count) = 0x7fffffffu;
            }),
            PackError::kLayout);
  // A mesh grid no float holds or with a NaN origin, a vertex moved off its meshlet's box, a
  // material's model and its power table.
  EXPECT_EQ(with([&](std::vector<uint32_t>& w, const AssetPack& g) {
              *word_of(w, g, &g.mesh(0).record->position_exponent) = 31;
            }),
            PackError::kValueRange);
  EXPECT_EQ(with([&](std::vector<uint32_t>& w, const AssetPack& g) {
              *word_of(w, g, &g.mesh(1).record->origin[2]) = 0x7fc00000u;
            }),
            PackError::kValueRange);
  EXPECT_EQ(with([&](std::vector<uint32_t>& w, const AssetPack& g) {
              auto* v = reinterpret_cast<runtime::PackedVertex*>(word_of(w, g, g.mesh(0).vertices));
              v[3].position[1] = v[3].position[1] > 0 ? -32767 : 32767;  // across the mesh
            }),
            PackError::kValueRange);
  EXPECT_EQ(with([&](std::vector<uint32_t>& w, const AssetPack& g) {
              *word_of(w, g, &g.material(1).model) = 3;
            }),
            PackError::kValueRange);
  // A meshlet's screen box from a box that leaves out one of its vertices (or is NaN).
  EXPECT_EQ(with([&](std::vector<uint32_t>& w, const AssetPack& g) {
              const float smaller = g.mesh(0).meshlets[9].box_max[1] - 0.25f;
              std::memcpy(word_of(w, g, &g.mesh(0).meshlets[9].box_max[1]), &smaller, 4);
            }),
            PackError::kValueRange);
  EXPECT_EQ(with([&](std::vector<uint32_t>& w, const AssetPack& g) {
              *word_of(w, g, &g.mesh(1).meshlets[2].box_min[0]) = 0x7fc00000u;
            }),
            PackError::kValueRange);
  EXPECT_EQ(with([&](std::vector<uint32_t>& w, const AssetPack& g) {
              *word_of(w, g, &g.material(0).power) = 99;
            }),
            PackError::kIndexRange);
}

struct Rendered {
  std::vector<uint64_t> memory;
  runtime::Renderer r;
};

std::unique_ptr<Rendered> renderer(const AssetPack& p, const runtime::RuntimeConfig& c) {
  auto out = std::make_unique<Rendered>();
  out->memory.resize((runtime::Renderer::memory_bytes(c, p) + 7) / 8);
  EXPECT_EQ(out->r.init(c, p, out->memory.data(), out->memory.size() * 8), runtime::InitError::kOk);
  return out;
}

uint64_t frame(runtime::Renderer& r, const AssetPack& p, uint32_t i) {
  std::vector<uint8_t> fb(size_t(r.config().width) * r.config().height * 4);
  uint64_t h = 0;
  EXPECT_EQ(firmware::render_sequence_frame(r, p, i, fb.data(), &h).status,
            runtime::FrameStatus::kOk);
  return h;
}

// The pack carries the scene's animation: 36 frames, one orbit, the sphere two turns about x and
// the torus two about y. A quarter of the way (frame 9) the sphere has made half a turn
// (diag(1, -1, -1) about its centre), the torus too (diag(-1, 1, -1)), and the camera, a quarter
// turn about the vertical through the target, looks along -x (the eye moved from +z to +x).
TEST(Runtime, TheAnimationIsTheScenes) {
  AssetPack p;
  ASSERT_EQ(p.open(sequence_pack().data(), sequence_pack().size() * 4), PackError::kOk);
  EXPECT_EQ(p.header().animation_frames, 36u);
  runtime::AnimationFrame f;
  runtime::animation_frame(p, 320, 240, 9, &f);
  const float want[2][3] = {{1, -1, -1}, {-1, 1, -1}};
  for (int i = 0; i < 2; ++i) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(f.instances[i].model[r][c], r == c ? want[i][r] : 0.0f, 1e-6f) << i;
      // The centre stays where it is: R c + t = c.
      const float* centre = p.mesh(uint32_t(i)).record->center;
      const float moved = f.instances[i].model[r][0] * centre[0] +
                          f.instances[i].model[r][1] * centre[1] +
                          f.instances[i].model[r][2] * centre[2] + f.instances[i].model[r][3];
      EXPECT_NEAR(moved, centre[r], 1e-5f);
    }
  }
  // The view's third row is the camera's backward axis: +x after a quarter turn from +z.
  const float(*v)[4] = f.input.camera.view;
  const float len = std::sqrt(v[2][0] * v[2][0] + v[2][2] * v[2][2]);
  EXPECT_NEAR(v[2][0] / len, 1.0f, 1e-5f);
  EXPECT_NEAR(v[2][2] / len, 0.0f, 1e-5f);
  // Frame 36 is frame 0 again.
  runtime::AnimationFrame again, first;
  runtime::animation_frame(p, 320, 240, 36, &again);
  runtime::animation_frame(p, 320, 240, 0, &first);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(std::memcmp(again.instances[i].model, first.instances[i].model,
                          sizeof first.instances[i].model),
              0);
  }
  EXPECT_EQ(
      std::memcmp(again.input.camera.view, first.input.camera.view, sizeof first.input.camera.view),
      0);
}

// A mesh three times the sequence's (the 67,080-triangle sphere that once locked the MPS2 image
// up) packs, opens and draws complete frames in the sequence's configuration, whose memory grows
// only by the meshlet boxes (8 bytes a meshlet).
// The runtime shades a pack's Q8.24 coefficients as they are, so a scene too bright for them is
// refused when packed rather than packed clipped (spectral/fixed/prepare.h's range shift).
TEST(AssetPack, ASceneBeyondTheQ824RangeIsRefusedByThePacker) {
  const auto lib = apps::load_library();
  auto scene = scene::load_scene(SPECTRAST_SOURCE "/scenes/mcu-sequence.json", *lib);
  scene->lights[0].irradiance *= 1e4;
  EXPECT_THROW(tools::build_pack(*scene), scene::SceneError);
}

// The pack's layout holds directional and point lights: a spot is refused by name and place,
// not packed as the point light it is not.
TEST(AssetPack, ASpotLightIsRefusedByThePacker) {
  const auto lib = apps::load_library();
  auto scene = scene::load_scene(SPECTRAST_SOURCE "/scenes/mcu-sequence.json", *lib);
  scene->lights[0].type = spectral::LightType::kSpot;
  try {
    tools::build_pack(*scene);
    FAIL() << "a spot light packed";
  } catch (const scene::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/lights/0: a spot light: the asset pack"),
              std::string::npos)
        << e.what();
  }
}

TEST(Runtime, ALargeMeshDrawsInTheSameMemory) {
  const auto lib = apps::load_library();
  auto scene = scene::load_scene(SPECTRAST_SOURCE "/scenes/bench/mcu-20k.json", *lib);
  auto mesh = geometry::uv_sphere(1.0f, 260, 130);
  scene->objects[0].mesh = std::move(mesh);
  ASSERT_EQ(scene->triangle_count(), 67080u);
  const std::vector<uint8_t> bytes = tools::build_pack(*scene);
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), bytes.size());
  AssetPack big, seq;
  ASSERT_EQ(big.open(words.data(), bytes.size()), PackError::kOk);
  ASSERT_EQ(seq.open(sequence_pack().data(), sequence_pack().size() * 4), PackError::kOk);
  const runtime::RuntimeConfig c = firmware::sequence_config(big, runtime::OutputMode::kStrips);
  const runtime::RuntimeConfig cs = firmware::sequence_config(seq, runtime::OutputMode::kStrips);
  // The sequence has two instances and its meshlets; this one instance and more meshlets.
  EXPECT_LE(runtime::Renderer::memory_bytes(c, big),
            runtime::Renderer::memory_bytes(cs, seq) + 8 * size_t(c.max_meshlets));
  auto r = renderer(big, c);
  for (const uint32_t i : {0u, 5u}) {
    runtime::AnimationFrame f;
    runtime::animation_frame(big, c.width, c.height, i, &f);
    const runtime::FrameResult result = r->r.render(f.input, runtime::BandSink{});
    EXPECT_EQ(result.status, runtime::FrameStatus::kOk) << i;
    EXPECT_GT(result.stats.drawn, 10000u);
  }
}

TEST(Runtime, MemoryBytesIsExact) {
  AssetPack p;
  ASSERT_EQ(p.open(sequence_pack().data(), sequence_pack().size() * 4), PackError::kOk);
  for (const auto mode : {runtime::OutputMode::kStrips, runtime::OutputMode::kFrame}) {
    const runtime::RuntimeConfig c = firmware::sequence_config(p, mode);
    const size_t n = runtime::Renderer::memory_bytes(c, p);
    ASSERT_GT(n, 0u);
    std::vector<uint64_t> m((n + 7) / 8);
    runtime::Renderer r;
    EXPECT_EQ(r.init(c, p, m.data(), n - 1), runtime::InitError::kMemoryTooSmall);
    EXPECT_EQ(r.init(c, p, m.data(), n), runtime::InitError::kOk);
  }
}

class EveryVertexStage : public ::testing::TestWithParam<runtime::VertexStage> {};
INSTANTIATE_TEST_SUITE_P(Runtime, EveryVertexStage,
                         ::testing::Values(runtime::VertexStage::kFloat,
                                           runtime::VertexStage::kFixed),
                         [](const auto& info) {
                           return info.param == runtime::VertexStage::kFixed ? "Fixed" : "Float";
                         });

TEST_P(EveryVertexStage, StripsEqualWholeFramesAtEveryHeightAndFormat) {
  AssetPack p;
  ASSERT_EQ(p.open(sequence_pack().data(), sequence_pack().size() * 4), PackError::kOk);
  for (const auto format : {runtime::PixelFormat::kRgb565, runtime::PixelFormat::kRgb565Swapped,
                            runtime::PixelFormat::kRgb888, runtime::PixelFormat::kXrgb8888}) {
    runtime::RuntimeConfig whole = firmware::sequence_config(p, runtime::OutputMode::kFrame);
    whole.vertex_stage = GetParam();
    whole.format = format;
    whole.strip_rows = whole.height;  // one strip, one geometry pass: the reference
    auto ref = renderer(p, whole);
    for (const uint32_t i : {0u, 7u, 20u}) {
      const uint64_t want = frame(ref->r, p, i);
      // A row a strip, odd heights whose strips end anywhere, the sequence's, a last strip short.
      for (const int32_t rows : {1, 7, 32, 64, 100}) {
        runtime::RuntimeConfig c = firmware::sequence_config(p, runtime::OutputMode::kStrips, rows);
        c.vertex_stage = GetParam();
        c.format = format;
        auto strips = renderer(p, c);
        EXPECT_EQ(frame(strips->r, p, i), want) << int(format) << " " << rows;
      }
    }
  }
}

// The carry slots trade RAM against instructions only: any number of them, none to one a
// meshlet, draws the same frames and the same triangles, and more slots test fewer again.
TEST_P(EveryVertexStage, CarrySlotsNeverChangeTheFrame) {
  AssetPack p;
  ASSERT_EQ(p.open(sequence_pack().data(), sequence_pack().size() * 4), PackError::kOk);
  for (const uint32_t i : {0u, 11u}) {
    uint64_t want = 0;
    raster::FrameStats none;
    for (const uint32_t slots : {0u, 1u, 5u, 48u, 254u}) {
      runtime::RuntimeConfig c = firmware::sequence_config(p, runtime::OutputMode::kStrips, 32);
      c.vertex_stage = GetParam();
      c.carry_meshlets = slots;
      auto r = renderer(p, c);
      std::vector<uint8_t> fb(size_t(c.width) * c.height * 4);
      uint64_t h = 0;
      const runtime::FrameResult f = firmware::render_sequence_frame(r->r, p, i, fb.data(), &h);
      ASSERT_EQ(f.status, runtime::FrameStatus::kOk);
      EXPECT_EQ(f.stats.submitted, f.stats.accounted());
      if (slots == 0) {
        want = h, none = f.stats;
        continue;
      }
      EXPECT_EQ(h, want) << slots;
      EXPECT_EQ(f.stats.drawn, none.drawn) << slots;
      EXPECT_LT(f.stats.submitted, none.submitted) << slots;
    }
  }
  runtime::RuntimeConfig c = firmware::sequence_config(p, runtime::OutputMode::kStrips);
  c.carry_meshlets = 255;  // slot numbers are bytes, 255 marks none
  EXPECT_EQ(runtime::Renderer::memory_bytes(c, p), 0u);
}

// Meshlets whose lobe is 0 at every pixel take the kernel without it (lobe_bound.h): every frame
// of the sequence the same with and without them, in both vertex stages, through both of their
// ways (the Lambert kernel for the paint, the black sink for the gold), with many meshlets
// taking them.
TEST_P(EveryVertexStage, LobeFreeMeshletsNeverChangeTheFrame) {
  AssetPack p;
  ASSERT_EQ(p.open(sequence_pack().data(), sequence_pack().size() * 4), PackError::kOk);
  runtime::RuntimeConfig off = firmware::sequence_config(p, runtime::OutputMode::kStrips);
  off.vertex_stage = GetParam();
  off.lobe_free_meshlets = false;
  runtime::RuntimeConfig on = off;
  on.lobe_free_meshlets = true;
  auto with = renderer(p, on), without = renderer(p, off);
  std::vector<uint8_t> fb(size_t(on.width) * on.height * 4);
  uint32_t lobe_free = 0;
  for (uint32_t i = 0; i < firmware::kSequenceFrames; ++i) {
    uint64_t want = 0, got = 0;
    const runtime::FrameResult a =
        firmware::render_sequence_frame(without->r, p, i, fb.data(), &want);
    const runtime::FrameResult b = firmware::render_sequence_frame(with->r, p, i, fb.data(), &got);
    ASSERT_EQ(a.status, runtime::FrameStatus::kOk);
    ASSERT_EQ(b.status, runtime::FrameStatus::kOk);
    EXPECT_EQ(got, want) << "frame " << i;
    EXPECT_EQ(a.meshlets_lobe_free, 0u);
    EXPECT_EQ(b.meshlets_drawn, a.meshlets_drawn);
    lobe_free += b.meshlets_lobe_free;
  }
  // About a third of the sequence's meshlets that are drawn (the sides away from the highlight).
  EXPECT_GT(lobe_free, 36u * 100u);
}

// The RGB565 packer from the pack's tables gives platform::pack_pixel's pixels.
TEST(Runtime, Rgb565PackerMatchesTheLayoutPacker) {
  AssetPack p;
  ASSERT_EQ(p.open(sequence_pack().data(), sequence_pack().size() * 4), PackError::kOk);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(runtime::kBayer4[y][x], platform::kBayer4[y][x]);
  for (int32_t v = 0; v <= (1 << 24); v += 997) {
    const spectral::fixed::Rgb24 c{v, (v * 7) & 0xffffff, (v * 13) & 0xffffff};
    for (int y = 0; y < 4; ++y) {
      for (int x = 0; x < 4; ++x) {
        const uint16_t code[3] = {p.display().srgb[runtime::lut_index(c.r)],
                                  p.display().srgb[runtime::lut_index(c.g)],
                                  p.display().srgb[runtime::lut_index(c.b)]};
        ASSERT_EQ(runtime::pack_rgb565(p.display(), c, runtime::rgb565_round_up(x, y)),
                  platform::pack_pixel(platform::kLayoutRgb565, code, x, y));
      }
    }
  }
}

TEST(Runtime, TwoRenderersInOneProgramGiveEachOthersFrames) {
  AssetPack p;
  ASSERT_EQ(p.open(sequence_pack().data(), sequence_pack().size() * 4), PackError::kOk);
  auto a = renderer(p, firmware::sequence_config(p, runtime::OutputMode::kStrips));
  auto b = renderer(p, firmware::sequence_config(p, runtime::OutputMode::kFrame));
  auto alone = renderer(p, firmware::sequence_config(p, runtime::OutputMode::kStrips));
  std::vector<uint64_t> want;
  for (uint32_t i = 0; i < 4; ++i) want.push_back(frame(alone->r, p, i));
  for (uint32_t i = 0; i < 4; ++i) {
    EXPECT_EQ(frame(a->r, p, i), want[i]);
    EXPECT_EQ(frame(b->r, p, 3 - i), want[3 - i]);
  }
}

TEST(Runtime, ReportsChangedStripsAndStopsOnADisplayTimeout) {
  AssetPack p;
  ASSERT_EQ(p.open(sequence_pack().data(), sequence_pack().size() * 4), PackError::kOk);
  // Strips of 32 rows: the top one is background only.
  auto s = renderer(p, firmware::sequence_config(p, runtime::OutputMode::kStrips, 32));
  runtime::AnimationFrame f;
  runtime::animation_frame(p, 320, 240, 3, &f);
  const uint64_t all = (uint64_t{1} << s->r.strip_count()) - 1;
  EXPECT_EQ(s->r.render(f.input, runtime::BandSink{}).changed_bands, all);  // the first frame
  EXPECT_EQ(s->r.render(f.input, runtime::BandSink{}).changed_bands, 0u);
  f.lights[0].dimmer = 0.5f;
  const runtime::FrameResult dimmed = s->r.render(f.input, runtime::BandSink{});
  EXPECT_NE(dimmed.changed_bands, 0u);
  EXPECT_NE(dimmed.changed_bands & 1u, 1u);  // the top strip is background only
  runtime::BandSink stuck;
  stuck.send = [](void*, const runtime::Band&) {};
  stuck.wait = [](void*, uint32_t) { return false; };
  EXPECT_EQ(s->r.render(f.input, stuck).status, runtime::FrameStatus::kDisplayTimeout);
}

TEST(Runtime, RefusesBadFrameInput) {
  AssetPack p;
  ASSERT_EQ(p.open(sequence_pack().data(), sequence_pack().size() * 4), PackError::kOk);
  auto s = renderer(p, firmware::sequence_config(p, runtime::OutputMode::kStrips));
  const auto status = [&](auto&& change) {
    runtime::AnimationFrame f;
    runtime::animation_frame(p, 320, 240, 0, &f);
    change(f);
    return s->r.render(f.input, runtime::BandSink{}).status;
  };
  EXPECT_EQ(status([](runtime::AnimationFrame&) {}), runtime::FrameStatus::kOk);
  EXPECT_EQ(status([](runtime::AnimationFrame& f) { f.instances[0].mesh = 2; }),
            runtime::FrameStatus::kBadInput);
  EXPECT_EQ(status([](runtime::AnimationFrame& f) { f.instances[1].material = 9; }),
            runtime::FrameStatus::kBadInput);
  EXPECT_EQ(status([](runtime::AnimationFrame& f) { f.instances[0].model[0][0] = 2; }),
            runtime::FrameStatus::kBadInput);  // not a rotation times a uniform scale
  EXPECT_EQ(status([](runtime::AnimationFrame& f) { f.input.light_count = 0; }),
            runtime::FrameStatus::kBadInput);
  EXPECT_EQ(status([](runtime::AnimationFrame& f) { f.lights[0].dimmer = -1; }),
            runtime::FrameStatus::kBadInput);
  std::vector<uint8_t> fb(320 * 240 * 2);
  runtime::AnimationFrame f;
  runtime::animation_frame(p, 320, 240, 0, &f);
  EXPECT_EQ(s->r.render(f.input, fb.data(), 640).status, runtime::FrameStatus::kWrongOutput);
}

}  // namespace
}  // namespace spectrast::test

namespace spectrast::test {
namespace {

// IEC 61966-2-1's encoding, to 8 bits: independent of the display tables.
uint8_t srgb8(double linear) {
  const double c = std::clamp(linear, 0.0, 1.0);
  const double e = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
  return uint8_t(std::floor(e * 255 + 0.5));
}

// The firmware component's frame against the host renderer's, baked in float (the reference
// path: world-space shading in float, no fixed-point kernel, its own camera
// maths): the same picture but at silhouettes (the two transform the vertices in different
// orders, so a sample on an edge can fall either way) and within a level or two of 8-bit sRGB
// elsewhere (the microcontroller tier's cosines and tables).
TEST_P(EveryVertexStage, AgreesWithTheHostRenderersFloatFrame) {
  const std::vector<uint32_t>& words = sequence_pack();
  AssetPack pack;
  ASSERT_EQ(pack.open(words.data(), words.size() * 4), PackError::kOk);
  const int w = 320, h = 240;
  runtime::RuntimeConfig c = firmware::sequence_config(pack, runtime::OutputMode::kFrame);
  c.format = runtime::PixelFormat::kRgb888;
  c.vertex_stage = GetParam();
  std::vector<uint64_t> memory((runtime::Renderer::memory_bytes(c, pack) + 7) / 8);
  runtime::Renderer r;
  ASSERT_EQ(r.init(c, pack, memory.data(), memory.size() * 8), runtime::InitError::kOk);
  runtime::AnimationFrame f;
  runtime::animation_frame(pack, w, h, 0, &f);  // the animation's first: no motion yet
  std::vector<uint8_t> got(size_t(w) * h * 3);
  ASSERT_EQ(r.render(f.input, got.data(), w * 3).status, runtime::FrameStatus::kOk);

  const auto lib = apps::load_library();
  const auto s = scene::load_scene(SPECTRAST_SOURCE "/scenes/mcu-sequence.json", *lib);
  scene::RenderOptions o;
  o.mode = spectral::ModeSpec{spectral::Mode::kBaked, 0};
  o.width = w;
  o.height = h;
  o.threads = 2;
  o.primid = true;
  scene::Renderer host(*s, o);
  scene::Frame ref;
  host.render(ref);

  size_t lit = 0, far = 0;
  double sum = 0;
  int worst_inside = 0;
  for (size_t i = 0; i < size_t(w) * h; ++i) {
    int d = 0;
    for (int k = 0; k < 3; ++k)
      d = std::max(d, std::abs(int(got[3 * i + k]) - int(srgb8(ref.rgb[3 * i + k]))));
    sum += d;
    far += d > 2;
    lit += ref.primid[i] != scene::kNoPrimitive;
    const int32_t x = int32_t(i % w), y = int32_t(i / w);
    // Away from silhouettes: the pixel and its 8 neighbours all covered in the reference.
    bool inside = x > 0 && y > 0 && x + 1 < w && y + 1 < h;
    for (int dy = -1; inside && dy <= 1; ++dy)
      for (int dx = -1; inside && dx <= 1; ++dx)
        inside = ref.primid[size_t(y + dy) * w + size_t(x + dx)] != scene::kNoPrimitive;
    if (inside) worst_inside = std::max(worst_inside, d);
  }
  std::printf(
      "%zu pixels lit, %zu more than 2 levels apart, at most %d away from silhouettes, "
      "mean %.3f\n",
      lit, far, worst_inside, sum / (w * h));
  // Measured, both stages, with the 12-byte vertices: 25,830 pixels lit, none more than 2 levels
  // apart, at most 1 away from silhouettes, mean 0.078.
  EXPECT_GT(lit, size_t(w * h / 5));
  EXPECT_LE(far, lit / 200) << "pixels more than 2 levels from the reference";
  EXPECT_LE(worst_inside, 2) << "away from silhouettes";
  EXPECT_LT(sum / (w * h), 0.25) << "mean difference in 8-bit levels";
}

}  // namespace
}  // namespace spectrast::test
