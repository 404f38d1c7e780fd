// Reading JSON values with the checks a scene needs, each failure a SceneError naming the file,
// the JSON path and what was expected (with the nearest valid name for unknown names).
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

namespace spectrast::scene {

using Json = nlohmann::json;

// The name in `candidates` closest to `name` by edit distance ("" when none is close).
std::string nearest(const std::string& name, const std::vector<std::string>& candidates);

class JsonReader {
 public:
  explicit JsonReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const;
  void expect_object(const Json& j, const std::string& path) const;
  void expect_keys(const Json& j, const std::string& path,
                   std::initializer_list<const char*> allowed) const;
  double number(const Json& j, const std::string& path) const;  // finite
  double number_in(const Json& j, const std::string& path, double lo, double hi) const;
  int64_t integer_in(const Json& j, const std::string& path, int64_t lo, int64_t hi) const;
  std::string string(const Json& j, const std::string& path) const;
  bool boolean(const Json& j, const std::string& path) const;
  glm::vec3 vec3(const Json& j, const std::string& path) const;
  // One of `choices`, else an error listing them and the nearest.
  std::string choice(const Json& j, const std::string& path,
                     const std::vector<std::string>& choices) const;
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

std::string child(const std::string& path, const std::string& key);
std::string child(const std::string& path, size_t index);

}  // namespace spectrast::scene
