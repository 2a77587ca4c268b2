// Metrics and block averages on images small enough to compute by hand.
#include "core/error.h"
#include "metrics/compare.h"
#include "test_images.h"
#include <gtest/gtest.h>

namespace {

lp::Image fromValues(int width, int height, int channels, std::vector<float> values) {
  lp::Image image(width, height, channels);
  image.pixels = std::move(values);
  return image;
}

}  // namespace

TEST(ImageMetrics, HandComputedTwoPixelImages) {
  // Errors per value: (0, 1, 2) and (-1, 0, -2).
  const lp::Image a = fromValues(2, 1, 3, {1, 2, 3, 0, 0, 0});
  const lp::Image b = fromValues(2, 1, 3, {1, 1, 1, 1, 0, 2});
  const lp::ImageMetrics m = lp::compareImages(a, b);
  EXPECT_EQ(m.channels, 3);
  EXPECT_DOUBLE_EQ(m.mse, 10.0 / 6.0);
  EXPECT_DOUBLE_EQ(m.rmse, std::sqrt(10.0 / 6.0));
  EXPECT_DOUBLE_EQ(m.mae, 1.0);
  EXPECT_DOUBLE_EQ(m.maxAbsError, 2.0);
  EXPECT_DOUBLE_EQ(m.relativeMse, (1.0 / 1.01 + 4.0 / 1.01 + 1.0 / 1.01 + 0.0 / 0.01 + 4.0 / 4.01) / 6.0);
  EXPECT_EQ(m.meanA, (std::vector<double>{0.5, 1.0, 1.5}));
  EXPECT_EQ(m.meanB, (std::vector<double>{1.0, 0.5, 1.5}));
  EXPECT_EQ(m.nonFiniteValues, 0u);
}

TEST(ImageMetrics, AlphaIsIgnoredAndNaNIsCounted) {
  const lp::Image rgba = fromValues(1, 1, 4, {1, 1, 1, 0});
  const lp::Image rgb = fromValues(1, 1, 3, {1, 1, 2});
  EXPECT_DOUBLE_EQ(lp::compareImages(rgba, rgb).mse, 1.0 / 3.0);
  const lp::Image withNaN = fromValues(1, 1, 3, {1, NAN, 2});
  const lp::ImageMetrics m = lp::compareImages(withNaN, rgb);
  EXPECT_EQ(m.nonFiniteValues, 1u);
  EXPECT_TRUE(std::isnan(m.mse));
  EXPECT_TRUE(std::isnan(m.maxAbsError));
}

TEST(ImageMetrics, SizeMismatchNamesBothFilesAndSizes) {
  try {
    lp::compareImages(lp::Image(2, 1), lp::Image(3, 1), "ours.exr", "ref.exr");
    FAIL() << "no error";
  } catch (const lp::LoadError& e) {
    const std::string message = e.what();
    for (const char* part : {"ours.exr", "ref.exr", "2x1", "3x1"}) EXPECT_NE(message.find(part), std::string::npos) << message;
  }
  EXPECT_THROW(lp::compareImages(lp::Image(2, 2, 1), lp::Image(2, 2, 3)), lp::LoadError);
}

TEST(BlockAverage, PartialBorderBlocksAverageThePixelsTheyHave) {
  lp::Image image(5, 3, 2);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      image.at(x, y, 0) = float(x + 10 * y);
      image.at(x, y, 1) = 1.f;
    }
  const lp::Image blocks = lp::blockAverage(image, 2);
  ASSERT_EQ(blocks.width, 3);
  ASSERT_EQ(blocks.height, 2);
  ASSERT_EQ(blocks.channels, 2);
  EXPECT_FLOAT_EQ(blocks.at(0, 0, 0), 5.5f);   // x 0..1, y 0..1
  EXPECT_FLOAT_EQ(blocks.at(1, 0, 0), 7.5f);   // x 2..3, y 0..1
  EXPECT_FLOAT_EQ(blocks.at(2, 0, 0), 9.f);    // x 4 only, y 0..1
  EXPECT_FLOAT_EQ(blocks.at(0, 1, 0), 20.5f);  // x 0..1, y 2 only
  EXPECT_FLOAT_EQ(blocks.at(2, 1, 0), 24.f);   // the corner pixel alone
  for (float v : {blocks.at(0, 0, 1), blocks.at(2, 1, 1)}) EXPECT_FLOAT_EQ(v, 1.f);
  EXPECT_EQ(lp::blockAverage(image, 1).pixels, image.pixels);
  EXPECT_THROW(lp::blockAverage(image, 0), lp::LoadError);
}

TEST(DifferenceImages, AbsoluteDifferenceAndScaledAverage) {
  const lp::Image a = fromValues(2, 1, 3, {1, 2, 3, 0, 0, 0});
  const lp::Image b = fromValues(2, 1, 3, {1, 1, 1, 1, 0, 2});
  EXPECT_EQ(lp::absoluteDifference(a, b).pixels, (std::vector<float>{0, 1, 2, 1, 0, 2}));
  EXPECT_EQ(lp::scaledAverage(a, b, 2.0).pixels, (std::vector<float>{2, 3, 4, 1, 0, 2}));
  EXPECT_EQ(lp::channelMeans(a), (std::vector<double>{0.5, 1.0, 1.5}));
}
