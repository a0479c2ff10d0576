// VideoDecoder against clips written here with OpenCV's writer: the frames it gives back are the
// frames that went in (lossless FFV1), in order, with the container's frame count; a frame over the
// 4096x4096-pixel cap and a file that is no video are refused with the file's name.
// VideoDecoderProcess, the same decoding in a child process: the same frames; a decoder that
// crashes (FFmpeg's heap corruption, or a stand-in script killed at open and mid-stream), stalls,
// sends garbage or is missing ends in an error naming the file, and no decoder is left running.
#include "vision/video_decoder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <stdlib.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "common/error.h"
#include "tests/common/matchers.h"
#include "tests/common/process_temp_dir.h"
#include "vision/frame_source.h"
#include "vision/video_decoder_process.h"

namespace softbench::vision {
namespace {
namespace fs = std::filesystem;

class VideoDecoderTest : public TempDirTest {
 protected:
  // Frame i: a colour gradient and a disc whose position and colour depend on i, so frames
  // differ from one another everywhere a swap or a shift would show.
  static cv::Mat Frame(int i, cv::Size size) {
    cv::Mat bgr(size, CV_8UC3);
    for (int y = 0; y < size.height; ++y) {
      for (int x = 0; x < size.width; ++x) {
        bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>((x * 7 + i * 20) % 256),
                                            static_cast<uchar>((y * 5) % 256), static_cast<uchar>(i * 30 % 256));
      }
    }
    cv::circle(bgr, {20 + 9 * i, size.height / 2}, 12, cv::Scalar(255 - 25 * i, 40, 200), cv::FILLED);
    return bgr;
  }

  fs::path WriteClip(const std::string& name, int fourcc, cv::Size size, int frames) const {
    const fs::path path = dir_ / name;
    cv::VideoWriter writer(path.string(), cv::CAP_FFMPEG, fourcc, 30, size);
    EXPECT_TRUE(writer.isOpened()) << path;
    for (int i = 0; i < frames; ++i) writer.write(Frame(i, size));
    writer.release();
    return path;
  }

  // A clip the stand-in decoders below are asked to open (none of them reads it).
  fs::path AnyClip() const { return dir_ / "any.avi"; }
  // What opening AnyClip() throws when the decoder process `why`.
  auto RefusedToOpen(const std::string& why) const {
    return ThrowsMessage<InputError>(AnyClip().string() + ": cannot open as a video (the decoder process " + why + ")");
  }
};

TEST_F(VideoDecoderTest, LosslessClipDecodesToTheFramesWrittenInOrder) {
  const cv::Size size(96, 64);
  const int frames = 8;
  const fs::path clip = WriteClip("ffv1.avi", cv::VideoWriter::fourcc('F', 'F', 'V', '1'), size, frames);
  VideoDecoder decoder(clip);
  EXPECT_EQ(decoder.frame_count(), frames);
  cv::Mat bgr;
  for (int i = 0; i < frames; ++i) {
    ASSERT_TRUE(decoder.Read(&bgr)) << "frame " << i;
    ASSERT_EQ(bgr.type(), CV_8UC3);
    ASSERT_EQ(bgr.size(), size);
    // FFV1 stores OpenCV's BGR losslessly, so every pixel comes back exactly.
    EXPECT_EQ(cv::norm(bgr, Frame(i, size), cv::NORM_INF), 0.0) << "frame " << i;
  }
  EXPECT_FALSE(decoder.Read(&bgr));
  EXPECT_FALSE(decoder.Read(&bgr)) << "reading past the end stays at the end";
}

TEST_F(VideoDecoderTest, EachFrameIsItsOwnBuffer) {
  const cv::Size size(64, 48);
  const fs::path clip = WriteClip("two.avi", cv::VideoWriter::fourcc('F', 'F', 'V', '1'), size, 2);
  VideoDecoder decoder(clip);
  cv::Mat first, second;
  ASSERT_TRUE(decoder.Read(&first));
  const cv::Mat kept = first;  // a caller holding on to the previous frame
  ASSERT_TRUE(decoder.Read(&second));
  EXPECT_NE(kept.data, second.data);
  EXPECT_EQ(cv::norm(kept, Frame(0, size), cv::NORM_INF), 0.0);
}

TEST_F(VideoDecoderTest, LossyClipStaysCloseToTheSource) {
  const cv::Size size(160, 120);
  const fs::path clip = WriteClip("mjpg.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), size, 3);
  VideoDecoder decoder(clip);
  cv::Mat bgr;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(decoder.Read(&bgr));
    cv::Mat diff;
    cv::absdiff(bgr, Frame(i, size), diff);
    // JPEG at OpenCV's default quality: a few grey levels on average (chroma subsampling
    // blurs the disc's edge more).
    EXPECT_LT(cv::mean(diff)[0] + cv::mean(diff)[1] + cv::mean(diff)[2], 3 * 6.0) << "frame " << i;
  }
}

TEST_F(VideoDecoderTest, FramesUpToThePixelCapAreReadLargerOnesRefusedNamingTheFile) {
  auto write_one_frame = [&](cv::Size size) {
    const fs::path clip = dir_ / ("plain_" + std::to_string(size.width) + ".avi");
    cv::VideoWriter writer(clip.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, size);
    EXPECT_TRUE(writer.isOpened());
    writer.write(cv::Mat(size, CV_8UC3, cv::Scalar(30, 90, 200)));
    return clip;
  };
  {
    VideoDecoder at_cap(write_one_frame({4096, 4096}));
    cv::Mat bgr;
    ASSERT_TRUE(at_cap.Read(&bgr));
    EXPECT_EQ(bgr.size(), cv::Size(4096, 4096));
  }
  // 4104x4096 is 16.8 M pixels, just over 4096x4096 (the width a multiple of 8 for MJPEG).
  const fs::path huge = write_one_frame({4104, 4096});
  EXPECT_THAT([&] { VideoDecoder decoder(huge); },
              ThrowsMessage<InputError>(AllOf(HasSubstr(huge.string()), HasSubstr("frames of 4104x4096 pixels"))));
}

TEST_F(VideoDecoderTest, FileThatIsNoVideoIsRefusedNamingTheFile) {
  const fs::path text = dir_ / "notes.avi";
  {
    std::ofstream(text) << "these are not the frames you are looking for\n";
  }
  EXPECT_THAT([&] { VideoDecoder decoder(text); },
              ThrowsMessage<InputError>(AllOf(HasSubstr(text.string()), HasSubstr("cannot open as a video"))));
}

// A stand-in for softbench-video-decoder: a shell script, run as the decoder through
// SOFTBENCH_VIDEO_DECODER for as long as the object lives.
class FakeDecoder {
 public:
  FakeDecoder(const fs::path& script, const std::string& body) {
    {
      std::ofstream(script) << "#!/bin/sh\n" << body << "\n";
    }
    fs::permissions(script, fs::perms::owner_all);
    setenv("SOFTBENCH_VIDEO_DECODER", script.c_str(), 1);
  }
  ~FakeDecoder() { unsetenv("SOFTBENCH_VIDEO_DECODER"); }
};

TEST_F(VideoDecoderTest, ChildProcessGivesTheSameFramesAsDecodingInProcess) {
  const cv::Size size(96, 64);
  const fs::path clip = WriteClip("ffv1.avi", cv::VideoWriter::fourcc('F', 'F', 'V', '1'), size, 8);
  VideoDecoder here(clip);
  VideoDecoderProcess child(clip);
  EXPECT_EQ(child.frame_count(), here.frame_count());
  cv::Mat expected, got;
  int frames = 0;
  while (here.Read(&expected)) {
    ASSERT_TRUE(child.Read(&got)) << "frame " << frames;
    EXPECT_EQ(cv::norm(got, expected, cv::NORM_INF), 0.0) << "frame " << frames;
    EXPECT_EQ(child.frame_index(), here.frame_index());
    ++frames;
  }
  EXPECT_EQ(frames, 8);
  EXPECT_FALSE(child.Read(&got));
  EXPECT_EQ(child.damage(), "");
  EXPECT_EQ(child.skipped_packets(), 0);
}

TEST_F(VideoDecoderTest, ChildProcessPassesOnTheDecodersOwnError) {
  const fs::path text = dir_ / "notes.avi";
  {
    std::ofstream(text) << "these are not the frames you are looking for\n";
  }
  EXPECT_THAT([&] { VideoDecoderProcess decoder(text); },
              ThrowsMessage<InputError>(AllOf(HasSubstr(text.string()), HasSubstr("cannot open as a video"))));
}

// The MP4 on which FFmpeg 5.1's MPEG-4 decoder corrupts the heap (tests/fuzz/README.md): in a child
// process it costs the frames after the crash, reported as damage, instead of softbench itself.
TEST_F(VideoDecoderTest, FfmpegHeapCorruptionIsReportedAsADamagedVideo) {
  const fs::path clip = fs::path(SOFTBENCH_SOURCE_DIR) / "tests/fuzz/third_party/ffmpeg-5.1-mpeg4-heap-corruption.mp4";
  auto read_all = [&](FrameSourceOptions options) {
    FrameSource source(clip, options);
    cv::Mat bgr;
    while (source.Read(&bgr)) {
    }
    return source.gaps();
  };
  // With glibc's allocator the decoder aborts ("the decoder process was killed by signal 6"); under
  // ASan, whose allocator lays the heap out otherwise, it refuses the same frames without crashing.
  // Either way frames 2 and 3 are lost and said to be.
  EXPECT_THAT([&] { read_all({}); },
              ThrowsMessage<InputError>(HasSubstr(clip.string() + ": damaged video, frames 2..3 missing (the video "
                                                                  "ends after frame 1 but declares 4 frames")));
  const std::vector<FrameGap> gaps = read_all({/*allow_gaps=*/true});
  ASSERT_EQ(gaps.size(), 1u);
  EXPECT_EQ(gaps[0].first, 2);
  EXPECT_EQ(gaps[0].count, 2);
}

TEST_F(VideoDecoderTest, DecoderKilledMidStreamEndsTheStreamWithTheSignal) {
  const fs::path clip = WriteClip("ffv1.avi", cv::VideoWriter::fourcc('F', 'F', 'V', '1'), {96, 64}, 8);
  // The real decoder's first 50,000 bytes (the opening record, two frames and part of the third:
  // 18,432 bytes each), then a segmentation fault.
  const std::string real = VideoDecoderProgram().string();
  FakeDecoder fake(dir_ / "crashing.sh", "'" + real + "' \"$1\" | head -c 50000\nkill -SEGV $$");
  VideoDecoderProcess decoder(clip);
  cv::Mat bgr;
  EXPECT_TRUE(decoder.Read(&bgr));
  EXPECT_TRUE(decoder.Read(&bgr));
  EXPECT_FALSE(decoder.Read(&bgr));
  EXPECT_EQ(decoder.damage(), "the decoder process was killed by signal 11 (Segmentation fault)");
  EXPECT_FALSE(decoder.Read(&bgr)) << "the end stays the end";

  FrameSource source(clip);
  EXPECT_TRUE(source.Read(&bgr));
  EXPECT_TRUE(source.Read(&bgr));
  EXPECT_THAT([&] { source.Read(&bgr); },
              ThrowsMessage<InputError>(HasSubstr(
                  ": damaged video, frames 2..7 missing (the video ends after frame 1 but declares 8 frames "
                  "(the decoder process was killed by signal 11 (Segmentation fault)))")));
}

TEST_F(VideoDecoderTest, DecoderThatDiesAtOpenIsNamedWithItsSignal) {
  FakeDecoder fake(dir_ / "dies.sh", "kill -ABRT $$");
  EXPECT_THAT([&] { VideoDecoderProcess decoder(AnyClip()); }, RefusedToOpen("was killed by signal 6 (Aborted)"));
}

TEST_F(VideoDecoderTest, DecoderThatStallsIsStoppedAndLeftNoProcessBehind) {
  const fs::path pid_file = dir_ / "pid";
  FakeDecoder fake(dir_ / "stalls.sh", "echo $$ > '" + pid_file.string() + "'\nexec sleep 60");
  EXPECT_THAT([&] { VideoDecoderProcess decoder(AnyClip(), std::chrono::milliseconds(300)); },
              RefusedToOpen("sent nothing for 300 ms and was stopped"));
  pid_t pid = 0;
  std::ifstream(pid_file) >> pid;
  ASSERT_GT(pid, 0);
  EXPECT_EQ(kill(pid, 0), -1) << "the stalled decoder still runs";
  EXPECT_EQ(errno, ESRCH);
}

TEST_F(VideoDecoderTest, DecoderThatSendsGarbageIsRefused) {
  FakeDecoder fake(dir_ / "garbage.sh", "printf 'not a record, not a record, not a record'");
  EXPECT_THAT([&] { VideoDecoderProcess decoder(AnyClip()); }, RefusedToOpen("sent a malformed record"));
}

TEST_F(VideoDecoderTest, MissingDecoderProgramIsNamed) {
  FakeDecoder fake(dir_ / "unused.sh", "");
  setenv("SOFTBENCH_VIDEO_DECODER", "/nonexistent/softbench-video-decoder", 1);
  EXPECT_THAT([&] { VideoDecoderProcess decoder(AnyClip()); },
              ThrowsMessage<InputError>(AnyClip().string() + ": cannot decode the video: the decoder program "
                                                        "/nonexistent/softbench-video-decoder cannot be run (No such "
                                                        "file or directory; SOFTBENCH_VIDEO_DECODER may name it)"));
}

}  // namespace
}  // namespace softbench::vision
