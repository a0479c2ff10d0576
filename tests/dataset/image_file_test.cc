#include "dataset/image_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include "common/atomic_output.h"
#include "common/error.h"

namespace softbench::dataset {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(ImageFileTest, WritesTheImageWholeOrNothingWithTheFileInTheError) {
  const fs::path dir = fs::temp_directory_path() / ("softbench_image_file_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const cv::Mat image(12, 16, CV_8UC3, cv::Scalar(10, 20, 30));
  WriteImageFile(dir / "a.png", image);
  const cv::Mat back = cv::imread((dir / "a.png").string(), cv::IMREAD_COLOR);
  ASSERT_EQ(back.size(), image.size());
  EXPECT_EQ(cv::norm(back, image, cv::NORM_INF), 0);
  // An unwritable place (a folder that does not exist) and an unknown format: errors, no file.
  EXPECT_THAT([&] { WriteImageFile(dir / "none" / "b.png", image); },
              ThrowsMessage<InputError>(HasSubstr("none/b.png: cannot open for writing")));
  EXPECT_THAT([&] { WriteImageFile(dir / "c.xyz", image); },
              ThrowsMessage<InputError>(HasSubstr("c.xyz: cannot encode the image")));
  EXPECT_FALSE(fs::exists(dir / "c.xyz"));
  // Inside a staging folder: no temporary sibling, the same bytes.
  WriteImageFile(dir / "d.png", image, {}, FileWrite::kInStaging);
  EXPECT_EQ(ReadFile(dir / "d.png"), ReadFile(dir / "a.png"));
  EXPECT_THAT([&] { WriteImageFile(dir / "none" / "e.png", image, {}, FileWrite::kInStaging); },
              ThrowsMessage<InputError>(HasSubstr("none/e.png: cannot open for writing")));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace softbench::dataset
