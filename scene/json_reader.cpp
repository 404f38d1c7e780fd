#include "scene/json_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scene/scene_error.h"

namespace spectrast::scene {
namespace {

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      const bool same = std::tolower(a[i - 1]) == std::tolower(b[j - 1]);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

const char* type_name(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::object:
      return "an object";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::boolean:
      return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return "a number";
    default:
      return "something else";
  }
}

}  // namespace

std::string nearest(const std::string& name, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_distance = std::max<size_t>(3, name.size() / 3) + 1;
  for (const std::string& c : candidates) {
    const size_t d = edit_distance(name, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

std::string child(const std::string& path, const std::string& key) {
  return path + "/" + key;
}
std::string child(const std::string& path, size_t index) {
  return path + "/" + std::to_string(index);
}

void JsonReader::fail(const std::string& path, const std::string& what) const {
  throw SceneError(file_ + ": " + (path.empty() ? "/" : path) + ": " + what);
}

void JsonReader::expect_object(const Json& j, const std::string& path) const {
  if (!j.is_object()) fail(path, std::string("expected an object, found ") + type_name(j));
}

void JsonReader::expect_keys(const Json& j, const std::string& path,
                             std::initializer_list<const char*> allowed) const {
  expect_object(j, path);
  std::vector<std::string> names(allowed.begin(), allowed.end());
  for (const auto& [key, value] : j.items()) {
    if (std::find(names.begin(), names.end(), key) != names.end()) continue;
    const std::string guess = nearest(key, names);
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    fail(child(path, key), "unknown key \"" + key + "\"" +
                               (guess.empty() ? "" : " (did you mean \"" + guess + "\"?)") +
                               "; expected one of: " + list);
  }
}

double JsonReader::number(const Json& j, const std::string& path) const {
  if (!j.is_number()) fail(path, std::string("expected a number, found ") + type_name(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(path, "expected a finite number");
  return v;
}

double JsonReader::number_in(const Json& j, const std::string& path, double lo, double hi) const {
  const double v = number(j, path);
  if (v < lo || v > hi) {
    auto text = [](double x) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", x);
      return std::string(buf);
    };
    fail(path, "expected a number from " + text(lo) + " to " + text(hi) + ", found " + j.dump());
  }
  return v;
}

int64_t JsonReader::integer_in(const Json& j, const std::string& path, int64_t lo,
                               int64_t hi) const {
  if (!j.is_number_integer() && !j.is_number_unsigned()) {
    fail(path, std::string("expected a whole number, found ") +
                   (j.is_number() ? j.dump() : type_name(j)));
  }
  const int64_t v = j.is_number_unsigned()
                        ? int64_t(std::min<uint64_t>(j.get<uint64_t>(), INT64_MAX))
                        : j.get<int64_t>();
  if (v < lo || v > hi) {
    fail(path, "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                   ", found " + std::to_string(v));
  }
  return v;
}

std::string JsonReader::string(const Json& j, const std::string& path) const {
  if (!j.is_string()) fail(path, std::string("expected a string, found ") + type_name(j));
  return j.get<std::string>();
}

bool JsonReader::boolean(const Json& j, const std::string& path) const {
  if (!j.is_boolean()) fail(path, std::string("expected true or false, found ") + type_name(j));
  return j.get<bool>();
}

glm::vec3 JsonReader::vec3(const Json& j, const std::string& path) const {
  if (!j.is_array() || j.size() != 3) fail(path, "expected an array of 3 numbers");
  return {float(number(j[0], child(path, size_t{0}))), float(number(j[1], child(path, 1))),
          float(number(j[2], child(path, 2)))};
}

std::string JsonReader::choice(const Json& j, const std::string& path,
                               const std::vector<std::string>& choices) const {
  const std::string v = string(j, path);
  if (std::find(choices.begin(), choices.end(), v) != choices.end()) return v;
  const std::string guess = nearest(v, choices);
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail(path, "unknown value \"" + v + "\"" +
                 (guess.empty() ? "" : " (did you mean \"" + guess + "\"?)") +
                 "; expected one of: " + list);
}

}  // namespace spectrast::scene
