#pragma once
// Which encoding an output file gets, from its name's extension: a picture
// is PNG or JPEG, a film MP4, MOV, Matroska, AVI (H.264) or WebM (VP9). Any
// other extension is refused before anything is rendered.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "ves/render/image.h"

namespace ves::render {

enum class PictureFormat { png, jpeg };

// Throws std::invalid_argument naming the extensions VES writes.
PictureFormat pictureFormatFor(const std::filesystem::path& file);
std::vector<std::uint8_t> encodePicture(const Image& image, PictureFormat format);

struct VideoFormat {
  std::string muxer;  // ffmpeg's -f
  std::string codec;  // ffmpeg's -c:v
};
// Throws std::invalid_argument naming the extensions VES writes.
VideoFormat videoFormatFor(const std::filesystem::path& file);

}  // namespace ves::render
