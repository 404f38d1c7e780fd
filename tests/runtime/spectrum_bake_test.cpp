// A light's spectrum replaced on the device (runtime/spectrum_bake.h) against the host: the
// coefficients it bakes are the host packer's for a scene lit by that spectrum, to float rounding
// and the luminance's quadrature; the frames drawn from them are the host pack's to a dither step;
// restoring the light gives the pack's frame back; what it cannot bake is refused with its code
// and draws the pack's own coefficients; a pack's spectra that are truncated, out of range or
// corrupt are refused when the pack is opened.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "apps/cli_common.h"
#include "boards/firmware/sequence.h"
#include "boards/firmware/sequence_config.h"
#include "tools/asset_packer.h"

namespace spectrast::test {
namespace {

using runtime::AssetPack;
using runtime::BakeError;
using runtime::PackError;

struct Pack {
  std::vector<uint32_t> words;
  AssetPack pack;
};

// The sequence scene packed with `light` as light 0's spectrum (null: the scene's own).
std::unique_ptr<Pack> pack_of(const spectral::Spectrum* light, bool spectra) {
  static const auto lib = apps::load_library();
  auto scene = scene::load_scene(SPECTRAST_SOURCE "/scenes/mcu-sequence.json", *lib);
  if (light != nullptr) scene->lights[0].spectrum = *light;
  tools::PackOptions o;
  o.spectra = spectra;
  const std::vector<uint8_t> bytes = tools::build_pack(*scene, o);
  auto out = std::make_unique<Pack>();
  out->words.resize(bytes.size() / 4);
  std::memcpy(out->words.data(), bytes.data(), bytes.size());
  EXPECT_EQ(out->pack.open(out->words.data(), bytes.size()), PackError::kOk);
  return out;
}

const AssetPack& spectra_pack() {
  static const std::unique_ptr<Pack> p = pack_of(nullptr, true);
  return p->pack;
}

struct Rendered {
  std::vector<uint64_t> memory;
  runtime::Renderer r;
};

std::unique_ptr<Rendered> renderer(const AssetPack& p, bool light_spectra) {
  runtime::RuntimeConfig c = firmware::sequence_config(p, runtime::OutputMode::kFrame);
  c.light_spectra = light_spectra;
  auto out = std::make_unique<Rendered>();
  out->memory.resize((runtime::Renderer::memory_bytes(c, p) + 7) / 8);
  EXPECT_EQ(out->r.init(c, p, out->memory.data(), out->memory.size() * 8), runtime::InitError::kOk);
  return out;
}

std::vector<uint16_t> frame(runtime::Renderer& r, const AssetPack& p, uint32_t i) {
  std::vector<uint16_t> fb(size_t(r.config().width) * r.config().height);
  uint64_t hash = 0;
  EXPECT_EQ(
      firmware::render_sequence_frame(r, p, i, reinterpret_cast<uint8_t*>(fb.data()), &hash).status,
      runtime::FrameStatus::kOk);
  return fb;
}

// The light's values at the pack's samples, as the host's plan samples a spectrum.
std::vector<float> values_at_samples(const AssetPack& p, const spectral::Spectrum& s) {
  std::vector<float> v;
  for (uint32_t i = 0; i < p.spectra().sample_count; ++i) {
    const runtime::SpectralSampleRecord& r = p.spectral_samples()[i];
    v.push_back(float(s.at(r.nm)));
  }
  return v;
}

// The largest difference of two coefficient sets, relative to the largest coefficient.
double relative_difference(const runtime::BakedPairRecord& a, const runtime::BakedPairRecord& b) {
  double diff = 0, peak = 0;
  const auto take = [&](int32_t x, int32_t y) {
    diff = std::max(diff, std::fabs(double(x) - double(y)));
    peak = std::max(peak, std::fabs(double(y)));
  };
  for (int c = 0; c < 3; ++c) take(a.kd[c], b.kd[c]), take(a.ks[c], b.ks[c]);
  for (int j = 0; j < spectral::kBakedTableSize; ++j)
    for (int c = 0; c < 3; ++c) take(a.table[j][c], b.table[j][c]);
  return peak > 0 ? diff / peak : diff;
}

// The largest difference of one RGB565 channel between two frames, in codes.
int largest_code_difference(const std::vector<uint16_t>& a, const std::vector<uint16_t>& b) {
  int worst = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const int d[3] = {std::abs((a[i] >> 11) - (b[i] >> 11)),
                      std::abs(((a[i] >> 5) & 63) - ((b[i] >> 5) & 63)),
                      std::abs((a[i] & 31) - (b[i] & 31))};
    worst = std::max({worst, d[0], d[1], d[2]});
  }
  return worst;
}

TEST(SpectrumBake, IsTheHostsBakeOfTheSameSpectrum) {
  const auto lib = apps::load_library();
  const spectral::Spectrum lights[] = {
      spectral::Spectrum::table(lib->find("CIE-A")->view()),
      spectral::Spectrum::table(lib->find("CIE-F11")->view()),  // a fluorescent's peaks
      spectral::Spectrum::blackbody(2700),
      spectral::Spectrum::table(lib->find("CIE-D65")->view()),  // the pack's own
  };
  const AssetPack& device = spectra_pack();
  auto r = renderer(device, true);
  for (const spectral::Spectrum& light : lights) {
    const auto host = pack_of(&light, false);
    const std::vector<float> v = values_at_samples(device, light);
    ASSERT_EQ(r->r.set_light_spectrum(0, v.data(), uint32_t(v.size())), BakeError::kOk);
    for (uint32_t m = 0; m < device.material_count(); ++m) {
      // Sums of 95 float products (a relative 95 x 2^-24 at most), against the host's in double.
      EXPECT_LT(relative_difference(r->r.light_pair(m, 0), host->pack.pairs(m)[0]), 6e-6) << m;
    }
    auto h = renderer(host->pack, false);
    for (const uint32_t i : {0u, 13u})
      EXPECT_LE(largest_code_difference(frame(r->r, device, i), frame(h->r, host->pack, i)), 1)
          << i;
  }
}

TEST(SpectrumBake, RestoringTheLightDrawsThePacksFrame) {
  const AssetPack& p = spectra_pack();
  auto plain = renderer(p, false);
  auto r = renderer(p, true);
  const std::vector<uint16_t> packed = frame(plain->r, p, 5);
  std::vector<float> warm(p.spectra().sample_count);
  firmware::rebake_spectrum(p, warm.data());
  ASSERT_EQ(r->r.set_light_spectrum(0, warm.data(), uint32_t(warm.size())), BakeError::kOk);
  EXPECT_NE(frame(r->r, p, 5), packed);
  r->r.restore_light_spectrum(0);
  EXPECT_EQ(frame(r->r, p, 5), packed);
  for (uint32_t m = 0; m < p.material_count(); ++m)
    EXPECT_EQ(&r->r.light_pair(m, 0), &p.pairs(m)[0]);
}

TEST(SpectrumBake, RefusesWhatItCannotBakeAndKeepsThePacksLight) {
  const AssetPack& p = spectra_pack();
  const uint32_t n = p.spectra().sample_count;
  std::vector<float> warm(n);
  firmware::rebake_spectrum(p, warm.data());
  auto plain = renderer(p, false);
  EXPECT_EQ(plain->r.set_light_spectrum(0, warm.data(), n), BakeError::kNotReserved);
  auto r = renderer(p, true);
  const std::vector<uint16_t> packed = frame(r->r, p, 0);
  EXPECT_EQ(r->r.set_light_spectrum(1, warm.data(), n), BakeError::kLight);
  EXPECT_EQ(r->r.set_light_spectrum(0, warm.data(), n - 1), BakeError::kSampleCount);
  EXPECT_EQ(r->r.set_light_spectrum(0, nullptr, n), BakeError::kSampleCount);
  for (const float bad :
       {-1.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    std::vector<float> v = warm;
    v[n / 2] = bad;
    EXPECT_EQ(r->r.set_light_spectrum(0, v.data(), n), BakeError::kValue) << bad;
  }
  std::vector<float> dark(n, 0.0f);
  EXPECT_EQ(r->r.set_light_spectrum(0, dark.data(), n), BakeError::kDark);
  // All the light at the shortest wavelength, where the eye barely sees it: scaled to the
  // light's luminance, its blue passes Q8.24's 128.
  std::vector<float> violet(n, 0.0f);
  violet[0] = 1.0f;
  ASSERT_LT(p.spectral_samples()[0].nm, 390.0f);
  ASSERT_EQ(r->r.set_light_spectrum(0, warm.data(), n), BakeError::kOk);
  EXPECT_EQ(r->r.set_light_spectrum(0, violet.data(), n), BakeError::kRange);
  // A refused spectrum leaves the pack's coefficients, never a partial bake.
  for (uint32_t m = 0; m < p.material_count(); ++m)
    EXPECT_EQ(&r->r.light_pair(m, 0), &p.pairs(m)[0]);
  EXPECT_EQ(frame(r->r, p, 0), packed);
}

TEST(SpectrumBake, NeedsAPackWithSpectraAndItsExactMemory) {
  const auto without = pack_of(nullptr, false);
  EXPECT_FALSE(without->pack.has_spectra());
  runtime::RuntimeConfig c = firmware::sequence_config(without->pack, runtime::OutputMode::kStrips);
  c.light_spectra = true;
  std::vector<uint64_t> m(1 << 16);
  runtime::Renderer r;
  EXPECT_EQ(r.init(c, without->pack, m.data(), m.size() * 8), runtime::InitError::kNoSpectra);

  const AssetPack& p = spectra_pack();
  runtime::RuntimeConfig plain = firmware::sequence_config(p, runtime::OutputMode::kStrips);
  c = plain;
  c.light_spectra = true;
  const size_t n = runtime::Renderer::memory_bytes(c, p);
  // One pair a (material, light) and a flag a light.
  EXPECT_EQ(n, runtime::Renderer::memory_bytes(plain, p) +
                   p.material_count() * p.light_count() * sizeof(runtime::BakedPairRecord) +
                   p.light_count());
  EXPECT_EQ(r.init(c, p, m.data(), n - 1), runtime::InitError::kMemoryTooSmall);
  EXPECT_EQ(r.init(c, p, m.data(), n), runtime::InitError::kOk);
}

// The pack's bytes with `edit` applied to its spectra and the checksum made right again, opened.
template <class Edit>
PackError open_edited(Edit edit) {
  const auto source = pack_of(nullptr, true);
  std::vector<uint32_t> w = source->words;
  auto* h = reinterpret_cast<runtime::PackHeader*>(w.data());
  auto* bytes = reinterpret_cast<uint8_t*>(w.data());
  edit(*h, bytes);
  h->checksum = runtime::fnv1a32(runtime::kFnv32Offset, bytes + sizeof *h,
                                 h->total_bytes - uint32_t(sizeof *h));
  AssetPack p;
  return p.open(w.data(), w.size() * 4);
}

TEST(SpectrumBake, BadSpectraInAPackAreRefusedWhenItOpens) {
  using H = runtime::PackHeader;
  const auto spectra = [](H& h, uint8_t* b) {
    return reinterpret_cast<runtime::SpectraRecord*>(b + h.spectra);
  };
  const auto sample = [&](H& h, uint8_t* b, uint32_t i) {
    return reinterpret_cast<runtime::SpectralSampleRecord*>(b + spectra(h, b)->samples) + i;
  };
  const auto material = [&](H& h, uint8_t* b, uint32_t m) {
    return reinterpret_cast<runtime::MaterialSpectraRecord*>(b + spectra(h, b)->materials) + m;
  };
  EXPECT_EQ(open_edited([](H&, uint8_t*) {}), PackError::kOk);
  EXPECT_EQ(open_edited([](H& h, uint8_t*) { h.spectra = h.total_bytes; }), PackError::kLayout);
  EXPECT_EQ(open_edited([](H& h, uint8_t*) { h.spectra = 2; }), PackError::kLayout);
  EXPECT_EQ(open_edited([&](H& h, uint8_t* b) { spectra(h, b)->sample_count = 0; }),
            PackError::kValueRange);
  EXPECT_EQ(open_edited([&](H& h, uint8_t* b) { spectra(h, b)->sample_count = 1000; }),
            PackError::kValueRange);
  EXPECT_EQ(open_edited([&](H& h, uint8_t* b) { spectra(h, b)->irradiance = h.total_bytes - 2; }),
            PackError::kLayout);
  EXPECT_EQ(open_edited([&](H& h, uint8_t* b) { sample(h, b, 3)->kind = 1; }),  // a band
            PackError::kValueRange);
  EXPECT_EQ(open_edited([&](H& h, uint8_t* b) {
              sample(h, b, 7)->to_display[2] = std::numeric_limits<float>::infinity();
            }),
            PackError::kValueRange);
  // One material has a constant k_s (paint), the other a Fresnel table (gold).
  const AssetPack& p = spectra_pack();
  const uint32_t table =
      p.material(0).specular == uint32_t(spectral::BakedSpecular::kTable) ? 0 : 1;
  const uint32_t constant = 1 - table;
  ASSERT_EQ(p.material(table).specular, uint32_t(spectral::BakedSpecular::kTable));
  ASSERT_EQ(p.material(constant).specular, uint32_t(spectral::BakedSpecular::kConstant));
  EXPECT_EQ(open_edited([&](H& h, uint8_t* b) {
              material(h, b, constant)->fresnel = material(h, b, table)->fresnel;
            }),
            PackError::kLayout);
  EXPECT_EQ(open_edited([&](H& h, uint8_t* b) { material(h, b, table)->fresnel = 0; }),
            PackError::kLayout);
  EXPECT_EQ(
      open_edited([&](H& h, uint8_t* b) { material(h, b, table)->fresnel = h.total_bytes - 400; }),
      PackError::kLayout);
  EXPECT_EQ(open_edited([&](H& h, uint8_t* b) {
              reinterpret_cast<float*>(b + material(h, b, 0)->kd)[10] =
                  std::numeric_limits<float>::quiet_NaN();
            }),
            PackError::kValueRange);
}

}  // namespace
}  // namespace spectrast::test
