#include <osg/Image>
#include <osgDB/WriteFile>

#include <osgDB/ReaderWriter>
#include <osgDB/Registry>

#include <sstream>
#include <stdexcept>

#include "ves/render/image.h"

namespace ves::render {

void writePng(const Image& image, const std::filesystem::path& file) {
  osg::ref_ptr<osg::Image> img = new osg::Image;
  // OSG images are bottom row first too; the PNG writer flips them.
  img->setImage(image.width, image.height, 1, GL_RGBA, GL_RGBA, GL_UNSIGNED_BYTE,
                const_cast<unsigned char*>(image.rgba.data()), osg::Image::NO_DELETE);
  const std::filesystem::path partial = file.string() + ".partial.png";
  if (!osgDB::writeImageFile(*img, partial.string()))
    throw std::runtime_error(file.string() + ": cannot write PNG (is OSG's png plugin installed?)");
  std::filesystem::rename(partial, file);
}

std::vector<std::uint8_t> encodePng(const Image& image) {
  osg::ref_ptr<osg::Image> img = new osg::Image;
  img->setImage(image.width, image.height, 1, GL_RGBA, GL_RGBA, GL_UNSIGNED_BYTE,
                const_cast<unsigned char*>(image.rgba.data()), osg::Image::NO_DELETE);
  osgDB::ReaderWriter* png = osgDB::Registry::instance()->getReaderWriterForExtension("png");
  if (!png) throw std::runtime_error("OSG's png plugin is not installed");
  std::ostringstream out;
  if (!png->writeImage(*img, out).success()) throw std::runtime_error("PNG encoding failed");
  const std::string s = out.str();
  return {s.begin(), s.end()};
}

}  // namespace ves::render
