#include "ves/render/video_encoder.h"

#include <csignal>
#include <stdexcept>
#include <string>
#include <sys/wait.h>

namespace ves::render {
namespace {
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

VideoEncoder::VideoEncoder(std::filesystem::path file, int width, int height, int fps)
    : file_(std::move(file)), partial_(file_.string() + ".partial"), width_(width), height_(height) {
  // Raw frames in (bottom row first, hence vflip), H.264 out. yuv420p needs even sizes.
  const std::string cmd = "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgba -s " + std::to_string(width) + "x" +
                          std::to_string(height) + " -r " + std::to_string(fps) +
                          " -i - -vf " + quoted("vflip,scale=trunc(iw/2)*2:trunc(ih/2)*2") + " -c:v libx264 -preset veryfast -pix_fmt yuv420p -f mp4 " +
                          quoted(partial_.string());
  std::signal(SIGPIPE, SIG_IGN);  // a dead ffmpeg is reported by finish(), not by a signal
  pipe_ = popen(cmd.c_str(), "w");
  if (!pipe_) throw std::runtime_error(file_.string() + ": cannot start ffmpeg (install the ffmpeg package)");
}

VideoEncoder::~VideoEncoder() {
  if (pipe_) {
    pclose(pipe_);
    std::error_code ec;
    std::filesystem::remove(partial_, ec);
  }
}

void VideoEncoder::add(const Image& frame) {
  if (!pipe_) throw std::logic_error("video already finished");
  if (frame.width != width_ || frame.height != height_) throw std::invalid_argument("video frames must keep one size");
  if (std::fwrite(frame.rgba.data(), 1, frame.rgba.size(), pipe_) != frame.rgba.size())
    throw std::runtime_error(file_.string() + ": ffmpeg stopped accepting frames");
  ++frames_;
}

void VideoEncoder::finish() {
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status != 0 || frames_ == 0) {
    std::error_code ec;
    std::filesystem::remove(partial_, ec);
    throw std::runtime_error(file_.string() + ": ffmpeg failed (exit " + std::to_string(WEXITSTATUS(status)) + ")");
  }
  std::filesystem::rename(partial_, file_);
}

}  // namespace ves::render
