#include "platform/color_difference.h"

#include <lcms2.h>

namespace spectrast::platform {

double delta_e2000(const spectral::Xyz& a, const spectral::Xyz& b, const spectral::Xyz& white) {
  const cmsCIEXYZ w{white.x, white.y, white.z}, xa{a.x, a.y, a.z}, xb{b.x, b.y, b.z};
  cmsCIELab la, lb;
  cmsXYZ2Lab(&w, &la, &xa);
  cmsXYZ2Lab(&w, &lb, &xb);
  return cmsCIE2000DeltaE(&la, &lb, 1, 1, 1);
}

}  // namespace spectrast::platform
