// The RGB-to-spectrum tables of the colour spaces a scene names (spectral/rgb_uplift.h),
// computed at build time by tools/gen_rgb_uplift.cpp and linked in as its bytes.
#pragma once

#include "spectral/color_space.h"
#include "spectral/rgb_uplift.h"

// sRGB, Rec.2020, Display P3, in that order.
extern "C" const spectrast::spectral::UpliftTable spectrast_uplift_tables[3];

namespace spectrast::scene {

// The table of `space` (kSrgb, kRec2020 or kDisplayP3: the same address), or null.
inline const spectral::UpliftTable* uplift_table(const spectral::RgbColorSpace& space) {
  if (&space == &spectral::kSrgb) return &spectrast_uplift_tables[0];
  if (&space == &spectral::kRec2020) return &spectrast_uplift_tables[1];
  if (&space == &spectral::kDisplayP3) return &spectrast_uplift_tables[2];
  return nullptr;
}

}  // namespace spectrast::scene
