#include "benchmarks/bench_common.hpp"

#include "engine/core/context.hpp"
#include "engine/core/validation.hpp"
#include "skyglass/engine.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <sstream>

namespace skyglass::bench {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

uint32_t to_uint(const std::string& flag, const std::string& v) {
  uint32_t x = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (ec != std::errc() || end != v.data() + v.size() || x == 0)
    throw UsageError(flag + " expects positive integers, got '" + v + "'");
  return x;
}

double to_positive(const std::string& flag, const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(x) || !(x > 0.0))
    throw UsageError(flag + " expects a number > 0, got '" + v + "'");
  return x;
}

void check_values(const std::string& flag, const std::vector<std::string>& values,
                  const std::vector<std::string>& allowed, bool allow_integers) {
  if (values.empty()) throw UsageError(flag + " needs at least one value");
  for (const std::string& v : values) {
    bool ok = std::find(allowed.begin(), allowed.end(), v) != allowed.end();
    if (!ok && allow_integers) {
      (void)to_uint(flag, v);
      ok = true;
    }
    if (!ok) throw UsageError(flag + ": unknown value '" + v + "'");
  }
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::string source_commit() {
  std::string out;
  if (FILE* p = popen("git -C \"" SKYGLASS_SOURCE_DIR "\" describe --always --dirty --abbrev=12 2>/dev/null", "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

namespace {

void print_header_lines(const std::string& title, const std::string& device, const std::string& driver,
                        const std::string& vulkan, bool validation, const std::vector<std::string>& lines) {
  const char* threads = std::getenv("LP_NUM_THREADS");
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  std::printf("# skyglass-bench %s\n\n", title.c_str());
  std::printf("- device: %s\n- driver: %s (Vulkan %s)\n- commit: %s\n- date: %s\n- LP_NUM_THREADS: %s\n",
              device.c_str(), driver.c_str(), vulkan.c_str(), source_commit().c_str(), date,
              threads ? threads : "unset");
  std::printf("- validation: %s\n", validation ? "ON (timings are not representative)" : "off");
  for (const std::string& line : lines) std::printf("- %s\n", line.c_str());
  std::printf("\n");
  std::fflush(stdout);
}

}  // namespace

void print_header(const std::string& title, const Engine& engine, const std::vector<std::string>& lines) {
  const DeviceInfo d = engine.device();
  print_header_lines(title, d.name, d.driver, d.vulkan_version, engine.options().validation, lines);
}

void print_header(const std::string& title, const core::Context& ctx, const std::vector<std::string>& lines) {
  const core::DeviceInfo& info = ctx.info();
  print_header_lines(title, info.name, info.driver_name + " " + info.driver_info, info.api_version,
                     ctx.options().validation, lines);
}

ResultTable::ResultTable(std::vector<std::string> columns, const std::string& csv_path)
    : columns_(std::move(columns)), csv_path_(csv_path) {
  std::string md = "|", rule = "|", csv;
  for (size_t i = 0; i < columns_.size(); ++i) {
    md += " " + columns_[i] + " |";
    rule += "---|";
    csv += (i ? "," : "") + columns_[i];
  }
  std::printf("%s\n%s\n", md.c_str(), rule.c_str());
  std::fflush(stdout);
  if (!csv_path_.empty()) {
    csv_ = std::make_unique<std::ofstream>(csv_path_);
    if (!*csv_) throw std::runtime_error("cannot write " + csv_path_);
    *csv_ << csv << '\n';
  }
}

void ResultTable::add(const std::vector<std::string>& cells) {
  if (cells.size() != columns_.size())
    throw std::logic_error("ResultTable: " + std::to_string(cells.size()) + " cells for " +
                           std::to_string(columns_.size()) + " columns");
  std::string md = "|";
  for (const std::string& c : cells) md += " " + c + " |";
  std::printf("%s\n", md.c_str());
  std::fflush(stdout);
  if (csv_) {
    for (size_t i = 0; i < cells.size(); ++i) *csv_ << (i ? "," : "") << cells[i];
    *csv_ << std::endl;  // a long run that is stopped keeps the rows it finished
  }
}

void ResultTable::finish() {
  if (csv_ && !(*csv_ << std::flush)) throw std::runtime_error("cannot write " + csv_path_);
  std::printf("\n");
}

std::string cell(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

bool print_usage_if_asked(const std::vector<std::string>& args, const std::string& usage) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      std::cout << usage;
      return true;
    }
  return false;
}

core::ContextOptions quiet_context_options() {
  core::ContextOptions o = core::ContextOptions::from_environment();
  o.verbose = false;
  return o;
}

int validation_exit_code(core::Context& ctx) {
  if (ctx.options().validation && (ctx.validation().error_count() > 0 || ctx.validation().warning_count() > 0)) {
    std::cerr << "skyglass-bench: the validation layer reported " << ctx.validation().error_count() << " error(s) and "
              << ctx.validation().warning_count() << " warning(s)\n";
    return 3;
  }
  return 0;
}

}  // namespace skyglass::bench
