// softbench-video-decoder VIDEO: decodes VIDEO with vision/video_decoder.h and writes its frames to
// standard output as vision/video_decoder_protocol.h records. softbench runs it as a child process
// (vision/video_decoder_process.h) so that FFmpeg's memory errors on damaged streams end this process,
// not softbench. Not meant to be run by hand.
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "common/error.h"
#include "vision/video_decoder.h"
#include "vision/video_decoder_protocol.h"

namespace {
namespace protocol = softbench::vision::decoder_protocol;

// Writes all of `bytes`; false when the reader has gone (EPIPE) or the write failed.
bool WriteAll(const void* bytes, size_t size) {
  const char* p = static_cast<const char*>(bytes);
  while (size > 0) {
    const ssize_t n = write(STDOUT_FILENO, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

bool Send(protocol::Header header, const void* payload = nullptr) {
  return WriteAll(&header, sizeof header) && (header.payload_bytes == 0 || WriteAll(payload, header.payload_bytes));
}

bool SendText(protocol::Kind kind, const std::string& text, int skipped = 0) {
  protocol::Header header;
  header.kind = kind;
  header.skipped = skipped;
  header.payload_bytes = static_cast<uint32_t>(std::min<size_t>(text.size(), protocol::kMaxTextBytes));
  return Send(header, text.data());
}

}  // namespace

int main(int argc, char** argv) {
  // softbench decides when decoding stops: Ctrl-C and a batch system's SIGTERM reach the whole
  // process group, and softbench finishes its frame before it stops. A softbench that died closes
  // the pipe (the next write fails with EPIPE) or, on Linux, kills this process outright.
  signal(SIGINT, SIG_IGN);
  signal(SIGTERM, SIG_IGN);
  signal(SIGPIPE, SIG_IGN);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (argc != 2) {
    std::fprintf(stderr, "usage: softbench-video-decoder VIDEO (run by softbench, writes binary records)\n");
    return 2;
  }
  try {
    std::optional<softbench::vision::VideoDecoder> decoder;
    decoder.emplace(argv[1]);
    protocol::Header opened;
    opened.kind = protocol::kOpened;
    opened.count = decoder->frame_count();
    if (!Send(opened)) return 1;
    cv::Mat bgr;
    while (decoder->Read(&bgr)) {
      protocol::Header frame;
      frame.kind = protocol::kFrame;
      frame.rows = bgr.rows;
      frame.cols = bgr.cols;
      frame.index = decoder->frame_index();
      frame.skipped = decoder->skipped_packets();
      frame.payload_bytes = static_cast<uint32_t>(bgr.total() * bgr.elemSize());
      if (!bgr.isContinuous() || bgr.type() != CV_8UC3) return 3;
      if (!Send(frame, bgr.data)) return 1;
    }
    const std::string damage = decoder->damage();
    const int skipped = decoder->skipped_packets();
    // FFmpeg's clean-up is where a heap it corrupted usually shows: before the last record, so that
    // such a crash is seen by softbench.
    decoder.reset();
    return SendText(protocol::kEnd, damage, skipped) ? 0 : 1;
  } catch (const softbench::InputError& e) {
    return SendText(protocol::kError, e.what()) ? 0 : 1;
  }
}
