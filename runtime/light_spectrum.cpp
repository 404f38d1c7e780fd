// Renderer's light spectra (renderer.h set_light_spectrum): a light's pairs re-baked on the device
// into the renderer's memory, and the pairs a frame takes.
#include "runtime/renderer.h"

namespace spectrast::runtime {

BakeError Renderer::set_light_spectrum(uint32_t light, const float* values, uint32_t count) {
  if (pack_ == nullptr) return BakeError::kNoSpectra;
  if (rebaked_ == nullptr) return BakeError::kNotReserved;
  if (light >= pack_->light_count()) return BakeError::kLight;
  spectrum_replaced_[light] = 0;
  BakedPairRecord* pairs = rebaked_ + size_t{light} * pack_->material_count();
  const BakeError e = bake_light_spectrum(*pack_, light, values, count, pairs);
  spectrum_replaced_[light] = e == BakeError::kOk ? 1 : 0;
  return e;
}

void Renderer::restore_light_spectrum(uint32_t light) {
  if (rebaked_ != nullptr && pack_ != nullptr && light < pack_->light_count())
    spectrum_replaced_[light] = 0;
}

const BakedPairRecord& Renderer::light_pair(uint32_t material, uint32_t light) const {
  if (rebaked_ != nullptr && spectrum_replaced_[light] != 0)
    return rebaked_[size_t{light} * pack_->material_count() + material];
  return pack_->pairs(material)[light];
}

}  // namespace spectrast::runtime
