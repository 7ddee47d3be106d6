// Golden comparison: tolerance per channel, fraction of differing pixels, diff images.
#include "render/image_compare.h"

#include <gtest/gtest.h>

namespace teleopsim::render {
namespace {

Image Filled(int w, int h, Rgba c) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      image.set(x, y, c);
    }
  }
  return image;
}

TEST(ImageCompare, IdenticalImagesMatchExactly) {
  const Image a = Filled(10, 10, {10, 20, 30, 255});
  const CompareResult r = CompareImages(a, a, {});
  EXPECT_TRUE(r.matches);
  EXPECT_EQ(r.differing_pixels, 0);
  EXPECT_EQ(r.max_channel_difference, 0);
}

TEST(ImageCompare, ChannelToleranceAndFractionBothApply) {
  const Image expected = Filled(10, 10, {100, 100, 100, 255});
  Image actual = expected;
  actual.set(0, 0, {104, 100, 100, 255});  // within a tolerance of 4
  actual.set(1, 0, {100, 90, 100, 255});   // beyond it
  const CompareResult r = CompareImages(actual, expected, {4, 0.01});
  EXPECT_EQ(r.differing_pixels, 1);
  EXPECT_DOUBLE_EQ(r.differing_fraction, 0.01);
  EXPECT_EQ(r.max_channel_difference, 10);
  EXPECT_TRUE(r.matches);
  EXPECT_FALSE(CompareImages(actual, expected, {4, 0.005}).matches);
  EXPECT_FALSE(CompareImages(actual, expected, {3, 0.01}).matches);
}

TEST(ImageCompare, DifferentSizesNeverMatch) {
  const CompareResult r = CompareImages(Image(4, 4), Image(4, 5), {255, 1.0});
  EXPECT_FALSE(r.same_size);
  EXPECT_FALSE(r.matches);
  const Image diff = DiffImage(Image(4, 4), Image(4, 5), 1);
  EXPECT_EQ(diff.height, 5);
  EXPECT_EQ(diff.at(0, 4), (Rgba{255, 0, 255, 255}));
}

TEST(ImageCompare, DiffIsAmplifiedAndOpaque) {
  const Image a = Filled(2, 1, {100, 100, 100, 255});
  Image b = a;
  b.set(1, 0, {103, 100, 0, 0});
  const Image diff = DiffImage(a, b, 16);
  EXPECT_EQ(diff.at(0, 0), (Rgba{0, 0, 0, 255}));
  EXPECT_EQ(diff.at(1, 0), (Rgba{48, 0, 255, 255}));
}

}  // namespace
}  // namespace teleopsim::render
