#include "bench/llvmpipe_peer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include <glm/gtc/type_ptr.hpp>

#include "scene/srgb8_frame.h"

namespace spectrast::bench {
namespace {

constexpr int kMaxPeerLights = 4;

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_view_projection;
out vec3 v_position;
out vec3 v_normal;
void main() {
  v_position = a_position;
  v_normal = a_normal;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
)";

// spectrast's baked Blinn (spectral/bake.h) with constant k_s, linear: the target encodes. The
// light count is a constant of the program (one program per count, as spectrast's frame plan
// specialises its kernel for the scene's lights), so the compiler unrolls the loop.
std::string fragment_shader(int lights) {
  return "#version 330 core\nconst int kLights = " + std::to_string(lights) + ";\n" + R"(
in vec3 v_position;
in vec3 v_normal;
out vec4 o_color;
uniform vec3 u_eye;
uniform float u_shininess;
uniform vec3 u_to_light[kLights];
uniform vec3 u_kd[kLights];
uniform vec3 u_ks[kLights];
void main() {
  vec3 n = normalize(v_normal);
  vec3 v = normalize(u_eye - v_position);
  vec3 rgb = vec3(0.0);
  for (int i = 0; i < kLights; ++i) {
    float cos_in = dot(n, u_to_light[i]);
    if (cos_in <= 0.0) continue;
    vec3 h = normalize(u_to_light[i] + v);
    float cos_h = dot(n, h);
    float specular = cos_h > 0.0 ? pow(cos_h, u_shininess) : 0.0;
    rgb += cos_in * u_kd[i] + specular * u_ks[i];
  }
  o_color = vec4(rgb, 1.0);
}
)";
}

GLuint compile(GLenum kind, const std::string& text) {
  const char* source = text.c_str();
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("llvmpipe peer: GLSL compile failed: ") + log);
  }
  return shader;
}

GLuint link(int lights) {
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_shader(lights));
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("llvmpipe peer: GLSL link failed");
  glDeleteShader(vs);
  glDeleteShader(fs);
  return program;
}

}  // namespace

void use_peer_threads(bool one_thread) {
  if (one_thread) {
    setenv("LP_NUM_THREADS", "0", 1);
  } else {
    unsetenv("LP_NUM_THREADS");
  }
}

struct LlvmpipePeer::State {
  OSMesaContext context = nullptr;
  std::vector<uint8_t> rgba;  // OSMesa's own colour buffer (16 x 16, unused but to make current)
  int32_t width = 0, height = 0;
  PeerTarget target = PeerTarget::kSrgb8;
  GLuint framebuffer = 0, renderbuffers[2] = {0, 0};  // colour, depth
  GLuint programs[kMaxPeerLights + 1] = {};           // by light count, made when first needed
  GLuint vao = 0, buffers[3] = {0, 0, 0};
  GLsizei index_count = 0;
  std::string mesh_key;
};

LlvmpipePeer::LlvmpipePeer() : s_(std::make_unique<State>()) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  s_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (s_->context == nullptr) {
    throw std::runtime_error(
        "llvmpipe peer: OSMesa could not create a GL 3.3 core context (is libosmesa6 from Mesa "
        "with llvmpipe installed? scripts/bootstrap.sh installs libosmesa6-dev)");
  }
  s_->width = s_->height = 16;
  s_->rgba.assign(size_t(4) * 16 * 16, 0);
  if (!OSMesaMakeCurrent(s_->context, s_->rgba.data(), GL_UNSIGNED_BYTE, 16, 16)) {
    throw std::runtime_error("llvmpipe peer: OSMesaMakeCurrent failed");
  }
  glGenVertexArrays(1, &s_->vao);
  glGenBuffers(3, s_->buffers);
  glGenFramebuffers(1, &s_->framebuffer);
  glGenRenderbuffers(2, s_->renderbuffers);
  s_->width = s_->height = 0;  // the framebuffer object is sized by the first set_frame
}

LlvmpipePeer::~LlvmpipePeer() {
  if (s_->context != nullptr) OSMesaDestroyContext(s_->context);
}

void LlvmpipePeer::set_mesh(const std::string& key, const std::vector<glm::vec3>& positions,
                            const std::vector<glm::vec3>& normals,
                            const std::vector<uint32_t>& indices) {
  if (key == s_->mesh_key) return;
  s_->mesh_key = key;
  glBindVertexArray(s_->vao);
  const GLuint attributes[2] = {s_->buffers[0], s_->buffers[1]};
  const std::vector<glm::vec3>* data[2] = {&positions, &normals};
  for (GLuint a = 0; a < 2; ++a) {
    glBindBuffer(GL_ARRAY_BUFFER, attributes[a]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data[a]->size() * sizeof(glm::vec3)), data[a]->data(),
                 GL_STATIC_DRAW);
    glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    glEnableVertexAttribArray(a);
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s_->buffers[2]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(uint32_t)),
               indices.data(), GL_STATIC_DRAW);
  s_->index_count = GLsizei(indices.size());
}

void LlvmpipePeer::set_frame(const PeerFrame& f) {
  if (f.lights.empty() || f.lights.size() > size_t(kMaxPeerLights)) {
    throw std::runtime_error("llvmpipe peer: 1 to 4 lights");
  }
  if (f.width != s_->width || f.height != s_->height || f.target != s_->target) {
    s_->width = f.width;
    s_->height = f.height;
    s_->target = f.target;
    const GLenum colour = f.target == PeerTarget::kLinearHalf ? GL_RGBA16F : GL_SRGB8_ALPHA8;
    glBindRenderbuffer(GL_RENDERBUFFER, s_->renderbuffers[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, colour, f.width, f.height);
    glBindRenderbuffer(GL_RENDERBUFFER, s_->renderbuffers[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, f.width, f.height);
    glBindFramebuffer(GL_FRAMEBUFFER, s_->framebuffer);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              s_->renderbuffers[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                              s_->renderbuffers[1]);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("llvmpipe peer: the framebuffer object is incomplete");
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, s_->framebuffer);
  if (f.target == PeerTarget::kSrgb8) {
    glEnable(GL_FRAMEBUFFER_SRGB);
  } else {
    glDisable(GL_FRAMEBUFFER_SRGB);
  }
  glViewport(0, 0, f.width, f.height);
  const int count = int(f.lights.size());
  GLuint& p = s_->programs[count];
  if (p == 0) p = link(count);
  glUseProgram(p);
  glUniformMatrix4fv(glGetUniformLocation(p, "u_view_projection"), 1, GL_FALSE,
                     glm::value_ptr(f.view_projection));
  glUniform3fv(glGetUniformLocation(p, "u_eye"), 1, glm::value_ptr(f.eye));
  glUniform1f(glGetUniformLocation(p, "u_shininess"), f.shininess);
  auto element = [p](const char* array, size_t i) {
    char name[64];
    std::snprintf(name, sizeof name, "%s[%zu]", array, i);
    return glGetUniformLocation(p, name);
  };
  for (size_t i = 0; i < f.lights.size(); ++i) {
    glUniform3fv(element("u_to_light", i), 1, glm::value_ptr(f.lights[i].to_light));
    glUniform3fv(element("u_kd", i), 1, glm::value_ptr(f.lights[i].kd_rgb));
    glUniform3fv(element("u_ks", i), 1, glm::value_ptr(f.lights[i].ks_rgb));
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glClearColor(0, 0, 0, 1);
  glClearDepth(1.0);
}

void LlvmpipePeer::render() {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glBindVertexArray(s_->vao);
  glDrawElements(GL_TRIANGLES, s_->index_count, GL_UNSIGNED_INT, nullptr);
  glFinish();
}

std::vector<uint8_t> LlvmpipePeer::read_srgb8() const {
  const int32_t w = s_->width, h = s_->height;
  const size_t pixels = size_t(w) * h;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s_->framebuffer);
  std::vector<uint8_t> encoded(4 * pixels);
  if (s_->target == PeerTarget::kSrgb8) {
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, encoded.data());
  } else {
    std::vector<float> linear(4 * pixels);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, linear.data());
    const spectral::Srgb8Encoder& encode = scene::srgb8_encoder();
    for (size_t i = 0; i < linear.size(); ++i) encoded[i] = encode(linear[i]);
  }
  std::vector<uint8_t> out(3 * pixels);
  for (int32_t y = 0; y < h; ++y) {
    const uint8_t* row = &encoded[size_t(4) * w * (h - 1 - y)];  // GL's rows run bottom-up
    for (int32_t x = 0; x < w; ++x) {
      for (int c = 0; c < 3; ++c) out[(size_t(y) * w + x) * 3 + c] = row[4 * x + c];
    }
  }
  return out;
}

std::string LlvmpipePeer::renderer_name() const {
  const GLubyte* name = glGetString(GL_RENDERER);
  return name != nullptr ? reinterpret_cast<const char*>(name) : "unknown";
}

}  // namespace spectrast::bench
