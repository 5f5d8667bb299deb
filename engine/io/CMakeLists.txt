# skyglass_io: image file output (EXR, PNG), always written atomically, and the
# shared on-disk cache directory (file_cache).
skyglass_library(skyglass_io STATIC
  atomic_write.cpp
  file_cache.cpp
  exr.cpp
  png.cpp)
# SYSTEM: the stb implementation is third-party code and must not trip -Werror.
target_include_directories(skyglass_io SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(skyglass_io PRIVATE OpenEXR::OpenEXR)
