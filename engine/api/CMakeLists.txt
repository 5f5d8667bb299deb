# skyglass_engine (Skyglass::engine): the public, embeddable API over the
# renderer. A shared library, so a host links one file and sees only the
# headers in engine/include/skyglass/: the static layers below are linked in
# with their symbols hidden (--exclude-libs), and only SKYGLASS_API is exported.
find_package(Threads REQUIRED)
include(GNUInstallDirs)

# The same API as a static library, for the repository's own apps (CLI,
# samples, benchmarks) and the CPU tests of request checking (the shared
# library compiles the same files itself: --exclude-libs would hide the public
# CameraPose::look_at if it came from an archive).
skyglass_library(skyglass_api_internal STATIC engine.cpp frame_request.cpp half.cpp lens.cpp error.cpp names.cpp)
target_include_directories(skyglass_api_internal PUBLIC ${PROJECT_SOURCE_DIR}/engine/include)
target_compile_definitions(skyglass_api_internal PUBLIC SKYGLASS_BUILDING_ENGINE)
target_link_libraries(skyglass_api_internal PUBLIC skyglass_renderer skyglass_sun skyglass_scene Threads::Threads)

add_library(skyglass_engine SHARED engine.cpp error.cpp frame_request.cpp half.cpp lens.cpp names.cpp)
add_library(Skyglass::engine ALIAS skyglass_engine)
skyglass_warnings(skyglass_engine)
target_include_directories(skyglass_engine
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/engine/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_features(skyglass_engine INTERFACE cxx_std_17)
target_compile_definitions(skyglass_engine PRIVATE SKYGLASS_BUILDING_ENGINE)
target_link_libraries(skyglass_engine PRIVATE skyglass_renderer skyglass_sun skyglass_scene
  skyglass_core Threads::Threads)
target_link_options(skyglass_engine PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
set_target_properties(skyglass_engine PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME engine
  OUTPUT_NAME skyglass)

# find_package(Skyglass) -> Skyglass::engine (cmake/SkyglassConfig.cmake.in).
include(CMakePackageConfigHelpers)
install(TARGETS skyglass_engine EXPORT SkyglassTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/include/skyglass DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT SkyglassTargets NAMESPACE Skyglass:: FILE SkyglassTargets.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Skyglass)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/SkyglassConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/SkyglassConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Skyglass)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/SkyglassConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/SkyglassConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/SkyglassConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Skyglass)
