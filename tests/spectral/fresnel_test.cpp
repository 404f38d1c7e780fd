// Fresnel reflectance against its physical identities and the metals' published figures.
#include <gtest/gtest.h>

#include <cmath>

#include "spectral/fresnel.h"
#include "tests/spectral/fixture.h"

namespace spectrast::test {
namespace {

using spectral::fresnel_conductor;
using spectral::fresnel_dielectric;
using spectral::fresnel_dielectric_sp;

double normal_incidence(double n, double k) {
  return ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
}

TEST(Fresnel, ConductorAtNormalIncidenceIsTheClosedForm) {
  for (const char* metal : {"Au", "Ag", "Cu", "Al"}) {
    const auto* m = library().metal(metal);
    for (size_t i = 0; i < m->n.nm.size(); ++i) {
      const double n = m->n.value[i], k = m->k.value[i];
      EXPECT_NEAR(fresnel_conductor(1.0, n, k), normal_incidence(n, k), 1e-14) << metal;
    }
  }
}

TEST(Fresnel, ConductorTendsToOneAtGrazing) {
  const auto* al = library().metal("Al");
  const double n = spectral::Spectrum::table(al->n.view()).at(550);
  const double k = spectral::Spectrum::table(al->k.view()).at(550);
  EXPECT_DOUBLE_EQ(fresnel_conductor(0.0, n, k), 1.0);
  double previous = 1.0;
  for (double c : {1e-9, 1e-6, 1e-3}) {
    const double r = fresnel_conductor(c, n, k);
    EXPECT_LT(r, previous);
    EXPECT_GT(r, 1.0 - 10 * c);
    previous = r;
  }
}

TEST(Fresnel, AluminiumHasItsPseudoBrewsterDip) {
  const auto* al = library().metal("Al");
  const double n = spectral::Spectrum::table(al->n.view()).at(550);
  const double k = spectral::Spectrum::table(al->k.view()).at(550);
  const double r0 = fresnel_conductor(1.0, n, k);
  const double r80 = fresnel_conductor(std::cos(80.0 * M_PI / 180), n, k);
  EXPECT_LT(r80, r0);
  EXPECT_NEAR(r0, 0.92, 0.01);   // SOURCES.md: about 0.92
  EXPECT_NEAR(r80, 0.87, 0.01);  // about 0.87
}

TEST(Fresnel, GoldAndSilverMatchTheirKnownReflectance) {
  const auto* au = library().metal("Au");
  const auto* ag = library().metal("Ag");
  auto at = [](const platform::TabulatedSpectrum& s, double nm) {
    return spectral::Spectrum::table(s.view()).at(nm);
  };
  EXPECT_NEAR(fresnel_conductor(1.0, at(au->n, 550), at(au->k, 550)), 0.79, 0.02);
  EXPECT_NEAR(fresnel_conductor(1.0, at(ag->n, 450), at(ag->k, 450)), 0.98, 0.01);
}

// Transmittance from the Fresnel transmission amplitudes (Born & Wolf 1.5.2), computed
// independently of the reflectance.
double dielectric_transmittance(double cos_i, double eta) {
  const double sin2_t = (1 - cos_i * cos_i) / (eta * eta);
  const double cos_t = std::sqrt(1 - sin2_t);
  const double ts = 2 * cos_i / (cos_i + eta * cos_t);
  const double tp = 2 * cos_i / (eta * cos_i + cos_t);
  const double factor = eta * cos_t / cos_i;
  return 0.5 * factor * (ts * ts + tp * tp);
}

TEST(Fresnel, DielectricConservesEnergy) {
  for (double eta : {1.0001, 1.33, 1.5, 2.4}) {
    for (double deg = 0; deg < 89.9; deg += 0.5) {
      const double c = std::cos(deg * M_PI / 180);
      EXPECT_NEAR(fresnel_dielectric(c, eta) + dielectric_transmittance(c, eta), 1.0, 1e-12)
          << "eta " << eta << " at " << deg << " deg";
    }
  }
}

TEST(Fresnel, PLightVanishesAtBrewstersAngle) {
  for (double eta : {1.33, 1.5, 2.4}) {
    const double brewster = std::atan(eta);
    EXPECT_LT(fresnel_dielectric_sp(std::cos(brewster), eta).p, 1e-28) << eta;
    EXPECT_GT(fresnel_dielectric_sp(std::cos(brewster), eta).s, 0.01) << eta;
  }
}

TEST(Fresnel, EtaNearOneReflectsAlmostNothingExceptAtGrazing) {
  const double eta = 1.0 + 1e-6;
  EXPECT_LT(fresnel_dielectric(1.0, eta), 1e-12);
  EXPECT_NEAR(fresnel_dielectric(1.0, eta), (eta - 1) * (eta - 1) / ((eta + 1) * (eta + 1)), 1e-20);
  EXPECT_DOUBLE_EQ(fresnel_dielectric(0.0, eta), 1.0);
}

TEST(Fresnel, SchlickMatchesNormalIncidenceAndGrazing) {
  EXPECT_DOUBLE_EQ(spectral::fresnel_schlick(1.0, 0.04), 0.04);
  EXPECT_DOUBLE_EQ(spectral::fresnel_schlick(0.0, 0.04), 1.0);
  EXPECT_NEAR(spectral::fresnel_schlick(0.5, 0.04), 0.04 + 0.96 / 32, 1e-15);
}

}  // namespace
}  // namespace spectrast::test
