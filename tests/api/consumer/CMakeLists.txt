# A host project built against an installed Skyglass: the README's example.
cmake_minimum_required(VERSION 3.25)
project(skyglass_consumer LANGUAGES CXX)
find_package(Skyglass 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE Skyglass::engine)
