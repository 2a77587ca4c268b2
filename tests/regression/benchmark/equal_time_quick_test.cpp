// tools/bench/equal_time.py --quick, as CI runs it: it exits 0, writes table.md, errors.csv and
// each scene's plot and image sheet, and every error it reports is finite and positive (the
// reference estimate where the scene has a reference and the mode is all paths, the two-render
// estimate everywhere), with a positive time and sample count. No timing is asserted. And the
// same for tools/bench/error_split.py --quick.
#include "common/paths.h"
#include "common/scratch.h"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace {

std::vector<std::map<std::string, std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

bool finitePositive(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && std::isfinite(v) && v > 0.0;
}

// Runs tools/bench/<script> --quick with this build and ../shared, writing into `out`; returns
// the exit status, with the script's output in `log`.
int runQuick(const std::string& script, const lptest::ScratchDir& out, std::string& log) {
  const std::string cmd = "/usr/bin/python3 " + lptest::sourceDir() + "/tools/bench/" + script + " --quick --build " +
                          lptest::binaryDir() + " --shared " + lptest::sharedDir() + " --out " + out.path.string() +
                          " > " + out.file("log.txt") + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(out.file("log.txt"));
  log.assign((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return status;
}

TEST(EqualTimeBenchmark, QuickRunWritesItsFilesWithFinitePositiveErrors) {
  LP_REQUIRE_SHARED();
  const lptest::ScratchDir out("equal-time");
  std::string text;
  ASSERT_EQ(runQuick("equal_time.py", out, text), 0) << text;

  for (const char* scene : {"veach-ajar", "cornell-box"}) {
    for (const std::string suffix : {"-error-vs-time.png", "-sheet.png"})
      EXPECT_TRUE(std::filesystem::file_size(out.file(scene + suffix)) > 1000) << scene << suffix;
  }
  std::ifstream table(out.file("table.md"));
  const std::string md((std::istreambuf_iterator<char>(table)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("E_B/E_P"), std::string::npos);
  // Table 5.1's row of each scene: BDPT, PCBPT, E_B/E_P, then the same for inner paths, all
  // finite and positive.
  for (const std::string scene : {"veach-ajar", "cornell-box"}) {
    const size_t at = md.find("| " + scene + " | ");
    ASSERT_NE(at, std::string::npos) << scene << "\n" << md;
    std::stringstream row(md.substr(at + 1, md.find('\n', at) - at - 1));
    std::vector<std::string> cells;
    for (std::string cell; std::getline(row, cell, '|');) {
      const size_t first = cell.find_first_not_of(' ');
      cells.push_back(first == std::string::npos ? "" : cell.substr(first, cell.find_last_not_of(' ') - first + 1));
    }
    ASSERT_GE(cells.size(), 7u) << scene;
    for (size_t i = 1; i <= 6; ++i) EXPECT_TRUE(finitePositive(cells[i])) << scene << " column " << i << ": " << cells[i];
  }

  const auto rows = readCsv(out.file("errors.csv"));
  // 2 scenes x (3 integrators all + 2 inner) x (3 checkpoints + the budget).
  ASSERT_EQ(rows.size(), 2u * 5u * 4u);
  for (const auto& r : rows) {
    const std::string where = r.at("scene") + " " + r.at("mode") + " " + r.at("integrator") + " " + r.at("budget_s");
    EXPECT_TRUE(finitePositive(r.at("nrmse_pair"))) << where << ": " << r.at("nrmse_pair");
    EXPECT_TRUE(finitePositive(r.at("relmse_pair"))) << where;
    EXPECT_TRUE(finitePositive(r.at("seconds"))) << where;
    EXPECT_TRUE(finitePositive(r.at("spp"))) << where;
    if (r.at("mode") == "all") {  // both quick scenes have references
      EXPECT_TRUE(finitePositive(r.at("nrmse_ref"))) << where << ": " << r.at("nrmse_ref");
      EXPECT_TRUE(finitePositive(r.at("relmse_ref"))) << where;
    }
  }
}

// tools/bench/error_split.py --quick: it exits 0 and writes error-split.md and .csv, with a
// finite positive pass time, variance (image, inner part, boundary part) and predicted ratio for
// both integrators. No timing is asserted.
TEST(ErrorSplit, QuickRunWritesFinitePositiveVariances) {
  LP_REQUIRE_SHARED();
  const lptest::ScratchDir out("error-split");
  std::string text;
  ASSERT_EQ(runQuick("error_split.py", out, text), 0) << text;
  EXPECT_TRUE(std::filesystem::file_size(out.file("error-split.md")) > 500);
  const auto rows = readCsv(out.file("error-split.csv"));
  ASSERT_EQ(rows.size(), 2u) << "the Cornell box, bdpt and pcbpt";
  for (const auto& r : rows) {
    for (const char* column : {"seconds_per_pass", "v_all", "v_inner", "v_boundary", "inner_share", "predicted_all",
                               "predicted_inner"})
      EXPECT_TRUE(finitePositive(r.at(column))) << r.at("integrator") << " " << column << ": " << r.at(column);
    EXPECT_LT(std::strtod(r.at("inner_share").c_str(), nullptr), 1.0) << r.at("integrator");
  }
}

}  // namespace
