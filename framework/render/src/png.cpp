#include <osg/Image>
#include <osgDB/WriteFile>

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

}  // namespace ves::render
