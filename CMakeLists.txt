# Skyglass: a Vulkan render-graph engine for camera-in-the-loop ADAS testing.
cmake_minimum_required(VERSION 3.25)
project(Skyglass VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SKYGLASS_BUILD_TESTS "Build the GoogleTest suite" ON)
# The public engine library (engine/api) is a shared library built from the
# static layers below it, so every object must be position independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Off for consumers; tools/build.sh and CI turn it on (cmake/SkyglassWarnings.cmake).
option(SKYGLASS_WERROR "Treat warnings in Skyglass's own code as errors" OFF)
option(SKYGLASS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The libFuzzer targets in tests/fuzz (clang only; see tools/run-fuzz.sh).
option(SKYGLASS_FUZZ "Build the libFuzzer targets (clang, with ASan + UBSan)" OFF)

# Every dependency comes from a Debian 12 package (tools/install-deps.sh).
find_package(Vulkan 1.3 REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(glfw3 REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)

include(cmake/SkyglassWarnings.cmake)
include(cmake/SkyglassShaders.cmake)

if(SKYGLASS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SKYGLASS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SKYGLASS_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Every library gets coverage instrumentation; only the fuzz executables
  # link libFuzzer's main (-fsanitize=fuzzer, in tests/fuzz).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# After the sanitizer flags: add_compile_options only reaches targets made later.
include(cmake/SkyglassTinyGltf.cmake)

# Layers, bottom to top; nothing includes upward.
# (Each folder is added only once it has a CMakeLists.txt, so modules can be
# brought up one at a time.)
foreach(dir shaders engine/core rendergraph rendergraph/executor engine/scene engine/io engine/sun engine/atmosphere
            passes passes/atmosphere passes/transparency engine/renderer engine/api tools/cli tools/scenegen samples benchmarks)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(SKYGLASS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # The atmosphere tables' disk cache in tests (docs/lut-cache.md): tests run with
  # SKYGLASS_LUT_CACHE=off unless they test the cache (each on its own temporary
  # directory) or are smoke runs of whole programs, which share this directory.
  # It is emptied at the start of every ctest run that includes one of them, so
  # no run can pass on tables an earlier build left behind.
  set(SKYGLASS_TEST_LUT_CACHE ${CMAKE_BINARY_DIR}/test-lut-cache)
  add_test(NAME lut_cache.empty_shared_test_cache COMMAND ${CMAKE_COMMAND} -E rm -rf ${SKYGLASS_TEST_LUT_CACHE})
  set_tests_properties(lut_cache.empty_shared_test_cache PROPERTIES FIXTURES_SETUP skyglass_test_lut_cache)
  set(SKYGLASS_SHARED_LUT_CACHE_PROPERTIES FIXTURES_REQUIRED skyglass_test_lut_cache
      ENVIRONMENT_MODIFICATION "SKYGLASS_LUT_CACHE=set:${SKYGLASS_TEST_LUT_CACHE}")
  foreach(dir support rendergraph renderer core scene io sun atmosphere render transparency cli scenegen scenes soak api samples bench)
    if(EXISTS ${PROJECT_SOURCE_DIR}/tests/${dir}/CMakeLists.txt)
      add_subdirectory(tests/${dir})
    endif()
  endforeach()
endif()
if(SKYGLASS_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
