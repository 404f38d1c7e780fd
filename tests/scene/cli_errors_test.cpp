// Bad input through the `spectrast` command: every kind gets a clear message naming the file and
// the place, a non-zero exit, and no output file.
#include <gtest/gtest.h>

#include "platform/exr_file.h"
#include "tests/support/process.h"

#include <sys/wait.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace spectrast::test {
namespace {

namespace fs = std::filesystem;

CommandResult run(const std::string& args) {
  return run_command(std::string(SPECTRAST_BINARY) + " " + args);
}

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("spectrast-bad-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes `scene` and renders it; expects failure, `message` in the output and no EXR or PNG.
  void expect_error(const std::string& scene, const std::string& message) {
    const fs::path file = dir_ / "scene.json";
    std::ofstream(file) << scene;
    const fs::path exr = dir_ / "out.exr", png = dir_ / "out.png";
    const CommandResult r =
        run("render " + file.string() + " -o " + exr.string() + " --png " + png.string());
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << "got: " << r.output;
    EXPECT_NE(r.output.find(file.string()), std::string::npos)
        << "the message names the file: " << r.output;
    EXPECT_FALSE(fs::exists(exr));
    EXPECT_FALSE(fs::exists(png));
    for (const auto& e : fs::directory_iterator(dir_)) {
      EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << "left behind " << e.path();
    }
  }

  // A valid scene with one fragment replaced.
  static std::string scene(const std::string& lights, const std::string& materials,
                           const std::string& objects) {
    return R"({"image": {"width": 32, "height": 24}, "lights": [)" + lights +
           R"(], "materials": {)" + materials + R"(}, "objects": [)" + objects + "]}";
  }
  static std::string light() {
    return R"({"type": "directional", "direction": [0, 0, -1], "spectrum": "CIE-D65"})";
  }
  static std::string paper() { return R"("paper": {"model": "lambert", "kd": "CIE-TCS01"})"; }
  static std::string ball() {
    return R"({"mesh": {"sphere": {"radius": 1}}, "material": "paper"})";
  }

  fs::path dir_;
};

TEST_F(BadInput, ValidSceneRendersAndWritesBoth) {
  const fs::path file = dir_ / "scene.json";
  std::ofstream(file) << scene(light(), paper(), ball());
  const CommandResult r = run("render " + file.string() + " -o " + (dir_ / "a.exr").string() +
                              " --png " + (dir_ / "a.png").string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "a.exr"));
  EXPECT_TRUE(fs::exists(dir_ / "a.png"));
}

// The EXR says how it was made: the program and revision, the scene file, the spectral mode and
// bands, the numeric tier.
TEST_F(BadInput, TheExrSaysHowItWasMade) {
  const fs::path file = dir_ / "scene.json";
  std::ofstream(file) << scene(light(), paper(), ball());
  const fs::path exr = dir_ / "made.exr";
  const CommandResult r = run("render " + file.string() + " -o " + exr.string() +
                              " --spectral sampled:8 --numeric fixed --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  platform::ExrReadback back;
  ASSERT_EQ(platform::read_exr(exr.string(), &back), "");
  EXPECT_EQ(back.string_attributes["software"].rfind("spectrast 0.", 0), 0u)
      << back.string_attributes["software"];
  EXPECT_EQ(back.string_attributes["spectrastScene"], fs::absolute(file).string());
  EXPECT_EQ(back.string_attributes["spectrastSpectralMode"], "sampled:8");
  EXPECT_EQ(back.string_attributes["spectrastNumeric"], "fixed");
}

TEST_F(BadInput, ASchemaKeyIsAcceptedAndIgnored) {
  const fs::path file = dir_ / "scene.json";
  std::ofstream(file) << R"({"$schema": "../scenes/scene.schema.json", )" +
                             scene(light(), paper(), ball()).substr(1);
  const CommandResult r = run("render " + file.string() + " -o " + (dir_ / "s.exr").string());
  EXPECT_EQ(r.status, 0) << r.output;
}

TEST_F(BadInput, JsonSyntaxErrorHasLineAndColumn) {
  expect_error("{\n  \"image\": {\"width\": 32,,\n}", "scene.json:2:25: JSON syntax error");
}

TEST_F(BadInput, UnknownKeyHasPathAndNearestName) {
  expect_error(scene(light(), R"("paper": {"model": "lambert", "kdd": 0.5})", ball()),
               "/materials/paper/kdd: unknown key \"kdd\" (did you mean \"kd\"?)");
}

TEST_F(BadInput, WrongTypeHasPathAndExpectation) {
  expect_error(R"({"image": {"width": "wide"}, "lights": [)" + light() + R"(], "materials": {)" +
                   paper() + R"(}, "objects": [)" + ball() + "]}",
               "/image/width: expected a whole number, found a string");
}

TEST_F(BadInput, UnknownSpectrumHasNearestName) {
  expect_error(scene(R"({"direction": [0, 0, -1], "spectrum": "CIE-D56"})", paper(), ball()),
               "/lights/0/spectrum: unknown spectrum \"CIE-D56\" (did you mean \"CIE-D50\"?)");
}

TEST_F(BadInput, SpotLightsNeedTheirAxisAndConesInOrder) {
  expect_error(scene(R"({"type": "spot", "position": [0, 0, 3]})", paper(), ball()),
               "/lights/0/direction: a spot light needs a direction");
  expect_error(scene(R"({"type": "spot", "position": [0, 0, 3], "direction": [0, 0, -1],
                        "inner_cone_deg": 30, "outer_cone_deg": 20})",
                     paper(), ball()),
               "/lights/0/inner_cone_deg: the inner cone must be narrower than the outer");
  expect_error(scene(R"({"type": "spot", "position": [0, 0, 3], "direction": [0, 0, -1],
                        "outer_cone_deg": 95})",
                     paper(), ball()),
               "/lights/0/outer_cone_deg: expected a number from 0 to 90");
}

TEST_F(BadInput, HemisphereLightsNeedTheirUpAndTakeNoUnknownKeys) {
  expect_error(scene(R"({"type": "hemisphere", "spectrum": "CIE-D65"})", paper(), ball()),
               "/lights/0/up: a hemisphere light needs an up");
  expect_error(
      scene(R"({"type": "hemisphere", "up": [0, 1, 0], "ground": {"colour": 1}})", paper(), ball()),
      "/lights/0/ground/colour: unknown key");
}

TEST_F(BadInput, UnknownMaterialHasNearestName) {
  expect_error(scene(light(), paper(), R"({"mesh": {"sphere": {}}, "material": "papr"})"),
               "/objects/0/material: unknown material \"papr\" (did you mean \"paper\"?)");
}

TEST_F(BadInput, MissingMeshFileHasItsResolvedPath) {
  expect_error(
      scene(light(), paper(), R"({"mesh": {"obj": "meshes/part.obj"}, "material": "paper"})"),
      (dir_ / "meshes/part.obj").string());
}

TEST_F(BadInput, MissingSpectrumFileHasItsResolvedPath) {
  expect_error(
      scene(R"({"direction": [0, 0, -1], "spectrum": {"file": "led.csv"}})", paper(), ball()),
      "cannot open spectrum file " + (dir_ / "led.csv").string());
}

TEST_F(BadInput, NanLiteralIsASyntaxError) {
  expect_error(scene(light(), R"("paper": {"kd": NaN})", ball()), "JSON syntax error");
}

TEST_F(BadInput, InfiniteNumberIsRefused) {
  expect_error(scene(light(), R"("paper": {"kd": 1e999})", ball()),
               "scene.json:1:155: JSON number overflow parsing '1e999' (not a finite number)");
}

TEST_F(BadInput, NegativeSpectrumIsRefused) {
  expect_error(
      scene(light(), R"("paper": {"kd": {"nm": [400, 500, 600], "value": [0.2, -0.1, 0.3]}})",
            ball()),
      "/materials/paper/kd: values must not be negative (at entry 1");
}

TEST_F(BadInput, UnsortedTableIsRefused) {
  expect_error(
      scene(light(), R"("paper": {"kd": {"nm": [400, 600, 500], "value": [0.2, 0.1, 0.3]}})",
            ball()),
      "/materials/paper/kd: wavelengths must increase strictly (at entry 2");
}

TEST_F(BadInput, WavelengthOutsideRangeIsRefused) {
  expect_error(
      scene(light(), R"("paper": {"kd": {"nm": [250, 500, 600], "value": [0.2, 0.1, 0.3]}})",
            ball()),
      "/materials/paper/kd: wavelengths must lie within 300-900 nm (at entry 0");
  expect_error(
      scene(R"({"direction": [0, 0, -1], "spectrum": {"line": {"nm": 1064}}})", paper(), ball()),
      "/lights/0/spectrum/line/nm: expected a number from 300 to 900, found 1064");
}

TEST_F(BadInput, ReflectanceAboveOneIsRefusedUnlessInPercent) {
  expect_error(scene(light(), R"("paper": {"kd": 1.5})", ball()),
               "/materials/paper/kd: a reflectance must lie in [0, 1], but this one reaches 1.5");
  expect_error(
      scene(light(), R"("paper": {"kd": {"nm": [400, 700], "value": [50, 60]}})", ball()),
      "/materials/paper/kd: a reflectance must lie in [0, 1], but this one reaches 60 at 700 nm "
      "(a table in percent takes \"unit\": \"percent\")");
  const fs::path file = dir_ / "percent.json";
  std::ofstream(file) << scene(
      light(), R"("paper": {"kd": {"nm": [400, 700], "value": [50, 60], "unit": "percent"}})",
      ball());
  const CommandResult r = run("render " + file.string() + " -o " + (dir_ / "p.exr").string());
  EXPECT_EQ(r.status, 0) << r.output;
}

TEST_F(BadInput, KdPlusKsAboveOneIsRefused) {
  expect_error(scene(light(), R"("paper": {"model": "phong", "kd": 0.9, "ks": 0.2})", ball()),
               "/materials/paper: kd + ks at normal incidence reaches 1.1 at 360 nm");
}

TEST_F(BadInput, UpAlongTheViewIsRefused) {
  expect_error(
      R"({"image": {"width": 32, "height": 24}, "camera": {"eye": [0, 5, 0], "target": [0, 0, 0]},
                  "lights": [)" +
          light() + R"(], "materials": {)" + paper() + R"(}, "objects": [)" + ball() + "]}",
      "/camera/up: up must not be zero or parallel to the view direction (eye to target); "
      "it is [0, 1, 0] when not given");
}

TEST_F(BadInput, AMissingOutputFolderNamesTheUsersPath) {
  const fs::path file = dir_ / "scene.json";
  std::ofstream(file) << scene(light(), paper(), ball());
  const fs::path exr = dir_ / "no-such-folder" / "x.exr";
  const CommandResult r = run("render " + file.string() + " -o " + exr.string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find(exr.string() + ": the folder " + exr.parent_path().string() +
                          " does not exist"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find(".tmp."), std::string::npos) << r.output;
}

TEST_F(BadInput, BadCommandLineValuesAreRefused) {
  const fs::path file = dir_ / "scene.json";
  std::ofstream(file) << scene(light(), paper(), ball());
  const CommandResult r = run("render " + file.string() + " -o " + (dir_ / "a.exr").string() +
                              " --spectral sampled:96");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("--spectral: expected reference, baked or sampled:N with N from 1 to 95"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "a.exr"));
}

}  // namespace
}  // namespace spectrast::test
