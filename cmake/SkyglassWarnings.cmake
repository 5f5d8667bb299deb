# The warning flags for our own code (never for the third-party headers, which
# come in as SYSTEM includes through their imported targets). They are errors
# only with SKYGLASS_WERROR=ON, which tools/build.sh and everything CI runs
# set: a consumer building Skyglass with another compiler or flags is not
# stopped by a warning that compiler invents. The flags are PRIVATE, so the
# installed Skyglass::engine passes none of them to its users.
# -Wno-missing-field-initializers: `VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};` is the
# idiomatic way to zero a Vulkan struct and set its sType; C++ guarantees the
# remaining members are value-initialized, so that warning only adds noise.
function(skyglass_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion -Wno-missing-field-initializers)
  if(SKYGLASS_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Our libraries include each other from the repository root:
#   #include "engine/core/context.hpp", #include "rendergraph/graph.hpp".
function(skyglass_library target)
  add_library(${target} ${ARGN})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  skyglass_warnings(${target})
endfunction()
