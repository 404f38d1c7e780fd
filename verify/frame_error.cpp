#include "verify/frame_error.h"

#include <algorithm>
#include <cmath>

#include "platform/color_difference.h"

namespace spectrast::verify {

FrameError frame_error(const scene::Scene& scene, const scene::Frame& f, const scene::Frame& ref) {
  const spectral::Xyz w0 = scene.scene_white();
  double y = 0;
  for (const spectral::Light& l : scene.lights) y += l.irradiance;
  const spectral::Xyz white =
      w0.y > 0 ? spectral::Xyz{w0.x / w0.y * y, y, w0.z / w0.y * y} : spectral::Xyz{0.95, 1, 1.09};
  std::vector<double> des;
  double diff = 0, total = 0;
  const size_t n = size_t(f.width) * f.height;
  for (size_t i = 0; i < n; ++i) {
    if (f.primid[i] == scene::kNoPrimitive && ref.primid[i] == scene::kNoPrimitive) continue;
    const spectral::Xyz a{f.xyz[3 * i], f.xyz[3 * i + 1], f.xyz[3 * i + 2]};
    const spectral::Xyz b{ref.xyz[3 * i], ref.xyz[3 * i + 1], ref.xyz[3 * i + 2]};
    des.push_back(platform::delta_e2000(a, b, white));
    diff += std::fabs(a.x - b.x) + std::fabs(a.y - b.y) + std::fabs(a.z - b.z);
    total += std::fabs(b.x) + std::fabs(b.y) + std::fabs(b.z);
  }
  FrameError e;
  e.pixels = des.size();
  if (des.empty()) return e;
  double sum = 0;
  for (double d : des) sum += d;
  e.mean_de = sum / double(des.size());
  std::sort(des.begin(), des.end());
  e.p95_de = des[std::min(des.size() - 1, size_t(0.95 * double(des.size())))];
  e.max_de = des.back();
  e.xyz_rel = total > 0 ? diff / total : 0;
  return e;
}

}  // namespace spectrast::verify
