// Every stiff and extreme case of verify/stability.cpp as its own test (registered at start-up),
// each asserting its measured worst error against its stated tolerance.
#include <gtest/gtest.h>

#include "apps/cli_common.h"
#include "verify/stability.h"

namespace {

const std::vector<spectrast::verify::StabilityCase>& cases() {
  static const auto c = [] {
    const auto lib = spectrast::apps::load_library();
    return spectrast::verify::run_stability(*lib);
  }();
  return c;
}

class CaseTest : public ::testing::Test {
 public:
  explicit CaseTest(size_t index) : index_(index) {}
  void TestBody() override {
    const auto& c = cases()[index_];
    EXPECT_TRUE(c.holds) << c.name << ": " << c.measure << " = " << c.worst << ", tolerance "
                         << c.tolerance;
  }

 private:
  size_t index_;
};

std::string test_name(const std::string& text) {
  std::string out;
  for (char ch : text) out += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (size_t i = 0; i < cases().size(); ++i) {
    ::testing::RegisterTest("Stability", test_name(cases()[i].name).c_str(), nullptr, nullptr,
                            __FILE__, __LINE__,
                            [i]() -> ::testing::Test* { return new CaseTest(i); });
  }
  return RUN_ALL_TESTS();
}
