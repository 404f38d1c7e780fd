// tinygltf's implementation (Debian ships it as a header to compile once, README.Debian), built
// here rather than linked from libtinygltf so the sanitizer and fuzzing builds instrument it too.
#define TINYGLTF_IMPLEMENTATION
#include "scene/tinygltf_config.h"
