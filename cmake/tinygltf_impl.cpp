// tinygltf and its stb_image, compiled into this build (see
// SkyglassTinyGltf.cmake) instead of taken from libtinygltf.so / libstb.so.
// The stb functions are static, like engine/io/png.cpp's private copy, so the
// two cannot clash in one executable.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
