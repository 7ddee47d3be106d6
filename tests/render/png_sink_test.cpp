// PNG sink: row order, round trip, atomic replacement, clear errors.
#include "render/png_sink.h"

#include <gtest/gtest.h>
#include <stb_image.h>

#include <filesystem>

namespace teleopsim::render {
namespace {

const std::filesystem::path kDir = std::filesystem::path(TELEOPSIM_RENDER_ARTIFACT_DIR) / "png";

Image TopRedBottomBlue() {
  Image image(4, 3);
  for (int x = 0; x < 4; ++x) {
    image.set(x, 0, {255, 0, 0, 255});
    image.set(x, 1, {0, 255, 0, 128});
    image.set(x, 2, {0, 0, 255, 255});
  }
  return image;
}

TEST(PngSink, FirstRowOfTheFileIsTheTopRow) {
  const std::filesystem::path path = kDir / "rows.png";
  WritePng(path, TopRedBottomBlue());
  // decode with stb directly: PNG stores the top row first
  int w = 0;
  int h = 0;
  int n = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  ASSERT_NE(data, nullptr);
  EXPECT_EQ(w, 4);
  EXPECT_EQ(h, 3);
  EXPECT_EQ(data[0], 255);
  EXPECT_EQ(data[2], 0);
  EXPECT_EQ(data[(2 * 4) * 4 + 2], 255);
  stbi_image_free(data);
}

TEST(PngSink, RoundTripKeepsEveryByte) {
  const std::filesystem::path path = kDir / "round_trip.png";
  const Image image = TopRedBottomBlue();
  WritePng(path, image);
  const Image back = ReadPng(path);
  EXPECT_EQ(back.width, image.width);
  EXPECT_EQ(back.height, image.height);
  EXPECT_EQ(back.rgba, image.rgba);
}

TEST(PngSink, ReplacesAnExistingFileAndLeavesNoTemporary) {
  const std::filesystem::path dir = kDir / "atomic";
  std::filesystem::remove_all(dir);
  const std::filesystem::path path = dir / "nested" / "snapshot_1.000.png";
  WritePng(path, Image(2, 2));
  WritePng(path, TopRedBottomBlue());
  EXPECT_EQ(ReadPng(path).width, 4);
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(path.parent_path())) {
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(PngSink, ErrorsNameThePath) {
  try {
    ReadPng(kDir / "does_not_exist.png");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does_not_exist.png"), std::string::npos);
  }
  EXPECT_THROW(WritePng(kDir / "empty.png", Image()), std::runtime_error);
}

}  // namespace
}  // namespace teleopsim::render
