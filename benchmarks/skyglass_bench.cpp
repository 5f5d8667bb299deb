// skyglass-bench: the engine's benchmarks, one subcommand each (issue 9 adds more).
// Every subcommand prints a header naming the device, driver and commit, a
// Markdown table on stdout, and CSV with --csv FILE. Numbers come from wall
// clocks: lavapipe's timestamps are unreliable around compute (lavapipe.md).
#include "benchmarks/precompute_bench.hpp"

#include <exception>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cerr << "usage: skyglass-bench precompute [options]   (skyglass-bench precompute --help)\n";
    return args.empty() ? 2 : 0;
  }
  try {
    if (args[0] == "precompute") return skyglass::bench::run_precompute(std::vector<std::string>(args.begin() + 1, args.end()));
    std::cerr << "skyglass-bench: unknown subcommand '" << args[0] << "' (known: precompute)\n";
    return 2;
  } catch (const skyglass::bench::UsageError& e) {
    std::cerr << "skyglass-bench: " << e.what() << "\n" << skyglass::bench::precompute_usage();
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "skyglass-bench: error: " << e.what() << "\n";
    return 1;
  }
}
