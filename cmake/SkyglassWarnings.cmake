# Warnings are errors on our own code (never on the third-party headers, which
# come in as SYSTEM includes through their imported targets).
# -Wno-missing-field-initializers: `VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};` is the
# idiomatic way to zero a Vulkan struct and set its sType; C++ guarantees the
# remaining members are value-initialized, so that warning only adds noise.
function(skyglass_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion -Wno-missing-field-initializers -Werror)
endfunction()

# Our libraries include each other from the repository root:
#   #include "engine/core/context.hpp", #include "rendergraph/graph.hpp".
function(skyglass_library target)
  add_library(${target} ${ARGN})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  skyglass_warnings(${target})
endfunction()
