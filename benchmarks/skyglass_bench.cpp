// skyglass-bench: the engine's benchmarks, one subcommand each. Every
// subcommand prints a header naming the device, driver, commit and resolution,
// a Markdown table on stdout, and CSV with --csv FILE. Numbers come from wall
// clocks: lavapipe's timestamps are unreliable around compute (lavapipe.md).
#include "benchmarks/bench_common.hpp"
#include "benchmarks/frames_bench.hpp"
#include "benchmarks/lut_cache_bench.hpp"
#include "benchmarks/precompute_bench.hpp"
#include "benchmarks/quality_bench.hpp"
#include "benchmarks/trade_bench.hpp"

#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace {

struct Subcommand {
  const char* name;
  int (*run)(const std::vector<std::string>&);
  std::string (*usage)();
  const char* what;
};

const Subcommand k_subcommands[] = {
    {"frames", skyglass::bench::run_frames, skyglass::bench::frames_usage,
     "frame times per scene view x transparency technique, plain and atmosphere (Fig. 7)"},
    {"quality", skyglass::bench::run_quality, skyglass::bench::quality_usage,
     "image error of each technique against the reference (Table 1), difference PNGs"},
    {"trade", skyglass::bench::run_trade, skyglass::bench::trade_usage,
     "atmosphere LUT settings: precompute and lighting time, memory, error vs the finest"},
    {"precompute", skyglass::bench::run_precompute, skyglass::bench::precompute_usage,
     "atmosphere precompute time per LUT step over orders x sizes x formats"},
    {"lut-cache", skyglass::bench::run_lut_cache, skyglass::bench::lut_cache_usage,
     "whole-process render time with the LUT cache cold, warm, and without the atmosphere"},
};

int usage(std::ostream& out) {
  out << "usage: skyglass-bench SUBCOMMAND [options]   (skyglass-bench SUBCOMMAND --help)\n";
  for (const Subcommand& s : k_subcommands) out << "  " << s.name << std::string(12 - std::string(s.name).size(), ' ') << s.what << "\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return usage(std::cerr);
  if (args[0] == "--help" || args[0] == "-h") {
    usage(std::cout);
    return 0;
  }
  for (const Subcommand& s : k_subcommands) {
    if (args[0] != s.name) continue;
    try {
      return s.run(std::vector<std::string>(args.begin() + 1, args.end()));
    } catch (const skyglass::bench::UsageError& e) {
      std::cerr << "skyglass-bench " << s.name << ": " << e.what() << "\n" << s.usage();
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "skyglass-bench " << s.name << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "skyglass-bench: unknown subcommand '" << args[0] << "'\n";
  return usage(std::cerr);
}
