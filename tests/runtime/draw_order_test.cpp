// The frame's draw order (runtime/draw_order.h): nearest bucket first, each bucket in submission
// order; and in the renderer, fragments of equal depth kept from the
// instance submitted first, so the order changes no frame but where the depth test cannot tell.
#include "runtime/draw_order.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "apps/cli_common.h"
#include "boards/firmware/sequence_config.h"
#include "runtime/animation.h"
#include "tools/asset_packer.h"

namespace spectrast::test {
namespace {

using runtime::DepthRange;
using runtime::DrawEntry;

std::vector<uint32_t> sorted(const std::vector<DrawEntry>& e) {
  DepthRange range;
  for (const DrawEntry& d : e) range.add(d.depth);
  std::vector<uint32_t> order(e.size());
  runtime::sort_draw_order(e.data(), uint32_t(e.size()), range, order.data());
  return order;
}

TEST(DrawOrder, NearestBucketFirstThenSubmissionOrder) {
  // Range [1, 65]: 64 buckets of width 1.
  const std::vector<DrawEntry> e = {{65.0f, 0}, {1.5f, 1}, {30.2f, 2}, {1.0f, 3},
                                    {30.9f, 4}, {1.9f, 5}, {64.5f, 6}};
  EXPECT_EQ(sorted(e), (std::vector<uint32_t>{1, 3, 5, 2, 4, 0, 6}));
}

TEST(DrawOrder, EqualKeysInSubmissionOrderAndNoKeyOutOfRange) {
  EXPECT_EQ(sorted({{3.0f, 4}, {3.0f, 2}, {3.0f, 9}}), (std::vector<uint32_t>{4, 2, 9}));
  EXPECT_TRUE(sorted({}).empty());
  // Keys no finite camera makes: NaN and infinities in the first or last bucket, all kept.
  const float inf = __builtin_inff(), nan = __builtin_nanf("");
  EXPECT_EQ(sorted({{2.0f, 7}, {inf, 8}, {-inf, 9}, {nan, 10}, {1.0f, 11}}),
            (std::vector<uint32_t>{9, 10, 7, 8, 11}));
  EXPECT_EQ(sorted({{nan, 1}, {nan, 0}}), (std::vector<uint32_t>{1, 0}));
}

TEST(DrawOrder, IsAStableSortByBucketOfAnyInput) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> depth(-3.0f, 40.0f);
  for (int round = 0; round < 50; ++round) {
    std::vector<DrawEntry> e(1 + rng() % 600);
    for (uint32_t i = 0; i < e.size(); ++i) e[i] = {depth(rng), i};
    DepthRange range;
    for (const DrawEntry& d : e) range.add(d.depth);
    const float width = (range.hi - range.lo) / runtime::kDrawDepthBuckets;
    const std::vector<uint32_t> order = sorted(e);
    std::vector<bool> seen(e.size());
    for (size_t i = 0; i < order.size(); ++i) {
      ASSERT_LT(order[i], e.size());
      seen[order[i]] = true;
      if (i == 0) continue;
      const DrawEntry &a = e[order[i - 1]], &b = e[order[i]];
      // Nearer first, to within a bucket; in a bucket (keys closer than its width) as submitted.
      EXPECT_LE(a.depth, b.depth + 1.001f * width);
      if (a.depth > b.depth) {
        EXPECT_LT(order[i - 1], order[i]);
      }
    }
    for (bool s : seen) EXPECT_TRUE(s);
  }
}

// Two instances of the sphere in one place: every fragment of the second has the first's depth,
// so the frame is the first's alone, whichever material each has.
TEST(DrawOrder, EqualDepthsKeepTheInstanceSubmittedFirst) {
  const auto lib = apps::load_library();
  const auto scene = scene::load_scene(SPECTRAST_SOURCE "/scenes/mcu-sequence.json", *lib);
  const std::vector<uint8_t> bytes = tools::build_pack(*scene);
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), bytes.size());
  runtime::AssetPack pack;
  ASSERT_EQ(pack.open(words.data(), bytes.size()), runtime::PackError::kOk);
  runtime::RuntimeConfig c = firmware::sequence_config(pack, runtime::OutputMode::kFrame);
  c.max_meshlets = 2 * pack.mesh(0).record->meshlet_count;
  std::vector<uint64_t> memory((runtime::Renderer::memory_bytes(c, pack) + 7) / 8);
  runtime::Renderer r;
  ASSERT_EQ(r.init(c, pack, memory.data(), memory.size() * 8), runtime::InitError::kOk);
  runtime::AnimationFrame f;
  runtime::animation_frame(pack, c.width, c.height, 4, &f);
  const runtime::Instance sphere = f.instances[0];
  const auto draw = [&](std::vector<runtime::Instance> instances) {
    runtime::FrameInput in = f.input;
    in.instances = instances.data();
    in.instance_count = uint32_t(instances.size());
    std::vector<uint8_t> fb(size_t(c.width) * c.height * 2);
    EXPECT_EQ(r.render(in, fb.data(), c.width * 2).status, runtime::FrameStatus::kOk);
    return fb;
  };
  runtime::Instance paint = sphere, gold = sphere;
  paint.material = 0;
  gold.material = 1;
  const std::vector<uint8_t> painted = draw({paint}), gilded = draw({gold});
  ASSERT_NE(painted, gilded);
  EXPECT_EQ(draw({paint, gold}), painted);
  EXPECT_EQ(draw({gold, paint}), gilded);
}

}  // namespace
}  // namespace spectrast::test
