// The independent references in ../shared/references: each is the average of its two halves,
// and its channel means are the ones README.md states.
#include "common/paths.h"
#include "core/image/image.h"
#include "metrics/compare.h"
#include <gtest/gtest.h>
#include <fstream>
#include <sstream>

namespace {

std::string referencesDir() { return lptest::sharedDir() + "/references"; }

// Reference file names from refs.tsv (second column), skipping the header comment.
std::vector<std::string> referenceFiles() {
  std::ifstream in(referencesDir() + "/refs.tsv");
  std::vector<std::string> files;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string key, file;
    fields >> key >> file;
    files.push_back(file);
  }
  return files;
}

// "mean R, G, B" of README.md's Files table: the row starting "| `<file>` |", sixth column
// (field 6 after splitting at '|', field 0 being the empty text before the first bar).
std::vector<double> readmeMeans(const std::string& file) {
  std::ifstream in(referencesDir() + "/README.md");
  const std::string start = "| `" + file + "` |";
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(start, 0) != 0) continue;
    std::vector<std::string> columns;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, '|')) columns.push_back(cell);
    if (columns.size() < 7) break;
    std::vector<double> means;
    std::istringstream numbers(columns[6]);
    std::string number;
    while (std::getline(numbers, number, ',')) means.push_back(std::stod(number));
    return means;
  }
  return {};
}

std::string withSuffix(const std::string& file, const std::string& suffix) {
  return file.substr(0, file.size() - 4) + suffix + ".exr";
}

}  // namespace

TEST(SharedReferences, EachIsTheAverageOfItsHalvesAndHasTheStatedMeans) {
  LP_REQUIRE_SHARED();
  const std::vector<std::string> files = referenceFiles();
  ASSERT_EQ(files.size(), 7u);
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const lp::Image ref = lp::readImage(referencesDir() + "/" + file);
    const lp::Image halfA = lp::readImage(referencesDir() + "/" + withSuffix(file, "-halfA"));
    const lp::Image halfB = lp::readImage(referencesDir() + "/" + withSuffix(file, "-halfB"));
    ASSERT_EQ(ref.channels, 3);
    lp::requireSameShape(ref, file, halfA, "halfA");
    lp::requireSameShape(ref, file, halfB, "halfB");
    // (halfA + halfB) / 2 in double, rounded once to float, must be the stored value to within
    // one float rounding (half an ulp, plus one more if the writer rounded the sum first).
    double worstUlps = 0;
    for (size_t i = 0; i < ref.pixels.size(); ++i) {
      const double average = 0.5 * (double(halfA.pixels[i]) + double(halfB.pixels[i]));
      const double ulp = std::max(double(std::nextafter(std::abs(float(average)), INFINITY)) - std::abs(float(average)),
                                  double(std::numeric_limits<float>::denorm_min()));
      worstUlps = std::max(worstUlps, std::abs(double(ref.pixels[i]) - average) / ulp);
    }
    EXPECT_LE(worstUlps, 1.0);

    const std::vector<double> stated = readmeMeans(file), computed = lp::channelMeans(ref);
    ASSERT_EQ(stated.size(), 3u) << "no means row in README.md";
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(computed[c], stated[c], 0.5e-5 + 1e-9) << "channel " << c;
  }
}

TEST(SharedReferences, HalfToHalfRmseOfTheCornellBoxIsTheStatedOne) {
  LP_REQUIRE_SHARED();
  const std::string base = referencesDir() + "/cornell-box-bdpt-2048spp";
  const lp::ImageMetrics m = lp::compareImages(lp::readImage(base + "-halfA.exr"), lp::readImage(base + "-halfB.exr"));
  EXPECT_NEAR(m.rmse, 0.00306, 0.5e-5);  // README.md: half-to-half RMSE 0.00306
}
