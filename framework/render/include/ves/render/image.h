#pragma once
#include <cstdint>
#include <vector>

namespace ves::render {

// RGBA pixels, bottom row first (as OpenGL gives them).
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;

  const std::uint8_t* pixel(int x, int yFromBottom) const {
    return &rgba[(static_cast<std::size_t>(yFromBottom) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4];
  }
};

// A PNG in memory, with a text chunk "Software: VES" so VES recognises its
// own pictures (open::OutputTarget writes them).
inline constexpr const char* kPngSoftwareKey = "Software";
inline constexpr const char* kPngSoftwareValue = "VES";
std::vector<std::uint8_t> encodePng(const Image& image);
// A JPEG in memory (quality 1-100), with a comment "Software: VES" for the same purpose.
std::vector<std::uint8_t> encodeJpeg(const Image& image, int quality);

}  // namespace ves::render
