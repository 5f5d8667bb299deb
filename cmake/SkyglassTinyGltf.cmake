# skyglass_tinygltf: the glTF parser every loader target links.
#
# Normally Debian's libtinygltf.so (TinyGLTF::TinyGLTF). Sanitizer and fuzz
# builds compile the same header (Debian ships the implementation in it) into
# a static library instead, so AddressSanitizer sees tinygltf's and
# stb_image's memory accesses and libFuzzer gets coverage from the JSON and
# GLB parsing, which is where most of a malformed file's bytes are read.
option(SKYGLASS_TINYGLTF_FROM_HEADER
  "Compile tinygltf from its header (instrumented) instead of linking libtinygltf.so"
  OFF)
if(SKYGLASS_SANITIZE OR SKYGLASS_FUZZ)
  set(SKYGLASS_TINYGLTF_FROM_HEADER ON)
endif()

if(SKYGLASS_TINYGLTF_FROM_HEADER)
  find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
  add_library(skyglass_tinygltf STATIC ${PROJECT_SOURCE_DIR}/cmake/tinygltf_impl.cpp)
  target_include_directories(skyglass_tinygltf SYSTEM PUBLIC ${TINYGLTF_INCLUDE_DIR} ${STB_INCLUDE_DIR})
  target_link_libraries(skyglass_tinygltf PUBLIC nlohmann_json::nlohmann_json)
else()
  add_library(skyglass_tinygltf INTERFACE)
  target_link_libraries(skyglass_tinygltf INTERFACE TinyGLTF::TinyGLTF)
endif()
