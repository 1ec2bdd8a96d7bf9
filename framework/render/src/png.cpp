#include <osg/Image>

#include <osgDB/ReaderWriter>
#include <osgDB/Registry>

#include <zlib.h>

#include <sstream>
#include <stdexcept>

#include "ves/render/image.h"

namespace ves::render {
namespace {
// A tEXt chunk "Software: VES" right after IHDR, so VES knows its own
// pictures when asked to write over one (and refuses to replace others').
void markAsVes(std::string& png) {
  constexpr std::size_t kAfterIhdr = 8 + 4 + 4 + 13 + 4;  // signature, then IHDR's length, type, data, CRC
  if (png.size() < kAfterIhdr || png.compare(12, 4, "IHDR") != 0) throw std::runtime_error("PNG encoding failed");
  const std::string body = std::string("tEXt") + kPngSoftwareKey + '\0' + kPngSoftwareValue;
  const auto length = static_cast<std::uint32_t>(body.size() - 4);
  const auto crc = static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size())));
  std::string chunk;
  auto bigEndian = [&chunk](std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) chunk += static_cast<char>((v >> shift) & 0xff);
  };
  bigEndian(length);
  chunk += body;
  bigEndian(crc);
  png.insert(kAfterIhdr, chunk);
}
}  // namespace

std::vector<std::uint8_t> encodePng(const Image& image) {
  osg::ref_ptr<osg::Image> img = new osg::Image;
  // OSG images are bottom row first too; the PNG writer flips them.
  img->setImage(image.width, image.height, 1, GL_RGBA, GL_RGBA, GL_UNSIGNED_BYTE,
                const_cast<unsigned char*>(image.rgba.data()), osg::Image::NO_DELETE);
  osgDB::ReaderWriter* png = osgDB::Registry::instance()->getReaderWriterForExtension("png");
  if (!png) throw std::runtime_error("OSG's png plugin is not installed");
  std::ostringstream out;
  if (!png->writeImage(*img, out).success()) throw std::runtime_error("PNG encoding failed");
  std::string s = out.str();
  markAsVes(s);
  return {s.begin(), s.end()};
}

}  // namespace ves::render
