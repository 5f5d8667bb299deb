// A transparency sample: the viewer (samples/viewer) with one technique,
// compiled once per technique with SKYGLASS_SAMPLE_TECHNIQUE set to its
// parse_technique() name (samples/CMakeLists.txt).
#include "samples/viewer/viewer.hpp"
#include "samples/viewer/viewer_options.hpp"

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#ifndef SKYGLASS_SAMPLE_TECHNIQUE
#error "define SKYGLASS_SAMPLE_TECHNIQUE (forward, wboit, inferred, linked-list)"
#endif

int main(int argc, char** argv) {
  using namespace skyglass::viewer;
  const std::string program = "skyglass-sample-" SKYGLASS_SAMPLE_TECHNIQUE;
  ViewerOptions options;
  try {
    options = parse_viewer_options(std::vector<std::string>(argv + 1, argv + argc), SKYGLASS_SAMPLE_TECHNIQUE,
                                   SKYGLASS_SAMPLE_DEFAULT_SCENE);
  } catch (const UsageError& e) {
    std::cerr << program << ": " << e.what() << "\n" << viewer_usage(program);
    return 2;
  }
  if (options.help) {
    std::cout << viewer_usage(program);
    return 0;
  }
  try {
    return run_viewer(options);
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return 1;
  }
}
