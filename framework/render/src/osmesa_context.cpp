#include "osmesa_context.h"

#include <GL/gl.h>

#include <stdexcept>

namespace ves::render {

OsmesaContext::OsmesaContext(int width, int height)
    : buffer_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4), width_(width), height_(height) {
  osg::ref_ptr<osg::GraphicsContext::Traits> traits = new osg::GraphicsContext::Traits;
  traits->x = 0;
  traits->y = 0;
  traits->width = width;
  traits->height = height;
  traits->doubleBuffer = false;  // OSMesa draws straight into buffer_
  traits->depth = 24;
  traits->alpha = 8;
  _traits = traits;
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!context_) throw std::runtime_error("OSMesa: cannot create an off-screen context");
  setState(new osg::State);
  getState()->setGraphicsContext(this);
  getState()->setContextID(osg::GraphicsContext::createNewContextID());
}

OsmesaContext::~OsmesaContext() { closeImplementation(); }

bool OsmesaContext::realizeImplementation() {
  realized_ = true;
  return true;
}

void OsmesaContext::closeImplementation() {
  if (context_) OSMesaDestroyContext(context_);
  context_ = nullptr;
  realized_ = false;
}

bool OsmesaContext::makeCurrentImplementation() {
  return context_ && OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_);
}

void OsmesaContext::swapBuffersImplementation() { glFinish(); }

}  // namespace ves::render
