// The kernel variant space (spectral/variant.h): every key reaches the kernel of its canonical
// form, and only keys of a lobe a tier lists reach a lobe of their own.
#include <gtest/gtest.h>

#include "spectral/variant.h"

namespace spectrast::test {
namespace {

using spectral::BakedSpecular, spectral::Model, spectral::SpecularKind;

// What dispatch instantiated, as a key.
template <class Specular>
struct Reached {
  template <Model kModel, Specular kSpec, bool kDiffuse>
  spectral::Variant<Specular> operator()() const {
    return {kModel, kSpec, kDiffuse};
  }
};

TEST(Variant, EveryBakedKeyReachesItsCanonicalKernel) {
  int lobes = 0;
  for (const Model m : {Model::kLambert, Model::kPhong, Model::kBlinn}) {
    for (const BakedSpecular s :
         {BakedSpecular::kNone, BakedSpecular::kConstant, BakedSpecular::kTable}) {
      for (const bool d : {false, true}) {
        const spectral::BakedVariant v{m, s, d};
        const spectral::BakedVariant got = spectral::dispatch(v, Reached<BakedSpecular>{});
        EXPECT_EQ(got, spectral::canonical(v));
        const bool lobe = m != Model::kLambert && s != BakedSpecular::kNone;
        EXPECT_EQ(got.model, lobe ? m : Model::kLambert);
        EXPECT_EQ(got.specular, lobe ? s : BakedSpecular::kNone);
        EXPECT_EQ(got.diffuse, d);
        lobes += lobe;
      }
    }
  }
  EXPECT_EQ(lobes, 8);  // Phong and Blinn, two lobes, with and without diffuse
}

TEST(Variant, EverySampledKeyReachesItsCanonicalKernel) {
  for (const Model m : {Model::kLambert, Model::kPhong, Model::kBlinn}) {
    for (const SpecularKind s :
         {SpecularKind::kNone, SpecularKind::kConstant, SpecularKind::kSchlick,
          SpecularKind::kDielectric, SpecularKind::kConductor}) {
      const spectral::SampledVariant v{m, s, true};
      EXPECT_EQ(spectral::dispatch(v, Reached<SpecularKind>{}), spectral::canonical(v));
    }
  }
}

// A tier listing fewer lobes (the fixed-point sampled kernel: constant and one table) never
// instantiates the others.
TEST(Variant, ATiersListedLobesAreTheOnlyOnesReached) {
  const auto reached = [](SpecularKind s) {
    return spectral::dispatch_over<SpecularKind::kConstant, SpecularKind::kConductor>(
        spectral::SampledVariant{Model::kBlinn, s, false}, Reached<SpecularKind>{});
  };
  EXPECT_EQ(reached(SpecularKind::kConstant).specular, SpecularKind::kConstant);
  EXPECT_EQ(reached(SpecularKind::kConductor).specular, SpecularKind::kConductor);
  EXPECT_EQ(reached(SpecularKind::kNone).model, Model::kLambert);
}

TEST(Variant, NamesAreTheEnumeratorsAsCppSpellsThem) {
  EXPECT_STREQ(spectral::enumerator_name(Model::kBlinn), "kBlinn");
  EXPECT_STREQ(spectral::enumerator_name(Model::kLambert), "kLambert");
  EXPECT_STREQ(spectral::enumerator_name(BakedSpecular::kTable), "kTable");
  EXPECT_STREQ(spectral::enumerator_name(BakedSpecular::kNone), "kNone");
}

}  // namespace
}  // namespace spectrast::test
