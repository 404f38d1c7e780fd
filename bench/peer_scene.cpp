#include "bench/peer_scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "apps/cli_common.h"
#include "platform/color_difference.h"
#include "spectral/color_space.h"
#include "spectral/frame_plan.h"
#include "spectral/output.h"

namespace spectrast::bench {
namespace {

using Clock = std::chrono::steady_clock;

double ms_of(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The peer has settled when, after at least kMinWarmUpFrames, three frames in a row each lie
// within 3% of the one before; at most kMaxWarmUpFrames. Measured here: llvmpipe's first frames
// after a new mesh fall from 83 to 33 ms over about ten frames (100k sphere at 1280x720,
// LP_NUM_THREADS=0).
constexpr int kMinWarmUpFrames = 10, kMaxWarmUpFrames = 80;

const PeerMesh kSphere2k = sphere_mesh(46, "sphere-2k");
const PeerMesh kSphere100k = sphere_mesh(318, "sphere-100k");
const PeerMesh kSphere1m = sphere_mesh(1001, "sphere-1m");
const PeerMesh kTorus{
    "torus-65k",
    R"({"torus": {"major_radius": 0.8, "minor_radius": 0.3, "segments": 256, "sides": 128}})",
    true};

const PeerVariant kBakedFloat{"baked float", {spectral::Mode::kBaked, 0}, scene::Numeric::kFloat};
const PeerVariant kBakedFixed{"baked fixed", {spectral::Mode::kBaked, 0}, scene::Numeric::kFixed};
const PeerVariant kSampledFloat{
    "sampled:16 float", {spectral::Mode::kSampled, 16}, scene::Numeric::kFloat};
const PeerVariant kSampledFixed{
    "sampled:16 fixed", {spectral::Mode::kSampled, 16}, scene::Numeric::kFixed};
const PeerVariant kBakedFixedMcu{
    "baked fixed-mcu", {spectral::Mode::kBaked, 0}, scene::Numeric::kFixedMcu};

struct Size {
  int32_t w, h;
};

double srgb_decode(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

// Mean and largest CIEDE2000 between two sRGB8 images (D65 white, Y = 1).
void compare(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, PeerResult* r) {
  const spectral::Mat3 xyz_from_rgb = spectral::rgb_from_xyz(spectral::kSrgb).inverse();
  const spectral::Xyz white = xyz_from_rgb * spectral::Xyz{1, 1, 1};
  auto xyz = [&](const uint8_t* p) {
    return xyz_from_rgb * spectral::Xyz{srgb_decode(p[0] / 255.0), srgb_decode(p[1] / 255.0),
                                        srgb_decode(p[2] / 255.0)};
  };
  double sum = 0, worst = 0;
  const size_t pixels = a.size() / 3;
  for (size_t i = 0; i < pixels; ++i) {
    const double d = platform::delta_e2000(xyz(&a[3 * i]), xyz(&b[3 * i]), white);
    sum += d;
    worst = std::max(worst, d);
  }
  r->delta_e_mean = sum / double(pixels);
  r->delta_e_max = worst;
}

}  // namespace

PeerFrame peer_frame(const scene::Scene& s, int32_t w, int32_t h, PeerTarget target) {
  spectral::FramePlan plan;
  const spectral::PlanError e =
      plan.build(*s.observer, s.materials.data(), uint32_t(s.materials.size()), s.lights.data(),
                 uint32_t(s.lights.size()), {spectral::Mode::kBaked, 0}, true);
  if (e != spectral::PlanError::kOk) throw std::runtime_error(spectral::to_string(e));
  const spectral::OutputTransform out = spectral::OutputTransform::make(
      *s.image.color_space, s.image.exposure, s.image.adapt, s.scene_white());
  const spectral::BakedMaterial& m = plan.baked(0);
  if (m.model != spectral::Model::kBlinn || m.specular == spectral::BakedSpecular::kTable) {
    throw std::runtime_error("the peer draws Blinn with a constant k_s only");
  }
  PeerFrame f;
  f.width = w;
  f.height = h;
  f.target = target;
  const scene::Camera& c = s.camera;
  f.view_projection =
      glm::perspective(glm::radians(c.fov_y_deg), float(w) / float(h), c.near_plane, c.far_plane) *
      glm::lookAt(c.eye, c.target, c.up);
  f.eye = c.eye;
  f.shininess = float(m.shininess);
  for (size_t i = 0; i < s.lights.size(); ++i) {
    const spectral::Light& l = s.lights[i];
    if (l.type != spectral::LightType::kDirectional) {
      throw std::runtime_error("the peer draws directional lights only");
    }
    const glm::vec3 to_light =
        -glm::normalize(glm::vec3(l.direction.x, l.direction.y, l.direction.z));
    const spectral::BakedPair& p = m.pair[i];
    const spectral::Xyz kd = m.has_diffuse ? out.rgb({p.kd[0], p.kd[1], p.kd[2]}) : spectral::Xyz{};
    const spectral::Xyz ks = m.specular == spectral::BakedSpecular::kConstant
                                 ? out.rgb({p.ks[0], p.ks[1], p.ks[2]})
                                 : spectral::Xyz{};
    f.lights.push_back({to_light, glm::vec3(kd.x, kd.y, kd.z), glm::vec3(ks.x, ks.y, ks.z)});
  }
  return f;
}

void warm_up(LlvmpipePeer& peer) {
  double previous = 0;
  int steady = 0;
  for (int i = 0; i < kMaxWarmUpFrames && (i < kMinWarmUpFrames || steady < 3); ++i) {
    const auto t0 = Clock::now();
    peer.render();
    const double ms = ms_of(t0);
    steady = std::abs(ms - previous) <= 0.03 * previous ? steady + 1 : 0;
    previous = ms;
  }
}

PeerMesh sphere_mesh(uint32_t segments, const std::string& name) {
  const uint32_t triangles = 2 * segments * (segments / 2 - 1);
  char json[96];
  std::snprintf(json, sizeof json, R"({"sphere": {"radius": 1.0, "segments": %u}})", segments);
  return {name.empty() ? "sphere-" + std::to_string(triangles) : name, json, false};
}

CaseRenderer make_renderer(const PeerCase& c, const platform::SpectralLibrary& lib,
                           unsigned threads, bool srgb8) {
  CaseRenderer r;
  r.scene = scene::parse_scene(scene_json(c), "<" + c.mesh.name + ">", lib);
  scene::RenderOptions o;
  o.mode = c.variant.mode;
  o.numeric = c.variant.numeric;
  o.threads = threads;
  o.srgb8 = srgb8;
  r.renderer = std::make_unique<scene::Renderer>(*r.scene, o);
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<PeerCase> cases_of(const std::string& set) {
  const PeerVariant variants[] = {kBakedFloat, kBakedFixed, kSampledFloat, kSampledFixed,
                                  kBakedFixedMcu};
  std::vector<PeerCase> out;
  auto add = [&](const PeerMesh& m, Size s) {
    for (const PeerVariant& v : variants) out.push_back({m, s.w, s.h, v});
  };
  if (set == "goal") {
    add(kSphere100k, {1280, 720});
  } else if (set == "quick") {
    add(kSphere2k, {320, 240});
  } else if (set == "full") {
    for (const PeerMesh& m : {kSphere2k, kSphere100k, kSphere1m, kTorus}) {
      for (Size s : {Size{320, 240}, Size{1280, 720}, Size{1920, 1080}}) add(m, s);
    }
  } else {
    throw std::runtime_error("--set: expected goal, quick or full, got " + set);
  }
  return out;
}

std::string scene_json(const PeerCase& c) {
  // scenes/bench/sphere-100k.json with the case's mesh, size and (for the torus) a higher eye.
  const std::string path = std::string(SPECTRAST_SOURCE_DIR) + "/scenes/bench/sphere-100k.json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the benchmark scene");
  nlohmann::json j = nlohmann::json::parse(in);
  j["image"]["width"] = c.width;
  j["image"]["height"] = c.height;
  if (c.mesh.tilted) j["camera"]["eye"] = {0, 2.2, 2.4};
  j["objects"][0]["mesh"] = nlohmann::json::parse(c.mesh.json);
  return j.dump();
}

PeerResult measure(const PeerCase& c, const platform::SpectralLibrary& lib, LlvmpipePeer& peer,
                   unsigned threads, int rounds, PeerTarget target, Order order) {
  const CaseRenderer ours_of = make_renderer(c, lib, threads, target == PeerTarget::kSrgb8);
  const scene::Scene& scene = *ours_of.scene;
  const geometry::Mesh& mesh = scene.objects.at(0).mesh;
  peer.set_mesh(c.mesh.name, mesh.positions, mesh.normals, mesh.indices);
  peer.set_frame(peer_frame(scene, c.width, c.height, target));
  scene::Renderer& renderer = *ours_of.renderer;
  scene::Frame frame;
  const auto timed = [](auto&& draw) {
    const auto t0 = Clock::now();
    draw();
    return ms_of(t0);
  };
  // Warm-up: spectrast's first frame touches its buffers; the peer draws until it settles.
  renderer.render(frame);
  warm_up(peer);
  std::vector<double> ours, theirs;
  for (int i = 0; i < rounds; ++i) {
    ours.push_back(timed([&] { renderer.render(frame); }));
    if (order == Order::kAlternate) theirs.push_back(timed([&] { peer.render(); }));
  }
  if (order == Order::kBlocks) {
    warm_up(peer);
    for (int i = 0; i < rounds; ++i) theirs.push_back(timed([&] { peer.render(); }));
  }
  PeerResult r;
  r.what = c;
  r.triangles = uint32_t(mesh.triangle_count());
  r.spectrast_ms = median(ours);
  r.peer_ms = median(theirs);
  compare(apps::srgb8(scene, frame), peer.read_srgb8(), &r);
  return r;
}

void print_goals(const std::vector<PeerResult>& results) {
  const PeerResult* row[5] = {nullptr, nullptr, nullptr, nullptr, nullptr};
  const PeerVariant* names[5] = {&kBakedFloat, &kBakedFixed, &kSampledFloat, &kSampledFixed,
                                 &kBakedFixedMcu};
  for (const PeerResult& r : results) {
    if (r.what.mesh.name != kSphere100k.name || r.what.width != 1280 || r.what.height != 720)
      continue;
    for (int k = 0; k < 5; ++k) {
      if (r.what.variant.name == names[k]->name) row[k] = &r;
    }
  }
  if (row[0] == nullptr) return;
  // The goals are judged process against process (bench/process_vs_process.py); these are the
  // same ratios inside one process.
  const auto speedup = [&](int k) { return row[k]->peer_ms / row[k]->spectrast_ms; };
  std::printf("in one process: baked float %.2fx llvmpipe (goal >= 2.5x process against process)\n",
              speedup(0));
  if (row[4] != nullptr) {
    std::printf("in one process: baked fixed-mcu %.2fx llvmpipe (goal >= 1.5x)\n", speedup(4));
  }
  if (row[2] != nullptr) {
    std::printf("in one process: sampled:16 float costs %.2fx baked float (goal <= 1.5x)\n",
                row[2]->spectrast_ms / row[0]->spectrast_ms);
  }
}

}  // namespace spectrast::bench
