// `skyglass-bench precompute` smoke run at tiny sizes: the header names device,
// driver and commit; the Markdown table has one row per case with finite,
// positive totals; the CSV has one row per case and step. No timing is asserted.
#include "tests/cli/process_support.hpp"

#include <cmath>
#include <regex>
#include <vector>

namespace fs = std::filesystem;

namespace skyglass::test {
namespace {

std::vector<std::string> cells(const std::string& line, char separator) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, separator);) {
    const size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  return out;
}

TEST(BenchProcessTest, PrecomputeSmokeRunPrintsTableAndCsv) {
  const fs::path dir = fresh_test_dir("skyglass-bench-");
  const fs::path csv = dir / "precompute.csv";
  const ProcessResult r = run_process(SKYGLASS_BENCH_EXECUTABLE,
                                      "precompute --base 4,8,4,2 --sizes default,double --formats fp16,fp32 "
                                      "--orders 1,2,adaptive --csv " + csv.string(),
                                      dir / "log.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* key : {"- device: ", "- driver: ", "- commit: "})
    EXPECT_NE(r.output.find(key), std::string::npos) << key << " missing in\n" << r.output;

  // Table rows: | preset | size | scattering | format | orders | used | 7 steps | total | MiB |
  size_t rows = 0;
  std::stringstream out(r.output);
  for (std::string line; std::getline(out, line);) {
    if (line.rfind("| default |", 0) != 0) continue;
    const std::vector<std::string> c = cells(line, '|');  // c[0] is the empty cell before the first '|'
    ASSERT_EQ(c.size(), 16u) << line;
    const int used = std::stoi(c[6]);
    EXPECT_GE(used, 1) << line;
    if (c[5] != "adaptive") {
      EXPECT_EQ(std::to_string(used), c[5]) << line;
    }
    for (size_t i = 7; i < 16; ++i) {
      const double v = std::stod(c[i]);
      EXPECT_TRUE(std::isfinite(v) && v >= 0.0) << line;
    }
    EXPECT_GT(std::stod(c[7]), 0.0) << "transmittance ran: " << line;
    EXPECT_GT(std::stod(c[14]), 0.0) << "total: " << line;
    EXPECT_GT(std::stod(c[15]), 0.0) << "LUT MiB: " << line;
    ++rows;
  }
  EXPECT_EQ(rows, 2u * 2u * 3u) << r.output;

  std::ifstream f(csv);
  std::string header, line;
  ASSERT_TRUE(std::getline(f, header));
  EXPECT_EQ(cells(header, ',').size(), 12u) << header;
  size_t csv_rows = 0, totals = 0;
  while (std::getline(f, line)) {
    const std::vector<std::string> c = cells(line, ',');
    ASSERT_EQ(c.size(), 12u) << line;
    const double ms = std::stod(c[10]);
    EXPECT_TRUE(std::isfinite(ms) && ms >= 0.0) << line;
    if (c[9] == "total") {
      EXPECT_GT(ms, 0.0) << line;
      ++totals;
    }
    ++csv_rows;
  }
  EXPECT_EQ(totals, rows);
  EXPECT_EQ(csv_rows, rows * 8u);  // 7 steps + total per case
  fs::remove_all(dir);
}

TEST(BenchProcessTest, UnknownValuesExitWithUsage) {
  const fs::path dir = fresh_test_dir("skyglass-bench-");
  const ProcessResult r = run_process(SKYGLASS_BENCH_EXECUTABLE, "precompute --sizes huge", dir / "log.txt");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("huge"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("usage"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace skyglass::test
