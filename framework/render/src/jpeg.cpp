#include <jpeglib.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "ves/render/image.h"

namespace ves::render {
namespace {
// libjpeg's default error handler exits the process; this one throws instead.
void throwOnError(j_common_ptr info) {
  char message[JMSG_LENGTH_MAX];
  (*info->err->format_message)(info, message);
  throw std::runtime_error(std::string("JPEG encoding failed: ") + message);
}
}  // namespace

std::vector<std::uint8_t> encodeJpeg(const Image& image, int quality) {
  jpeg_compress_struct c{};
  jpeg_error_mgr err{};
  c.err = jpeg_std_error(&err);
  err.error_exit = throwOnError;
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  try {
    jpeg_create_compress(&c);
    jpeg_mem_dest(&c, &buffer, &size);
    c.image_width = static_cast<JDIMENSION>(image.width);
    c.image_height = static_cast<JDIMENSION>(image.height);
    c.input_components = 3;
    c.in_color_space = JCS_RGB;
    jpeg_set_defaults(&c);
    jpeg_set_quality(&c, quality, TRUE);
    jpeg_start_compress(&c, TRUE);
    // The mark VES knows its own pictures by, as the PNG's text chunk.
    const std::string mark = std::string(kPngSoftwareKey) + ": " + kPngSoftwareValue;
    jpeg_write_marker(&c, JPEG_COM, reinterpret_cast<const JOCTET*>(mark.data()), static_cast<unsigned>(mark.size()));
    std::vector<JSAMPLE> row(static_cast<std::size_t>(image.width) * 3);
    while (c.next_scanline < c.image_height) {
      // Top row first in a JPEG; the image is bottom row first.
      const int y = image.height - 1 - static_cast<int>(c.next_scanline);
      for (int x = 0; x < image.width; ++x) {
        const std::uint8_t* p = image.pixel(x, y);
        row[static_cast<std::size_t>(x) * 3] = p[0], row[static_cast<std::size_t>(x) * 3 + 1] = p[1], row[static_cast<std::size_t>(x) * 3 + 2] = p[2];
      }
      JSAMPROW rows[1] = {row.data()};
      jpeg_write_scanlines(&c, rows, 1);
    }
    jpeg_finish_compress(&c);
  } catch (...) {
    jpeg_destroy_compress(&c);
    std::free(buffer);
    throw;
  }
  std::vector<std::uint8_t> out(buffer, buffer + size);
  jpeg_destroy_compress(&c);
  std::free(buffer);
  return out;
}

}  // namespace ves::render
