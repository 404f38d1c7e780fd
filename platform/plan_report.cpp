#include "platform/plan_report.h"

#include <sstream>

namespace spectrast::platform {

const char* to_string(spectral::Model model) {
  switch (model) {
    case spectral::Model::kLambert:
      return "lambert";
    case spectral::Model::kPhong:
      return "phong";
    case spectral::Model::kBlinn:
      return "blinn";
  }
  return "?";
}

const char* to_string(spectral::SpecularKind kind) {
  switch (kind) {
    case spectral::SpecularKind::kNone:
      return "none";
    case spectral::SpecularKind::kConstant:
      return "constant";
    case spectral::SpecularKind::kSchlick:
      return "schlick";
    case spectral::SpecularKind::kDielectric:
      return "dielectric";
    case spectral::SpecularKind::kConductor:
      return "conductor";
  }
  return "?";
}

std::string explain_plan(const spectral::FramePlan& plan, const std::vector<std::string>& names) {
  std::ostringstream out;
  const spectral::ModeSpec& m = plan.mode();
  out << "frame plan: ";
  switch (m.mode) {
    case spectral::Mode::kReference:
      out << "reference (double, native 5 nm grid)";
      break;
    case spectral::Mode::kSampled:
      out << "sampled:" << m.bands << " (float, " << m.lo_nm << "-" << m.hi_nm << " nm)";
      break;
    case spectral::Mode::kBaked:
      out << "baked (float, sums over wavelength done before the frame)";
      break;
  }
  out << "\n  spectral samples shaded: " << plan.sample_count() << " (" << plan.line_count()
      << " explicit line wavelengths)";
  if (plan.samples_left_out() > 0) {
    out << "; left out " << plan.samples_left_out() << " where no light has power";
  }
  bool bands_baked = m.mode == spectral::Mode::kSampled && plan.material_count() > 0;
  for (uint32_t i = 0; i < plan.material_count(); ++i)
    bands_baked = bands_baked && plan.decision(i).band_sums_baked;
  if (m.mode == spectral::Mode::kBaked || bands_baked) out << "; no per-sample loop in the frame";
  out << "\n";
  for (uint32_t i = 0; i < plan.material_count(); ++i) {
    const spectral::MaterialDecision& d = plan.decision(i);
    out << "  material " << (i < names.size() ? names[i] : std::to_string(i)) << ": ";
    if (d.general) {
      out << "general kernel (--no-specialize): every term computed\n";
      continue;
    }
    out << to_string(d.kernel_model);
    if (d.kernel_specular != spectral::SpecularKind::kNone) {
      out << " + " << to_string(d.kernel_specular) << " k_s";
      if (m.mode == spectral::Mode::kBaked || d.band_sums_baked) {
        out << (d.kernel_specular == spectral::SpecularKind::kConstant
                    ? " (3 coefficients per light)"
                    : " (table of " + std::to_string(spectral::kBakedTableSize) +
                          " over cos(phi_in) per light)");
      }
    }
    if (d.band_sums_baked) out << "; the bands' sums done before the frame (exact: no Fresnel)";
    std::vector<std::string> left_out;
    if (d.declared_model != spectral::Model::kLambert &&
        d.kernel_model == spectral::Model::kLambert) {
      left_out.push_back(std::string(to_string(d.declared_model)) + " specular (k_s = 0)");
    }
    if (!d.diffuse) left_out.push_back("diffuse (k_d = 0)");
    if (d.kernel_specular == spectral::SpecularKind::kConstant) left_out.push_back("Fresnel");
    if (!left_out.empty()) {
      out << "; left out:";
      for (size_t k = 0; k < left_out.size(); ++k) out << (k ? ", " : " ") << left_out[k];
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace spectrast::platform
