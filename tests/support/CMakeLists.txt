# skyglass_test_support: the VulkanTest fixture (one validated Context per test
# process) for every test suite that touches Vulkan.
skyglass_library(skyglass_test_support STATIC vulkan_test.cpp)
target_link_libraries(skyglass_test_support PUBLIC skyglass_core GTest::gtest)
