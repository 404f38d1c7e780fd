#include "scene/light_parser.h"

#include <cmath>

#include <glm/glm.hpp>
#include <glm/trigonometric.hpp>

namespace spectrast::scene {
namespace {

class LightParser {
 public:
  LightParser(const JsonReader& r, const SpectrumParser& spectra, const Json& j, std::string p)
      : r_(r), spectra_(spectra), j_(j), p_(std::move(p)) {}

  void parse(std::vector<spectral::Light>* out) {
    r_.expect_object(j_, p_);
    const std::string type =
        j_.contains("type") ? r_.choice(j_["type"], child(p_, "type"),
                                        {"directional", "point", "spot", "hemisphere", "ambient"})
                            : std::string("directional");
    spectral::Light l;
    if (type == "point") {
      r_.expect_keys(j_, p_, {"type", "position", "spectrum", "irradiance"});
      l.type = spectral::LightType::kPoint;
      l.position = vector(type, "position");
    } else if (type == "spot") {
      r_.expect_keys(j_, p_,
                     {"type", "position", "direction", "inner_cone_deg", "outer_cone_deg",
                      "spectrum", "irradiance"});
      l.type = spectral::LightType::kSpot;
      l.position = vector(type, "position");
      l.direction = direction(type, "direction");
      cone(&l);
    } else if (type == "hemisphere") {
      r_.expect_keys(j_, p_, {"type", "up", "spectrum", "irradiance", "ground"});
      l.type = spectral::LightType::kDome;
      const spectral::Vec3 up = direction(type, "up");
      l.direction = {-up.x, -up.y, -up.z};
      if (j_.contains("ground")) {
        const Json& g = j_["ground"];
        const std::string gp = child(p_, "ground");
        r_.expect_object(g, gp);
        r_.expect_keys(g, gp, {"spectrum", "irradiance"});
        spectral::Light ground = l;
        ground.direction = up;
        power(g, gp, &ground);
        power(j_, p_, &l);
        out->push_back(l);
        out->push_back(ground);
        return;
      }
    } else if (type == "ambient") {
      r_.expect_keys(j_, p_, {"type", "spectrum", "irradiance"});
      // Two domes about any axis: their diffuse factors (1 + n.u) / 2 and (1 - n.u) / 2 sum to 1.
      l.type = spectral::LightType::kDome;
      l.direction = {0, 0, -1};
      power(j_, p_, &l);
      spectral::Light other = l;
      other.direction = {0, 0, 1};
      out->push_back(l);
      out->push_back(other);
      return;
    } else {
      r_.expect_keys(j_, p_, {"type", "direction", "spectrum", "irradiance"});
      l.direction = direction(type, "direction");
    }
    power(j_, p_, &l);
    out->push_back(l);
  }

 private:
  spectral::Vec3 vector(const std::string& type, const char* key) const {
    const char* article = key[0] == 'u' ? "an " : "a ";  // "an up", "a position"
    if (!j_.contains(key)) r_.fail(child(p_, key), "a " + type + " light needs " + article + key);
    const glm::vec3 v = r_.vec3(j_[key], child(p_, key));
    return {v.x, v.y, v.z};
  }
  spectral::Vec3 direction(const std::string& type, const char* key) const {
    const spectral::Vec3 v = vector(type, key);
    if (v.x == 0 && v.y == 0 && v.z == 0)
      r_.fail(child(p_, key), std::string(key) + " must not be zero");
    return v;
  }
  // The spot's half angles, in degrees, into the cosines the kernels take.
  void cone(spectral::Light* l) const {
    double inner = 0, outer = 45;  // KHR_lights_punctual's defaults
    if (j_.contains("outer_cone_deg"))
      outer = r_.number_in(j_["outer_cone_deg"], child(p_, "outer_cone_deg"), 0, 90);
    if (j_.contains("inner_cone_deg"))
      inner = r_.number_in(j_["inner_cone_deg"], child(p_, "inner_cone_deg"), 0, 90);
    if (!(inner < outer))
      r_.fail(child(p_, j_.contains("inner_cone_deg") ? "inner_cone_deg" : "outer_cone_deg"),
              "the inner cone must be narrower than the outer (inner " + std::to_string(inner) +
                  " >= outer " + std::to_string(outer) + " degrees)");
    l->cos_inner = std::cos(glm::radians(inner));
    l->cos_outer = std::cos(glm::radians(outer));
  }
  void power(const Json& j, const std::string& p, spectral::Light* l) const {
    l->spectrum = j.contains("spectrum")
                      ? spectra_.parse(j["spectrum"], child(p, "spectrum"), SpectrumUse::kLight)
                      : spectral::Spectrum::constant(1);
    if (l->spectrum.is_zero()) r_.fail(child(p, "spectrum"), "a light's spectrum must not be zero");
    if (j.contains("irradiance"))
      l->irradiance = r_.number_in(j["irradiance"], child(p, "irradiance"), 0, 1e12);
  }

  const JsonReader& r_;
  const SpectrumParser& spectra_;
  const Json& j_;
  std::string p_;
};

}  // namespace

void parse_light(const JsonReader& r, const SpectrumParser& spectra, const Json& j,
                 const std::string& p, std::vector<spectral::Light>* out) {
  LightParser(r, spectra, j, p).parse(out);
}

}  // namespace spectrast::scene
