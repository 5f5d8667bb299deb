#pragma once
// What every skyglass-bench subcommand shares: argument helpers that fail with a
// usage message, the output header (device, driver, commit, resolution), a
// Markdown table that is written to CSV with the same columns, and medians.
#include <cstdint>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace skyglass {
class Engine;
namespace core {
class Context;
struct ContextOptions;
}  // namespace core
}  // namespace skyglass

namespace skyglass::bench {

/// A bad command line: main() prints the message and the subcommand's usage, exit 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "a,b,c" -> {"a", "b", "c"} (empty items dropped).
std::vector<std::string> split(const std::string& s);
/// A positive integer, or UsageError naming the flag.
uint32_t to_uint(const std::string& flag, const std::string& v);
/// A finite number > 0, or UsageError naming the flag.
double to_positive(const std::string& flag, const std::string& v);
/// UsageError unless every value is one of `allowed` (or, with allow_integers, a positive integer).
void check_values(const std::string& flag, const std::vector<std::string>& values,
                  const std::vector<std::string>& allowed, bool allow_integers);

/// The median of `v` (the upper one for an even count; 0 for none).
double median(std::vector<double> v);

/// `git describe` of the source tree, "unknown" outside a checkout.
std::string source_commit();

/// Prints "# skyglass-bench <title>" and the header list: device, driver,
/// commit, date, LP_NUM_THREADS, validation, then `lines` ("key: value" each).
void print_header(const std::string& title, const Engine& engine, const std::vector<std::string>& lines);
/// The same for the table benchmarks, which drive the atmosphere's nodes on a
/// core::Context of their own instead of rendering frames.
void print_header(const std::string& title, const core::Context& ctx, const std::vector<std::string>& lines);

/// A table printed as Markdown on stdout row by row (so a long run shows
/// progress) and, with a path, written as CSV with the same columns. Cells must
/// not hold commas (CSV is written unquoted).
class ResultTable {
 public:
  ResultTable(std::vector<std::string> columns, const std::string& csv_path);
  void add(const std::vector<std::string>& cells);
  /// Flushes the CSV; throws when it could not be written.
  void finish();

 private:
  std::vector<std::string> columns_;
  std::string csv_path_;
  std::unique_ptr<std::ofstream> csv_;
};

/// printf-style formatting of one number for a cell ("%.2f" and the like).
std::string cell(const char* format, double v);

/// Prints `usage` and returns true when `args` holds --help or -h.
bool print_usage_if_asked(const std::vector<std::string>& args, const std::string& usage);

/// The environment's context options (SKYGLASS_VALIDATION, SKYGLASS_DEVICE)
/// without the device banner: the output header names the device instead.
core::ContextOptions quiet_context_options();

/// Exit code of a subcommand: 0, or 3 (with a message) when validation reported messages.
int validation_exit_code(core::Context& ctx);

}  // namespace skyglass::bench
