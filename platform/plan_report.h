// The frame plan in words: what each material runs and what was left out (`--explain`).
#pragma once

#include <string>
#include <vector>

#include "spectral/frame_plan.h"

namespace spectrast::platform {

std::string explain_plan(const spectral::FramePlan& plan,
                         const std::vector<std::string>& material_names);

const char* to_string(spectral::Model model);
const char* to_string(spectral::SpecularKind kind);

}  // namespace spectrast::platform
