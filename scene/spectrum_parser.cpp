#include "scene/spectrum_parser.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace spectrast::scene {

std::string SpectrumParser::resolve(const std::string& relative) const {
  if (!relative.empty() && relative[0] == '/') return relative;
  return base_dir_.empty() ? relative : base_dir_ + "/" + relative;
}

spectral::Spectrum SpectrumParser::table(std::vector<double> nm, std::vector<double> value,
                                         const std::string& path, const std::string& name) const {
  platform::TabulatedSpectrum& t = scene_.tables.emplace_back();
  t.name = name;
  t.nm = std::move(nm);
  t.value = std::move(value);
  uint32_t where = 0;
  const spectral::TableError e = spectral::validate_table(t.view(), &where);
  if (e != spectral::TableError::kOk) {
    r_.fail(path, std::string(spectral::to_string(e)) + " (at entry " + std::to_string(where) +
                      ": " + std::to_string(t.nm.size() > where ? t.nm[where] : 0) + " nm, value " +
                      std::to_string(t.value.size() > where ? t.value[where] : 0) + ")");
  }
  return spectral::Spectrum::table(t.view());
}

spectral::Spectrum SpectrumParser::from_file(const std::string& file,
                                             const std::string& path) const {
  const std::string resolved = resolve(file);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(resolved, ec))
    r_.fail(path, "cannot open spectrum file " + resolved + " (not a regular file)");
  if (std::filesystem::file_size(resolved, ec) > (64u << 20))
    r_.fail(path, resolved + ": larger than 64 MiB");
  std::ifstream in(resolved, std::ios::binary);
  if (!in) r_.fail(path, "cannot open spectrum file " + resolved);
  std::ostringstream text;
  text << in.rdbuf();
  return from_text(text.str(), resolved, path);
}

spectral::Spectrum SpectrumParser::from_text(const std::string& text, const std::string& resolved,
                                             const std::string& path) const {
  const std::string first = text.substr(0, text.find('\n'));
  if (first.find("SPECT") != std::string::npos || first.find("CMF") != std::string::npos) {
    std::vector<platform::TabulatedSpectrum> sets;
    const std::string e = platform::load_cgats_spectra_from_memory(text, resolved, &sets);
    if (!e.empty()) r_.fail(path, e);
    if (sets.empty()) r_.fail(path, resolved + ": no spectral data");
    return table(sets[0].nm, sets[0].value, path, resolved);
  }
  std::vector<double> nm, value;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double a, b;
    if (!(fields >> a >> b)) {
      if (nm.empty() && number == 1) continue;  // a header row
      r_.fail(path,
              resolved + ":" + std::to_string(number) + ": expected two numbers, nm and value");
    }
    if (!std::isfinite(a) || !std::isfinite(b)) {
      r_.fail(path, resolved + ":" + std::to_string(number) + ": values must be finite");
    }
    nm.push_back(a);
    value.push_back(b);
  }
  return table(std::move(nm), std::move(value), path + " (" + resolved + ")", resolved);
}

double SpectrumParser::peak(const spectral::Spectrum& s, double* at_nm) {
  double best = -1;
  for (int nm = 360; nm <= 830; ++nm) {
    const double v = s.at(nm);
    if (v > best) best = v, *at_nm = nm;
  }
  return best;
}

double SpectrumParser::unit_scale(const Json& j, const std::string& path) const {
  if (!j.contains("unit")) return 1.0;
  return r_.choice(j["unit"], child(path, "unit"), {"fraction", "percent"}) == "percent" ? 0.01
                                                                                         : 1.0;
}

spectral::Spectrum SpectrumParser::parse(const Json& j, const std::string& path,
                                         SpectrumUse use) const {
  const spectral::Spectrum s = parse_any(j, path, use);
  if (use == SpectrumUse::kReflectance) {
    double nm = 0;
    const double top = peak(s, &nm);
    if (top > 1 + 1e-9) {
      char what[160];
      std::snprintf(what, sizeof what,
                    "a reflectance must lie in [0, 1], but this one reaches %.4g at %.0f nm%s", top,
                    nm, j.is_object() ? " (a table in percent takes \"unit\": \"percent\")" : "");
      r_.fail(path, what);
    }
  }
  return s;
}

spectral::Spectrum SpectrumParser::parse_any(const Json& j, const std::string& path,
                                             SpectrumUse use) const {
  if (j.is_number()) {
    const double v = r_.number(j, path);
    if (v < 0) r_.fail(path, "a spectrum must not be negative");
    return spectral::Spectrum::constant(v);
  }
  if (j.is_string()) {
    const std::string name = j.get<std::string>();
    if (const auto* t = lib_.find(name)) return spectral::Spectrum::table(t->view());
    std::vector<std::string> names = lib_.names();
    const std::string guess = nearest(name, names);
    r_.fail(path, "unknown spectrum \"" + name + "\"" +
                      (guess.empty() ? "" : " (did you mean \"" + guess + "\"?)") +
                      "; names are CIE-A, CIE-C, CIE-D50 ... CIE-F12, CIE-TCS01 ... CIE-TCS15");
  }
  r_.expect_object(j, path);
  if (is_rgb(j)) return from_rgb(j, path, use);
  if (j.contains("blackbody")) {
    r_.expect_keys(j, path, {"blackbody"});
    return spectral::Spectrum::blackbody(
        r_.number_in(j["blackbody"], child(path, "blackbody"), 100, 1e6));
  }
  if (j.contains("gaussian")) {
    r_.expect_keys(j, path, {"gaussian"});
    const std::string p = child(path, "gaussian");
    r_.expect_keys(j["gaussian"], p, {"center_nm", "fwhm_nm"});
    if (!j["gaussian"].contains("center_nm") || !j["gaussian"].contains("fwhm_nm")) {
      r_.fail(p, "expected center_nm and fwhm_nm");
    }
    const double c = r_.number_in(j["gaussian"]["center_nm"], child(p, "center_nm"), 300, 900);
    const double w = r_.number(j["gaussian"]["fwhm_nm"], child(p, "fwhm_nm"));
    if (!(w > 0))
      r_.fail(child(p, "fwhm_nm"), "expected a width above 0 (a zero width is a {\"line\"})");
    return spectral::Spectrum::gaussian(c, w);
  }
  if (j.contains("line") || j.contains("lines")) {
    if (use != SpectrumUse::kLight)
      r_.fail(path, "lines are light spectra; a surface needs a continuous spectrum");
    r_.expect_keys(j, path, {"line", "lines"});
    std::vector<spectral::Line>& lines = scene_.lines.emplace_back();
    auto one = [&](const Json& l, const std::string& p) {
      r_.expect_keys(l, p, {"nm", "power"});
      if (!l.contains("nm")) r_.fail(p, "expected nm");
      const double nm = r_.number_in(l["nm"], child(p, "nm"), 300, 900);
      const double power =
          l.contains("power") ? r_.number_in(l["power"], child(p, "power"), 0, 1e30) : 1.0;
      lines.push_back({nm, power});
    };
    if (j.contains("line")) one(j["line"], child(path, "line"));
    if (j.contains("lines")) {
      if (!j["lines"].is_array()) r_.fail(child(path, "lines"), "expected an array");
      for (size_t i = 0; i < j["lines"].size(); ++i)
        one(j["lines"][i], child(child(path, "lines"), i));
    }
    return spectral::Spectrum::lines({lines.data(), uint32_t(lines.size())});
  }
  if (j.contains("nm") || j.contains("value")) {
    r_.expect_keys(j, path, {"nm", "value", "unit"});
    if (!j.contains("nm") || !j.contains("value") || !j["nm"].is_array() ||
        !j["value"].is_array()) {
      r_.fail(path, "a table needs arrays \"nm\" and \"value\"");
    }
    if (j["nm"].size() != j["value"].size()) {
      r_.fail(path, "\"nm\" has " + std::to_string(j["nm"].size()) + " entries but \"value\" has " +
                        std::to_string(j["value"].size()));
    }
    std::vector<double> nm, value;
    for (size_t i = 0; i < j["nm"].size(); ++i) {
      nm.push_back(r_.number(j["nm"][i], child(child(path, "nm"), i)));
      value.push_back(r_.number(j["value"][i], child(child(path, "value"), i)));
    }
    return table(std::move(nm), std::move(value), path, path).scaled(unit_scale(j, path));
  }
  if (j.contains("file")) {
    r_.expect_keys(j, path, {"file", "unit"});
    return from_file(r_.string(j["file"], child(path, "file")), child(path, "file"))
        .scaled(unit_scale(j, path));
  }
  r_.fail(path,
          "expected a spectrum: a number, a name, {\"blackbody\"}, {\"gaussian\"}, {\"line\"}, "
          "{\"nm\", \"value\"}, {\"file\"} or a colour {\"srgb\" | \"rec2020\" | \"display_p3\": "
          "[r, g, b]}");
}

}  // namespace spectrast::scene
