#include "ves/render/picture_format.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace ves::render {
namespace {
std::string extensionOf(const std::filesystem::path& file) {
  std::string e = file.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return e;
}
}  // namespace

PictureFormat pictureFormatFor(const std::filesystem::path& file) {
  const std::string e = extensionOf(file);
  if (e == ".png") return PictureFormat::png;
  if (e == ".jpg" || e == ".jpeg") return PictureFormat::jpeg;
  throw std::invalid_argument("'" + (e.empty() ? std::string("no extension") : e) +
                              "' is not a picture format VES writes: name a .png, .jpg or .jpeg file");
}

std::vector<std::uint8_t> encodePicture(const Image& image, PictureFormat format) {
  return format == PictureFormat::jpeg ? encodeJpeg(image, 92) : encodePng(image);
}

VideoFormat videoFormatFor(const std::filesystem::path& file) {
  const std::string e = extensionOf(file);
  if (e == ".mp4") return {"mp4", "libx264"};
  if (e == ".mov") return {"mov", "libx264"};
  if (e == ".mkv") return {"matroska", "libx264"};
  if (e == ".avi") return {"avi", "libx264"};
  if (e == ".webm") return {"webm", "libvpx-vp9"};
  throw std::invalid_argument("'" + (e.empty() ? std::string("no extension") : e) +
                              "' is not a film format VES writes: name a .mp4, .mov, .mkv, .avi or .webm file");
}

}  // namespace ves::render
