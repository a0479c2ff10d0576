#include "vision/video_decoder_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

#include "common/error.h"
#include "vision/video_decoder.h"
#include "vision/video_decoder_protocol.h"

extern char** environ;

namespace softbench::vision {
namespace fs = std::filesystem;
namespace protocol = decoder_protocol;

namespace {
constexpr const char* kProgramName = "softbench-video-decoder";

std::string WaitStatusText(int status) {
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    return "was killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  }
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended with wait status " + std::to_string(status);
}
}  // namespace

fs::path VideoDecoderProgram() {
  if (const char* named = std::getenv("SOFTBENCH_VIDEO_DECODER"); named != nullptr && *named != '\0') return named;
  std::error_code ec;
  const fs::path beside = fs::read_symlink("/proc/self/exe", ec).parent_path() / kProgramName;
  if (!ec && access(beside.c_str(), X_OK) == 0) return beside;
#ifdef SOFTBENCH_VIDEO_DECODER_BUILD_PATH
  if (access(SOFTBENCH_VIDEO_DECODER_BUILD_PATH, X_OK) == 0) return SOFTBENCH_VIDEO_DECODER_BUILD_PATH;
#endif
  return ec ? fs::path(kProgramName) : beside;  // not found: the error names where it was looked for
}

void VideoDecoderProcess::Child::Kill() {
  if (fd >= 0) close(fd);
  fd = -1;
  if (pid > 0) {
    kill(pid, SIGKILL);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  pid = -1;
}

std::string VideoDecoderProcess::Child::Reap() {
  if (fd >= 0) close(fd);
  fd = -1;
  int status = 0;
  pid_t got = -1;
  while ((got = waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
  }
  pid = -1;
  if (got < 0) return std::string("cannot be waited for (") + std::strerror(errno) + ")";
  exited_cleanly = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  return WaitStatusText(status);
}

VideoDecoderProcess::VideoDecoderProcess(const fs::path& path, std::chrono::milliseconds stall_limit)
    : path_(path), stall_limit_(stall_limit) {
  const std::string file = path.string();
  const std::string program = VideoDecoderProgram().string();
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) {
    throw InputError(file + ": cannot decode the video (no pipe to a decoder: " + std::strerror(errno) + ")");
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  // What a crashing FFmpeg prints ("munmap_chunk(): invalid pointer") would only confuse: the error
  // softbench reports says what happened. SOFTBENCH_VIDEO_DECODER_STDERR=1 keeps it, for debugging.
  const char* keep_stderr = std::getenv("SOFTBENCH_VIDEO_DECODER_STDERR");
  if (keep_stderr == nullptr || std::string(keep_stderr) != "1") {
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  std::string program_arg = program, file_arg = file;
  char* argv[] = {program_arg.data(), file_arg.data(), nullptr};
  const int spawn_error = posix_spawn(&child_.pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (spawn_error != 0) {
    child_.pid = -1;
    close(pipe_fds[0]);
    throw InputError(file + ": cannot decode the video: the decoder program " + program + " cannot be run (" +
                     std::strerror(spawn_error) + "; SOFTBENCH_VIDEO_DECODER may name it)");
  }
  child_.fd = pipe_fds[0];

  const std::string cannot_open = file + ": cannot open as a video (";
  protocol::Header header;
  if (!ReadExactly(&header, sizeof header)) throw InputError(cannot_open + "the decoder process " + why_ + ")");
  if (header.kind == protocol::kError) {
    std::string message;
    if (!ReadText(header.payload_bytes, &message)) throw InputError(cannot_open + "the decoder process " + why_ + ")");
    throw InputError(message);
  }
  if (header.kind != protocol::kOpened || header.payload_bytes != 0) {
    throw InputError(cannot_open + "the decoder process sent a malformed record)");
  }
  frame_count_ = header.count;
}

VideoDecoderProcess::~VideoDecoderProcess() = default;

bool VideoDecoderProcess::ReadExactly(void* bytes, size_t size) {
  char* p = static_cast<char*>(bytes);
  using Clock = std::chrono::steady_clock;
  auto deadline = Clock::now() + stall_limit_;
  while (size > 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      child_.Kill();
      why_ = "sent nothing for " + std::to_string(stall_limit_.count()) + " ms and was stopped";
      return false;
    }
    pollfd ready{child_.fd, POLLIN, 0};
    const int polled = poll(&ready, 1, static_cast<int>(std::min<long long>(left, 60'000)));
    if (polled < 0 && errno != EINTR) {
      why_ = std::string("cannot be read from (") + std::strerror(errno) + ")";
      child_.Kill();
      return false;
    }
    if (polled <= 0) continue;
    const ssize_t n = read(child_.fd, p, size);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      why_ = std::string("cannot be read from (") + std::strerror(errno) + ")";
      child_.Kill();
      return false;
    }
    if (n == 0) {  // the decoder closed its end: it has ended
      why_ = child_.Reap();
      return false;
    }
    p += n;
    size -= static_cast<size_t>(n);
    deadline = Clock::now() + stall_limit_;  // progress: the clock starts again
  }
  return true;
}

bool VideoDecoderProcess::ReadText(uint32_t size, std::string* text) {
  if (size > protocol::kMaxTextBytes) {
    why_ = "sent a malformed record";
    child_.Kill();
    return false;
  }
  text->assign(size, '\0');
  return ReadExactly(text->data(), size);
}

bool VideoDecoderProcess::BreakOff(const std::string& why) {
  child_.Kill();
  ended_ = true;
  damage_ = "the decoder process " + why;
  return false;
}

bool VideoDecoderProcess::Read(cv::Mat* bgr) {
  if (ended_) return false;
  protocol::Header header;
  if (!ReadExactly(&header, sizeof header)) return BreakOff(why_);
  switch (header.kind) {
    case protocol::kFrame: {
      const int64_t rows = header.rows, cols = header.cols;
      if (rows <= 0 || cols <= 0 || rows * cols > kMaxVideoPixels || header.payload_bytes != rows * cols * 3) {
        return BreakOff("sent a malformed record");
      }
      cv::Mat frame(header.rows, header.cols, CV_8UC3);  // a new buffer: callers may hold the last one
      if (!ReadExactly(frame.data, header.payload_bytes)) return BreakOff(why_);
      frame_index_ = header.index;
      skipped_packets_ = header.skipped;
      *bgr = frame;
      return true;
    }
    case protocol::kEnd: {
      std::string read_error;
      if (!ReadText(header.payload_bytes, &read_error)) return BreakOff(why_);
      skipped_packets_ = header.skipped;
      ended_ = true;
      if (!read_error.empty()) damage_ = "read error: " + read_error;
      // The decoder exits 0 right after its last record; anything else means its clean-up failed,
      // which is where a heap FFmpeg corrupted shows.
      char extra = 0;
      if (ReadExactly(&extra, 1)) return BreakOff("sent data after its last record");
      if (!child_.exited_cleanly) damage_ = "the decoder process " + why_ + " after the last frame";
      return false;
    }
    case protocol::kError: {
      std::string message;
      if (!ReadText(header.payload_bytes, &message)) return BreakOff(why_);
      ended_ = true;
      child_.Kill();
      throw InputError(message);
    }
    default:
      return BreakOff("sent a malformed record");
  }
}

}  // namespace softbench::vision
