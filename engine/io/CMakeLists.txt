# skyglass_io: image file output (EXR, PNG), always written atomically.
skyglass_library(skyglass_io STATIC
  atomic_write.cpp
  exr.cpp
  png.cpp)
# SYSTEM: the stb implementation is third-party code and must not trip -Werror.
target_include_directories(skyglass_io SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(skyglass_io PRIVATE OpenEXR::OpenEXR)
