#include "ves/render/video_encoder.h"

#include <unistd.h>

#include <csignal>
#include <fstream>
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

VideoEncoder::VideoEncoder(std::filesystem::path file, int width, int height, int fps, VideoFormat format)
    : file_(std::move(file)), width_(width), height_(height) {
  // ffmpeg's complaints are kept for the one-line error, not let onto the terminal.
  std::string name = (std::filesystem::temp_directory_path() / "ves-ffmpeg-XXXXXX").string();
  const int fd = mkstemp(name.data());
  if (fd < 0) throw std::runtime_error("cannot make a temporary file for ffmpeg's messages");
  close(fd);
  messages_ = name;
  // Raw frames in (bottom row first, hence vflip), H.264 out. yuv420p needs even sizes.
  const std::string cmd = "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgba -s " + std::to_string(width) + "x" +
                          std::to_string(height) + " -r " + std::to_string(fps) +
                          " -i - -vf " + quoted("vflip,scale=trunc(iw/2)*2:trunc(ih/2)*2") + " -c:v " + format.codec +
                          (format.codec == "libx264" ? " -preset veryfast" : " -deadline realtime -cpu-used 8 -b:v 2M") +
                          " -pix_fmt yuv420p -metadata comment=" + quoted(kVideoComment) + " -f " + format.muxer + " " +
                          quoted(file_.string()) + " 2>" + quoted(messages_.string());
  std::signal(SIGPIPE, SIG_IGN);  // a dead ffmpeg is reported by finish(), not by a signal
  pipe_ = popen(cmd.c_str(), "w");
  if (!pipe_) throw std::runtime_error(file_.string() + ": cannot start ffmpeg (install the ffmpeg package)");
}

VideoEncoder::~VideoEncoder() {
  if (pipe_) pclose(pipe_);
  std::error_code ec;
  std::filesystem::remove(messages_, ec);
}

void VideoEncoder::add(const Image& frame) {
  if (!pipe_) throw std::logic_error("video already finished");
  if (frame.width != width_ || frame.height != height_) throw std::invalid_argument("video frames must keep one size");
  if (std::fwrite(frame.rgba.data(), 1, frame.rgba.size(), pipe_) != frame.rgba.size())
    throw std::runtime_error("ffmpeg stopped accepting frames");
  ++frames_;
}

void VideoEncoder::finish() {
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  // ffmpeg may exit 0 after failing to write the file's end (a full disk):
  // anything it said at level "error" fails the film.
  std::ifstream in(messages_);
  std::string said;
  std::getline(in, said);
  if (status != 0 || frames_ == 0 || !said.empty())
    throw std::runtime_error("ffmpeg failed" + (said.empty() ? " (exit " + std::to_string(WEXITSTATUS(status)) + ")" : ": " + said));
}

}  // namespace ves::render
