#include "platform/spectral_data.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <lcms2.h>

#include "platform/install_paths.h"

namespace spectrast::platform {
namespace {

thread_local std::string g_lcms_error;

void capture_lcms_error(cmsContext, cmsUInt32Number, const char* text) {
  g_lcms_error = text;
}

std::string stem_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.find_last_of('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

}  // namespace

std::string read_cgats(cmsHANDLE it8, const std::string& path, std::vector<TabulatedSpectrum>* out);

std::string load_cgats_spectra(const std::string& path, std::vector<TabulatedSpectrum>* out) {
  cmsSetLogErrorHandler(capture_lcms_error);
  g_lcms_error.clear();
  return read_cgats(cmsIT8LoadFromFile(nullptr, path.c_str()), path, out);
}

std::string load_cgats_spectra_from_memory(const std::string& bytes, const std::string& name,
                                           std::vector<TabulatedSpectrum>* out) {
  cmsSetLogErrorHandler(capture_lcms_error);
  g_lcms_error.clear();
  if (bytes.empty()) return name + ": empty file";
  return read_cgats(cmsIT8LoadFromMem(nullptr, bytes.data(), cmsUInt32Number(bytes.size())), name,
                    out);
}

std::string read_cgats(cmsHANDLE it8, const std::string& path,
                       std::vector<TabulatedSpectrum>* out) {
  if (it8 == nullptr) {
    return path + ": not a readable CGATS file" + (g_lcms_error.empty() ? "" : ": " + g_lcms_error);
  }
  struct Closer {
    cmsHANDLE h;
    ~Closer() { cmsIT8Free(h); }
  } closer{it8};
  const char* start_text = cmsIT8GetProperty(it8, "SPECTRAL_START_NM");
  const char* end_text = cmsIT8GetProperty(it8, "SPECTRAL_END_NM");
  const char* bands_text = cmsIT8GetProperty(it8, "SPECTRAL_BANDS");
  if (start_text == nullptr || end_text == nullptr || bands_text == nullptr) {
    return path + ": missing SPECTRAL_START_NM, SPECTRAL_END_NM or SPECTRAL_BANDS";
  }
  const double start = cmsIT8GetPropertyDbl(it8, "SPECTRAL_START_NM");
  const double end = cmsIT8GetPropertyDbl(it8, "SPECTRAL_END_NM");
  const double bands_value = cmsIT8GetPropertyDbl(it8, "SPECTRAL_BANDS");
  // Range checks before any conversion to int (out of range it would be undefined).
  if (!std::isfinite(start) || !std::isfinite(end) || !(end > start) || !(bands_value >= 2) ||
      !(bands_value <= 100000)) {
    return path +
           ": SPECTRAL_START_NM, SPECTRAL_END_NM and SPECTRAL_BANDS must describe a grid of 2 to "
           "100000 increasing wavelengths";
  }
  const int bands = int(bands_value);
  char** fields = nullptr;
  const int field_count = cmsIT8EnumDataFormat(it8, &fields);
  int first_spec = -1, id_col = -1;
  for (int f = 0; f < field_count && fields != nullptr; ++f) {
    // A DATA_FORMAT shorter than NUMBER_OF_FIELDS leaves null names (found by fuzzing).
    if (fields[f] == nullptr)
      return path + ": field " + std::to_string(f + 1) + " of the data format has no name";
    const std::string name = fields[f];
    if (name == "SAMPLE_ID" || name == "SAMPLE_NAME") id_col = f;
    if (first_spec < 0 && name.rfind("SPEC_", 0) == 0) first_spec = f;
  }
  if (first_spec < 0 || first_spec + bands > field_count) {
    return path + ": expected " + std::to_string(bands) + " SPEC_ fields";
  }
  const double sets_value = cmsIT8GetPropertyDbl(it8, "NUMBER_OF_SETS");
  if (!(sets_value >= 0) || !(sets_value <= 100000))
    return path + ": NUMBER_OF_SETS must be 0 to 100000";
  const int sets = int(sets_value);
  const char* display = cmsIT8GetProperty(it8, "DISPLAY");
  for (int row = 0; row < sets; ++row) {
    TabulatedSpectrum s;
    if (id_col >= 0) {
      const char* id = cmsIT8GetDataRowCol(it8, row, id_col);
      if (id == nullptr) return path + ": set " + std::to_string(row + 1) + " is missing";
      s.name = id;
    } else {
      s.name =
          sets == 1 ? stem_of(path) : (display ? display : stem_of(path)) + std::to_string(row);
    }
    for (int b = 0; b < bands; ++b) {
      const double nm = start + (end - start) * b / (bands - 1);
      const double v = cmsIT8GetDataRowColDbl(it8, row, first_spec + b);
      if (!std::isfinite(v)) {
        return path + ": set " + std::to_string(row + 1) + ", band " + std::to_string(b + 1) +
               ": value is not a finite number";
      }
      s.nm.push_back(nm);
      s.value.push_back(v);
    }
    out->push_back(std::move(s));
  }
  return {};
}

std::string load_metal_csv(const std::string& path, MetalConstants* out) {
  std::ifstream in(path);
  if (!in) return path + ": cannot open";
  std::string line;
  int number = 0;
  out->n.name = stem_of(path) + ".n";
  out->k.name = stem_of(path) + ".k";
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    if (number == 1 && line.find("wavelength") != std::string::npos) continue;
    std::istringstream fields(line);
    double nm, n, k;
    char c1, c2;
    if (!(fields >> nm >> c1 >> n >> c2 >> k) || c1 != ',' || c2 != ',') {
      return path + ":" + std::to_string(number) + ": expected wavelength_nm,n,k";
    }
    if (!std::isfinite(nm) || !std::isfinite(n) || !std::isfinite(k) || n <= 0 || k < 0) {
      return path + ":" + std::to_string(number) + ": n must be positive and k non-negative";
    }
    if (!out->n.nm.empty() && nm <= out->n.nm.back()) {
      return path + ":" + std::to_string(number) + ": wavelengths must increase";
    }
    out->n.nm.push_back(nm);
    out->n.value.push_back(n);
    out->k.nm.push_back(nm);
    out->k.value.push_back(k);
  }
  if (out->n.nm.size() < 2) return path + ": fewer than two rows";
  return {};
}

std::unique_ptr<SpectralLibrary> SpectralLibrary::load(const std::string& colord_dir,
                                                       const std::string& metals_dir,
                                                       std::string* error) {
  auto lib = std::make_unique<SpectralLibrary>();
  const std::string cmf_path = colord_dir + "/cmf/CIE1931-2deg-XYZ.cmf";
  if (std::string e = load_cgats_spectra(cmf_path, &lib->cmf_); !e.empty()) {
    *error = e + " (install Debian's colord-data: scripts/bootstrap.sh)";
    return nullptr;
  }
  if (lib->cmf_.size() != 3) {
    *error = cmf_path + ": expected 3 sets (x, y, z), found " + std::to_string(lib->cmf_.size());
    return nullptr;
  }
  lib->observer_.xbar = lib->cmf_[0].view();
  lib->observer_.ybar = lib->cmf_[1].view();
  lib->observer_.zbar = lib->cmf_[2].view();
  lib->observer_.step_nm = lib->cmf_[0].nm[1] - lib->cmf_[0].nm[0];

  const char* illuminants[] = {"A",  "C",  "D50", "D55", "D65", "D93", "E",   "F1",  "F2", "F3",
                               "F4", "F5", "F6",  "F7",  "F8",  "F9",  "F10", "F11", "F12"};
  for (const char* id : illuminants) {
    std::vector<TabulatedSpectrum> sets;
    const std::string path = colord_dir + "/illuminant/CIE-" + id + ".sp";
    if (std::string e = load_cgats_spectra(path, &sets); !e.empty() || sets.size() != 1) {
      *error = e.empty() ? path + ": expected one spectrum" : e;
      return nullptr;
    }
    sets[0].name = std::string("CIE-") + id;
    lib->spectra_[sets[0].name] = std::move(sets[0]);
  }
  std::vector<TabulatedSpectrum> tcs;
  const std::string tcs_path = colord_dir + "/ref/CIE-TCS.sp";
  if (std::string e = load_cgats_spectra(tcs_path, &tcs); !e.empty()) {
    *error = e;
    return nullptr;
  }
  for (TabulatedSpectrum& s : tcs) {
    s.name = "CIE-" + s.name;  // TCS01 -> CIE-TCS01
    lib->spectra_[s.name] = std::move(s);
  }
  for (const char* symbol : {"Au", "Ag", "Cu", "Al"}) {
    MetalConstants m;
    if (std::string e = load_metal_csv(metals_dir + "/" + symbol + ".csv", &m); !e.empty()) {
      *error = e;
      return nullptr;
    }
    lib->metals_[symbol] = std::move(m);
  }
  return lib;
}

const TabulatedSpectrum* SpectralLibrary::find(const std::string& name) const {
  const auto it = spectra_.find(name);
  return it == spectra_.end() ? nullptr : &it->second;
}

const MetalConstants* SpectralLibrary::metal(const std::string& symbol) const {
  const auto it = metals_.find(symbol);
  return it == metals_.end() ? nullptr : &it->second;
}

std::vector<std::string> SpectralLibrary::names() const {
  std::vector<std::string> out;
  for (const auto& [name, s] : spectra_) out.push_back(name);
  return out;
}

std::string default_metals_dir() {
  return data_dir() + "/data/metals";
}

}  // namespace spectrast::platform
