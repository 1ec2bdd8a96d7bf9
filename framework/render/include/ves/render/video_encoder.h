#pragma once
// A film (H.264, or VP9 for WebM) from rendered frames, through an ffmpeg process fed raw pixels,
// written to the path given (an open::OutputTarget's staging file: the caller
// puts it in place once finish() succeeds). The film carries kVideoComment in its metadata.
#include <cstdio>
#include <filesystem>

#include "ves/render/image.h"
#include "ves/render/picture_format.h"

namespace ves::render {

inline constexpr const char* kVideoComment = "made by VES";

class VideoEncoder {
 public:
  VideoEncoder(std::filesystem::path file, int width, int height, int fps, VideoFormat format = {"mp4", "libx264"});
  ~VideoEncoder();  // stops ffmpeg; an unfinished video is the caller's to remove
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  void add(const Image& frame);
  void finish();  // throws std::runtime_error if ffmpeg failed
  int frames() const { return frames_; }

 private:
  std::filesystem::path file_, messages_;
  int width_, height_;
  std::FILE* pipe_ = nullptr;
  int frames_ = 0;
};

}  // namespace ves::render
