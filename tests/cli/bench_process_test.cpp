// skyglass-bench smoke runs at tiny sizes: the header names device, driver,
// commit (and resolution); the Markdown table has one row per case whose
// numbers are finite and positive; the CSV has the same rows. No timing is
// asserted, only that the figures exist and are sane.
#include "engine/io/png.hpp"
#include "tests/cli/process_support.hpp"

#include <cmath>
#include <map>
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
                                      "--orders 1,2,adaptive --wavelengths 3,6 --csv " + csv.string(),
                                      dir / "log.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* key : {"- device: ", "- driver: ", "- commit: "})
    EXPECT_NE(r.output.find(key), std::string::npos) << key << " missing in\n" << r.output;

  // Table rows: | preset | size | scattering | format | orders | used | 8 steps | total | MiB | wavelengths |
  size_t rows = 0;
  std::stringstream out(r.output);
  for (std::string line; std::getline(out, line);) {
    if (line.rfind("| default |", 0) != 0) continue;
    const std::vector<std::string> c = cells(line, '|');  // c[0] is the empty cell before the first '|'
    ASSERT_EQ(c.size(), 18u) << line;
    const int used = std::stoi(c[6]);
    EXPECT_GE(used, 1) << line;
    if (c[5] != "adaptive") {
      EXPECT_EQ(std::to_string(used), c[5]) << line;
    }
    for (size_t i = 7; i < 17; ++i) {
      const double v = std::stod(c[i]);
      EXPECT_TRUE(std::isfinite(v) && v >= 0.0) << line;
    }
    EXPECT_GT(std::stod(c[7]), 0.0) << "transmittance ran: " << line;
    EXPECT_GT(std::stod(c[15]), 0.0) << "total: " << line;
    EXPECT_GT(std::stod(c[16]), 0.0) << "LUT MiB: " << line;
    // The bands' projection runs exactly when there are more than 3 wavelengths.
    EXPECT_EQ(std::stod(c[14]) > 0.0, c[17] == "6") << "projection: " << line;
    ++rows;
  }
  EXPECT_EQ(rows, 2u * 2u * (3u + 2u)) << r.output;  // adaptive runs with 3 wavelengths only

  std::ifstream f(csv);
  std::string header, line;
  ASSERT_TRUE(std::getline(f, header));
  EXPECT_EQ(cells(header, ',').size(), 13u) << header;
  size_t csv_rows = 0, totals = 0;
  while (std::getline(f, line)) {
    const std::vector<std::string> c = cells(line, ',');
    ASSERT_EQ(c.size(), 13u) << line;
    const double ms = std::stod(c[10]);
    EXPECT_TRUE(std::isfinite(ms) && ms >= 0.0) << line;
    if (c[9] == "total") {
      EXPECT_GT(ms, 0.0) << line;
      ++totals;
    }
    ++csv_rows;
  }
  EXPECT_EQ(totals, rows);
  EXPECT_EQ(csv_rows, rows * 9u);  // 8 steps + total per case
  fs::remove_all(dir);
}

// The Markdown rows starting with `first_cell` and the CSV rows of `csv`, as
// cells (Markdown: without the empty cells outside the outer pipes).
std::vector<std::vector<std::string>> markdown_rows(const std::string& output, const std::string& first_cell) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream out(output);
  for (std::string line; std::getline(out, line);) {
    if (line.rfind("| " + first_cell + " |", 0) != 0) continue;
    std::vector<std::string> c = cells(line, '|');
    c.erase(c.begin());  // before the first '|'
    rows.push_back(c);
  }
  return rows;
}

std::vector<std::vector<std::string>> csv_rows(const fs::path& csv, std::vector<std::string>& header) {
  std::ifstream f(csv);
  std::string line;
  std::vector<std::vector<std::string>> rows;
  if (!std::getline(f, line)) return rows;
  header = cells(line, ',');
  while (std::getline(f, line)) rows.push_back(cells(line, ','));
  return rows;
}

double number(const std::string& cell) {
  size_t used = 0;
  const double v = std::stod(cell, &used);
  EXPECT_EQ(used, cell.size()) << "'" << cell << "' is not a number";
  return v;
}

void expect_header(const std::string& output, const std::string& resolution) {
  for (const std::string& key : std::vector<std::string>{"- device: ", "- driver: ", "- commit: ", "- resolution: " + resolution})
    EXPECT_NE(output.find(key), std::string::npos) << key << " missing in\n" << output;
}

// Markdown and CSV hold the same table.
void expect_same_table(const std::vector<std::vector<std::string>>& md, const std::vector<std::vector<std::string>>& csv,
                       size_t columns) {
  ASSERT_EQ(md.size(), csv.size());
  for (size_t i = 0; i < md.size(); ++i) {
    ASSERT_EQ(md[i].size(), columns);
    EXPECT_EQ(md[i], csv[i]);
  }
}

TEST(BenchProcessTest, FramesSmokeRunPrintsTableAndCsv) {
  const fs::path dir = fresh_test_dir("skyglass-bench-");
  const fs::path csv = dir / "frames.csv";
  const ProcessResult r = run_process(SKYGLASS_BENCH_EXECUTABLE,
                                      "frames --width 64 --height 36 --warmup 1 --frames 2 --pass-frames 1 "
                                      "--scenes teapots --views front --techniques wboit,linked-list --sky-paths full,fast --csv " +
                                          csv.string(),
                                      dir / "log.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_header(r.output, "64x36");
  std::vector<std::string> header;
  const auto md = markdown_rows(r.output, "teapots"), rows = csv_rows(csv, header);
  ASSERT_EQ(header.size(), 16u);
  EXPECT_EQ(header[8], "avg_ms");
  EXPECT_EQ(header[14], "atmosphere_over_plain");
  // 2 techniques x (plain once, atmosphere on each of the 2 sky paths).
  ASSERT_EQ(md.size(), 2u * 3u) << r.output;
  expect_same_table(md, rows, 16);
  std::map<std::string, int> rows_per_variant;
  for (const auto& c : md) {
    EXPECT_EQ(c[1], "front");
    const bool plain = c[4] == "plain";
    ++rows_per_variant[c[2] + "/" + c[4] + "/" + c[3]];
    EXPECT_EQ(c[3] == "-", plain) << "plain rows have no sky path, atmosphere rows name theirs";
    EXPECT_EQ(c[5] + "x" + c[6], "64x36");
    EXPECT_EQ(c[7], "2");
    EXPECT_EQ(c[14] == "-", plain) << "the overhead ratio is on the atmosphere rows";
    for (size_t i = 8; i <= (plain ? 13u : 14u); ++i) {
      const double v = number(c[i]);
      EXPECT_TRUE(std::isfinite(v) && v > 0.0) << header[i] << " in " << c[i];
    }
    EXPECT_LE(number(c[9]), number(c[8]));   // min <= avg
    EXPECT_LE(number(c[8]), number(c[10]));  // avg <= max
    // Pass medians: "name ms; name ms; ...", the G-buffer, lighting and transparency among them.
    std::map<std::string, double> passes;
    for (const std::string& p : cells(c[15], ';')) {
      const size_t space = p.rfind(' ');
      ASSERT_NE(space, std::string::npos) << c[15];
      const double ms = number(p.substr(space + 1));
      EXPECT_TRUE(std::isfinite(ms) && ms >= 0.0) << p;
      passes[p.substr(0, space)] = ms;
    }
    EXPECT_TRUE(passes.count("gbuffer") && passes.count("lighting")) << c[15];
    EXPECT_TRUE(passes.count(c[2] == "wboit" ? "transparency.wboit.accumulate" : "list.insert")) << c[15];
  }
  for (const char* t : {"wboit", "linked-list"})
    for (const char* v : {"/plain/-", "/atmosphere/full", "/atmosphere/fast"})
      EXPECT_EQ(rows_per_variant[std::string(t) + v], 1) << t << v;
  fs::remove_all(dir);
}

TEST(BenchProcessTest, QualitySmokeRunMeasuresErrorsAndWritesDifferenceImages) {
  const fs::path dir = fresh_test_dir("skyglass-bench-");
  const fs::path csv = dir / "quality.csv";
  const ProcessResult r = run_process(SKYGLASS_BENCH_EXECUTABLE,
                                      "quality --width 64 --height 36 --scenes teapots --views front "
                                      "--techniques forward,wboit --out-dir " + (dir / "images").string() +
                                          " --csv " + csv.string(),
                                      dir / "log.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_header(r.output, "64x36");
  std::vector<std::string> header;
  const auto md = markdown_rows(r.output, "teapots"), rows = csv_rows(csv, header);
  ASSERT_EQ(header.size(), 15u);
  ASSERT_EQ(md.size(), 2u) << r.output;
  expect_same_table(md, rows, 15);
  for (const auto& c : md) {
    // rmse, rmse_rel, max_abs, max_abs_rel, psnr_db, ssim: WBOIT and sorted-by-object
    // forward blending both differ from the exact reference somewhere.
    for (size_t i = 7; i <= 12; ++i) {
      const double v = number(c[i]);
      EXPECT_TRUE(std::isfinite(v) && v > 0.0) << header[i] << " = " << c[i];
    }
    EXPECT_LE(number(c[7]), number(c[9])) << "RMSE <= max";
    EXPECT_LE(number(c[12]), 1.0) << "SSIM";
    uint32_t w = 0, h = 0;
    EXPECT_GE(number(c[13]), 0.0) << "non-finite pixels";
    const std::vector<uint8_t> diff = io::read_png(dir / "images" / c[14], w, h);
    EXPECT_EQ(w, 64u);
    EXPECT_EQ(h, 36u);
    EXPECT_TRUE(fs::exists(dir / "images" / ("teapots-front-" + c[2] + ".png")));
  }
  EXPECT_TRUE(fs::exists(dir / "images" / "teapots-front-reference.png"));
  fs::remove_all(dir);
}

TEST(BenchProcessTest, TradeSmokeRunMeasuresAgainstTheFinestSetting) {
  const fs::path dir = fresh_test_dir("skyglass-bench-");
  const fs::path csv = dir / "trade.csv";
  const ProcessResult r = run_process(SKYGLASS_BENCH_EXECUTABLE,
                                      "trade --width 64 --height 36 --scene traffic --views road_ahead,windshield "
                                      "--base 4,8,4,2 --sizes half,default --formats fp16 --orders 1 --pass-frames 1 "
                                      "--sky-paths full,fast --csv " + csv.string(),
                                      dir / "log.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_header(r.output, "64x36");
  std::vector<std::string> header;
  const auto rows = csv_rows(csv, header);
  ASSERT_EQ(header.size(), 14u);
  EXPECT_EQ(header[11], "rmse_rel_road_ahead");
  EXPECT_EQ(header[13], "preset");
  for (const auto& row : rows) EXPECT_EQ(row[13], "default") << "no --presets: LutSettings{} only";
  // The finest (default fp32, 1 order) first, then half fp16 and default fp16;
  // then the same three tables on the fast sky path, against the same reference.
  ASSERT_EQ(rows.size(), 6u) << r.output;
  EXPECT_EQ(rows[0][0], "default (reference)");
  EXPECT_EQ(rows[0][1], "4x8x4x2");
  EXPECT_EQ(rows[1][1], "2x4x2x2");
  std::vector<std::vector<std::string>> md = markdown_rows(r.output, "half");
  for (const auto& m : markdown_rows(r.output, "default")) md.push_back(m);
  for (const auto& m : markdown_rows(r.output, "default (reference)")) md.insert(md.begin(), m);
  // Markdown rows in the order collected: the reference, the "half" rows, the "default" rows.
  expect_same_table(md, {rows[0], rows[1], rows[4], rows[2], rows[3], rows[5]}, 14);
  for (size_t row = 0; row < 3; ++row) {
    const auto& c = rows[row];
    EXPECT_EQ(c[5], "full");
    for (size_t i = 6; i <= 8; ++i) {  // precompute ms, lighting ms, MiB
      const double v = number(c[i]);
      EXPECT_TRUE(std::isfinite(v) && v > 0.0) << header[i] << " = " << c[i];
    }
    for (size_t i = 9; i <= 12; ++i) {  // errors: 0 for the reference itself, positive for coarser tables
      const double v = number(c[i]);
      EXPECT_TRUE(std::isfinite(v)) << header[i];
      if (row == 0) {
        EXPECT_EQ(v, 0.0) << header[i];
      } else {
        EXPECT_GT(v, 0.0) << header[i] << " of " << c[0] << " " << c[2];
      }
    }
  }
  EXPECT_LT(number(rows[1][8]), number(rows[2][8])) << "half tables take less memory";
  for (size_t row = 3; row < 6; ++row) {
    const auto& c = rows[row];
    EXPECT_EQ(c[5], "fast");
    EXPECT_EQ(c[1], rows[row - 3][1]) << "the fast rows repeat the full rows' tables";
    for (size_t i = 6; i <= 8; ++i) EXPECT_GT(number(c[i]), 0.0) << header[i];
    // The sky grid queries the shared tables: the fast path's finest tables are the reference's.
    EXPECT_EQ(number(c[9]), number(rows[row - 3][9])) << header[9];
    // Its images are the per-frame LUTs' approximation: never exactly the reference.
    for (size_t i = 11; i <= 12; ++i) EXPECT_GT(number(c[i]), 0.0) << header[i] << " of fast " << c[0];
  }
  fs::remove_all(dir);
}

TEST(BenchProcessTest, LutCacheSmokeRunTimesColdWarmAndPlainProcesses) {
  const fs::path dir = fresh_test_dir("skyglass-bench-");
  const fs::path csv = dir / "lut_cache.csv";
  const ProcessResult r = run_process(SKYGLASS_BENCH_EXECUTABLE,
                                      "lut-cache --runs 1 --width 32 --height 18 --render-args "
                                      "'--scattering-size 8,16,8,4 --density-directions 4 --orders 2' --csv " +
                                          csv.string(),
                                      dir / "log.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* key : {"- device: ", "- driver: ", "- commit: ", "- command: "})
    EXPECT_NE(r.output.find(key), std::string::npos) << key << " missing in\n" << r.output;
  std::map<std::string, int> rows;
  std::ifstream f(csv);
  std::string line;
  std::getline(f, line);
  EXPECT_EQ(line, "case,run,wall_s");
  while (std::getline(f, line)) {
    const std::vector<std::string> c = cells(line, ',');
    ASSERT_EQ(c.size(), 3u) << line;
    const double s = std::stod(c[2]);
    EXPECT_TRUE(std::isfinite(s) && s > 0.0) << line;
    ++rows[c[0]];
  }
  // One run and the median of each case.
  EXPECT_EQ(rows, (std::map<std::string, int>{{"atmosphere_off", 2}, {"cold", 2}, {"warm", 2}}));
  fs::remove_all(dir);
}

TEST(BenchProcessTest, UnknownValuesExitWithUsage) {
  const fs::path dir = fresh_test_dir("skyglass-bench-");
  const ProcessResult r = run_process(SKYGLASS_BENCH_EXECUTABLE, "precompute --sizes huge", dir / "log.txt");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("huge"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("usage"), std::string::npos) << r.output;
  for (const char* args : {"frames --techniques nonsense", "quality --views no_such_view", "trade --views a",
                           "frames --scene-dir /nonexistent", "frames --width 0", "lut-cache --skyglass /nonexistent",
                           "lut-cache --runs 0", "nonsense"}) {
    const ProcessResult bad = run_process(SKYGLASS_BENCH_EXECUTABLE, args, dir / "log.txt");
    EXPECT_EQ(bad.exit_code, 2) << args << "\n" << bad.output;
    EXPECT_NE(bad.output.find("usage"), std::string::npos) << args << "\n" << bad.output;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace skyglass::test
