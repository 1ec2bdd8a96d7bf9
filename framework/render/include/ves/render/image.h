#pragma once
#include <cstdint>
#include <filesystem>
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

// Writes a PNG; throws std::runtime_error naming the file on failure.
void writePng(const Image& image, const std::filesystem::path& file);
// The same PNG, in memory.
std::vector<std::uint8_t> encodePng(const Image& image);

}  // namespace ves::render
