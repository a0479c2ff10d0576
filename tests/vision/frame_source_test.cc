#include "vision/frame_source.h"

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "common/error.h"
#include "synthetic_dataset.h"
#include "vision/hsv_color.h"

namespace softbench::vision {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

fs::path FreshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("softbench_frame_source_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  testing::RemoveAtExit(d);
  fs::create_directories(d);
  return d;
}

TEST(FrameSourceTest, StreamsAnImageFolderInNameOrder) {
  const fs::path d = FreshDir("order");
  cv::imwrite((d / "b.png").string(), cv::Mat(4, 6, CV_8UC3, cv::Scalar(0, 0, 2)));
  cv::imwrite((d / "a.jpg").string(), cv::Mat(4, 6, CV_8UC3, cv::Scalar(0, 0, 200)));
  cv::imwrite((d / "c.PNG").string(), cv::Mat(4, 6, CV_8UC1, cv::Scalar(9)));  // grey becomes BGR
  std::ofstream(d / "notes.txt") << "ignored";
  FrameSource src(d);
  EXPECT_EQ(src.kind(), InputKind::kImageFolder);
  EXPECT_EQ(src.frame_count(), 3);
  cv::Mat f;
  ASSERT_TRUE(src.Read(&f));
  EXPECT_GT(f.at<cv::Vec3b>(0, 0)[2], 150);  // a.jpg first
  ASSERT_TRUE(src.Read(&f));
  ASSERT_TRUE(src.Read(&f));
  EXPECT_EQ(f.type(), CV_8UC3);
  EXPECT_FALSE(src.Read(&f));
}

TEST(FrameSourceTest, SortsNamesInNaturalOrder) {
  EXPECT_TRUE(NaturalLess("frame2.png", "frame10.png"));
  EXPECT_FALSE(NaturalLess("frame10.png", "frame2.png"));
  EXPECT_TRUE(NaturalLess("frame000009.png", "frame000010.png"));  // zero-padded names keep their order
  EXPECT_TRUE(NaturalLess("a9", "b1"));
  EXPECT_TRUE(NaturalLess("take1_f2", "take1_f10"));
  EXPECT_TRUE(NaturalLess("take2_f1", "take10_f1"));
  EXPECT_TRUE(NaturalLess("f01", "f1"));  // equal numbers: more leading zeros first, so the order is total
  EXPECT_FALSE(NaturalLess("f1", "f01"));
  EXPECT_FALSE(NaturalLess("f1", "f1"));
  EXPECT_TRUE(NaturalLess("f1", "f1a"));
}

TEST(FrameSourceTest, StreamsAnUnpaddedImageFolderInNaturalOrder) {
  const fs::path d = FreshDir("natural");
  for (int i = 0; i < 12; ++i) {
    cv::imwrite((d / ("frame" + std::to_string(i) + ".png")).string(), cv::Mat(4, 6, CV_8UC3, cv::Scalar(0, 0, 10 * i)));
  }
  FrameSource src(d);
  cv::Mat f;
  for (int i = 0; i < 12; ++i) {
    ASSERT_TRUE(src.Read(&f));
    EXPECT_EQ(f.at<cv::Vec3b>(0, 0)[2], 10 * i) << "frame " << i;
  }
  EXPECT_FALSE(src.Read(&f));
  EXPECT_TRUE(src.gaps().empty());
}

TEST(FrameSourceTest, ReadsADatasetFolderByItsFrameCount) {
  const fs::path d = testing::MakeEllipseDataset("source", 5);
  FrameSource src(d);
  EXPECT_EQ(src.kind(), InputKind::kDataset);
  ASSERT_TRUE(src.info().has_value());
  EXPECT_EQ(src.frame_count(), 5);
  cv::Mat f;
  int n = 0;
  while (src.Read(&f)) ++n;
  EXPECT_EQ(n, 5);
}

TEST(FrameSourceTest, UsesTheFramesSubfolderOfAFolderWithoutDatasetJson) {
  const fs::path d = testing::MakeEllipseDataset("subfolder", 3);
  fs::remove(d / "dataset.json");
  FrameSource src(d);
  EXPECT_EQ(src.kind(), InputKind::kImageFolder);
  EXPECT_EQ(src.frame_count(), 3);
}

TEST(FrameSourceTest, RejectsAMissingDatasetFrame) {
  const fs::path d = testing::MakeEllipseDataset("missing", 3);
  fs::remove(d / "frames" / "000001.png");
  FrameSource src(d);
  cv::Mat f;
  ASSERT_TRUE(src.Read(&f));
  EXPECT_THAT([&] { src.Read(&f); }, ThrowsMessage<InputError>(HasSubstr("frame 1 (")));
}

TEST(HsvColorTest, HueDistanceAndMeanWrapAroundRed) {
  EXPECT_NEAR(HueDistance(0.98, 0.02), 0.04, 1e-12);
  EXPECT_NEAR(HueDistance(0.25, 0.75), 0.5, 1e-12);
  const HsvColor m = MeanHsv({{0.97, 1, 1}, {0.03, 1, 1}});
  EXPECT_LT(HueDistance(m.h, 0.0), 1e-9);  // not 0.5, the naive mean
  EXPECT_THAT([] { MeanHsv({}); }, ThrowsMessage<InputError>(HasSubstr("empty set")));
}

}  // namespace
}  // namespace softbench::vision
