// The tables generated into the binary for firmware equal the files the host loads, bit for bit.
#include <gtest/gtest.h>

#include "spectral/builtin_tables.h"
#include "spectral/color_space.h"
#include "tests/spectral/fixture.h"

namespace spectrast::test {
namespace {

void expect_same(const spectral::TableView& a, const platform::TabulatedSpectrum& b) {
  ASSERT_EQ(a.count, b.nm.size()) << b.name;
  for (uint32_t i = 0; i < a.count; ++i) {
    ASSERT_EQ(a.nm[i], b.nm[i]) << b.name << " row " << i;
    ASSERT_EQ(a.value[i], b.value[i]) << b.name << " row " << i;
  }
}

TEST(BuiltinTables, ObserverEqualsColordFile) {
  const spectral::Observer& built = spectral::builtin::cie1931();
  const spectral::Observer& loaded = library().observer();
  EXPECT_EQ(built.step_nm, loaded.step_nm);
  for (const auto& [a, b] : {std::pair{built.xbar, loaded.xbar}, std::pair{built.ybar, loaded.ybar},
                             std::pair{built.zbar, loaded.zbar}}) {
    ASSERT_EQ(a.count, b.count);
    for (uint32_t i = 0; i < a.count; ++i) {
      ASSERT_EQ(a.nm[i], b.nm[i]);
      ASSERT_EQ(a.value[i], b.value[i]);
    }
  }
}

TEST(BuiltinTables, EverySpectrumEqualsItsFile) {
  ASSERT_GT(spectral::builtin::table_count(), 30u);
  for (uint32_t i = 0; i < spectral::builtin::table_count(); ++i) {
    const spectral::builtin::NamedTable& t = spectral::builtin::table(i);
    const std::string name = t.name;
    const size_t dot = name.find('.');
    if (dot != std::string::npos) {  // metals: "Au.n", "Au.k"
      const auto* m = library().metal(name.substr(0, dot));
      ASSERT_NE(m, nullptr) << name;
      expect_same(t.table, name.back() == 'n' ? m->n : m->k);
    } else {
      const auto* s = library().find(name);
      ASSERT_NE(s, nullptr) << name;
      expect_same(t.table, *s);
    }
  }
  EXPECT_NE(spectral::builtin::find("CIE-D65"), nullptr);
  EXPECT_EQ(spectral::builtin::find("CIE-D66"), nullptr);
}

TEST(BuiltinTables, D65FromBuiltinTablesHasThePublishedChromaticity) {
  const spectral::Spectrum d65 = spectral::Spectrum::table(*spectral::builtin::find("CIE-D65"));
  const spectral::Chromaticity c =
      spectral::chromaticity_of(spectral::reference_xyz(spectral::builtin::cie1931(), d65));
  EXPECT_NEAR(c.x, 0.31271, 5e-5);
  EXPECT_NEAR(c.y, 0.32902, 5e-5);
}

}  // namespace
}  // namespace spectrast::test
