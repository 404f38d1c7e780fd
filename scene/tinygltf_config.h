// tinygltf as this project builds it (tiny_gltf_impl.cpp): without image decoding or writing, so
// every file that includes it must see the same configuration.
#pragma once

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
