#pragma once
// The records softbench-video-decoder (vision/video_decoder_main.cc) writes to its standard output
// and VideoDecoderProcess (vision/video_decoder_process.h) reads: a fixed header, then `payload_bytes`
// bytes. Both ends are the same build on the same machine, so the header is in native byte order.
// Order: kOpened or kError first; then kFrame records; then kEnd or kError. The decoder exits 0
// after its last record: any other exit, or an end of the stream before kEnd/kError, is a crash.
#include <cstdint>

namespace softbench::vision::decoder_protocol {

enum Kind : uint32_t {
  kOpened = 1,  // count: the container's frame count (-1: unknown); no payload
  kFrame = 2,   // rows x cols 8-bit BGR pixels follow; index: the frame's place in the stream (-1: unknown)
  kEnd = 3,     // the stream is over; skipped: packets refused; payload: the read error's text ("": none)
  kError = 4,   // payload: an InputError's message (names the file and, while reading, the frame)
};

struct Header {
  uint32_t kind = 0;
  int32_t rows = 0;
  int32_t cols = 0;
  int32_t count = -1;
  int32_t skipped = 0;
  uint32_t payload_bytes = 0;
  int64_t index = -1;
};

// Longest text payload (kEnd, kError): an error message, never a frame.
inline constexpr uint32_t kMaxTextBytes = 64 * 1024;

}  // namespace softbench::vision::decoder_protocol
