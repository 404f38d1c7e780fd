// CIEDE2000 between two XYZ colours, through lcms2 (cmsXYZ2Lab, cmsCIE2000DeltaE).
#pragma once

#include "spectral/observer.h"

namespace spectrast::platform {

// white: the reference white of the Lab conversion, in the same units as a and b.
double delta_e2000(const spectral::Xyz& a, const spectral::Xyz& b, const spectral::Xyz& white);

}  // namespace spectrast::platform
