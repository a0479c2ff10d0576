#pragma once
// What a video stream says about itself while it is read, the same for the decoder in this process
// (vision/video_decoder.h) and the one in a child process (vision/video_decoder_process.h).
#include <cstdint>
#include <string>

namespace softbench::vision {

class VideoStreamStatus {
 public:
  // Why the stream ended before the end of the file ("" when it did not).
  const std::string& damage() const { return damage_; }
  // Packets of the video stream the decoder refused (corrupt data).
  int skipped_packets() const { return skipped_packets_; }
  // The container's frame count; -1 when it does not say or says something absurd.
  int frame_count() const { return frame_count_; }
  // Where the frame read last sits in the stream, in frames from its start (its timestamp times the
  // frame rate); -1 when the stream gives no timestamp or rate. A jump says frames were lost.
  int64_t frame_index() const { return frame_index_; }

 protected:
  std::string damage_;
  int skipped_packets_ = 0;
  int frame_count_ = -1;
  int64_t frame_index_ = -1;
};

}  // namespace softbench::vision
