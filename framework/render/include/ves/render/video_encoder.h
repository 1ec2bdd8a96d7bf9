#pragma once
// H.264 video from rendered frames, through an ffmpeg process fed raw pixels.
// The file appears only when finish() succeeds.
#include <cstdio>
#include <filesystem>

#include "ves/render/image.h"

namespace ves::render {

class VideoEncoder {
 public:
  VideoEncoder(std::filesystem::path file, int width, int height, int fps);
  ~VideoEncoder();  // abandons an unfinished video
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  void add(const Image& frame);
  void finish();  // throws std::runtime_error if ffmpeg failed
  int frames() const { return frames_; }

 private:
  std::filesystem::path file_, partial_;
  int width_, height_;
  std::FILE* pipe_ = nullptr;
  int frames_ = 0;
};

}  // namespace ves::render
