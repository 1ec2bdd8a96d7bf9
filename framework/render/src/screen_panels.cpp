#include "screen_panels.h"

#include <osg/BlendFunc>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ves/render/mode_palette.h"

namespace ves::render {
namespace {

osg::Vec4 vec(const core::Colour& c) { return {c.r, c.g, c.b, 1}; }

// 1, 2 or 5 times a power of ten, the largest not above `at`.
double roundLength(double at) {
  const double p = std::pow(10.0, std::floor(std::log10(at)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= at) return m * p;
  return p;
}

// The pixels a text's glyph quads may touch: they reach 3.5 pixels past its
// bounding box, and their filtered edges are not all transparent.
PixelRect drawnArea(const osgText::Text& t) {
  osg::BoundingBox quads;
  for (const osg::Vec3& c : *t.getCoords()) quads.expandBy(c * t.getMatrix());
  return PixelRect::around(quads.xMin(), quads.yMin(), quads.xMax(), quads.yMax(), 1);
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, v >= 1 ? "%.0f" : "%.3g", v);
  return b;
}

}  // namespace

ScreenPanels::ScreenPanels(const RenderOptions& options, int width, int height)
    : options_(options), width_(width), height_(height), camera_(new osg::Camera), geode_(new osg::Geode), quads_(new osg::Geometry) {
  // Nested: drawn into the same (multisampled) target as the scene, last.
  camera_->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  camera_->setProjectionMatrixAsOrtho2D(0, width, 0, height);
  camera_->setViewMatrix(osg::Matrix::identity());
  camera_->setRenderOrder(osg::Camera::NESTED_RENDER);
  camera_->setClearMask(0);
  camera_->setAllowEventFocus(false);
  camera_->addChild(geode_);
  osg::StateSet* ss = geode_->getOrCreateStateSet();
  ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  ss->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
  ss->setMode(GL_BLEND, osg::StateAttribute::ON);
  ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
  ss->setRenderBinDetails(200, "RenderBin");
  quads_->setUseDisplayList(false);
  quads_->setDataVariance(osg::Object::DYNAMIC);
  quads_->setVertexArray(new osg::Vec3Array);
  quads_->setColorArray(new osg::Vec4Array, osg::Array::BIND_PER_VERTEX);
  quads_->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 0));
  geode_->addDrawable(quads_);  // first: the panels under their text
}

// Texts are kept from render to render and only changed: a new osgText
// object each time would lay out its glyphs and make its buffers again.
osgText::Text* ScreenPanels::text(const std::string& s, float x, float y, float size) {
  if (used_ == texts_.size()) {
    auto t = osg::ref_ptr<osgText::Text>(new osgText::Text);
    t->setColor(osg::Vec4(0.08f, 0.08f, 0.1f, 1));
    t->setDataVariance(osg::Object::DYNAMIC);
    if (passes_) {
      textCulls_.push_back(new DrawableRectCull(passes_));
      t->setCullCallback(textCulls_.back());
    }
    geode_->addDrawable(t);
    texts_.push_back(t);
  }
  osgText::Text* t = texts_[used_++].get();
  if (t->getCharacterHeight() != size) t->setCharacterSize(size);
  if (t->getText().createUTF8EncodedString() != s) t->setText(s);
  t->setPosition(osg::Vec3(x, y, 0));
  return t;
}

// Each word a text of its own, at the font's advances: a counter that
// ticks then changes the pixels of its own word, not of its line (llvmpipe
// draws text at several times the cost per pixel of the scene). Words, not
// characters: a glyph's quad reaches 3.5 pixels past its cell, so the quads
// of neighbouring characters overlap and would blend in an order that
// depends on which of them a pass draws. The right edge of the last word's
// box is returned.
float ScreenPanels::lineOfWords(const std::string& s, float x, float y, float size) {
  float at = x, right = x;
  std::size_t i = 0;
  while (i < s.size()) {
    if (s[i] == ' ') {
      at += advance(' ', size);
      ++i;
      continue;
    }
    const std::size_t end = std::min(s.find(' ', i), s.size());
    const std::string word = s.substr(i, end - i);
    right = std::max(right, text(word, at, y, size)->getBoundingBox().xMax());
    for (char c : word) at += advance(c, size);
    i = end;
  }
  return right;
}

// How far a character moves the pen: measured once between two others,
// as a text of its own.
float ScreenPanels::advance(char c, float size) {
  const auto key = std::make_pair(c, size);
  if (const auto found = advances_.find(key); found != advances_.end()) return found->second;
  if (!measure_) measure_ = new osgText::Text;
  measure_->setCharacterSize(size);
  measure_->setText("xx");
  const float without = measure_->getBoundingBox().xMax() - measure_->getBoundingBox().xMin();
  measure_->setText(std::string("x") + c + "x");
  const float with = measure_->getBoundingBox().xMax() - measure_->getBoundingBox().xMin();
  return advances_[key] = with - without;
}

void ScreenPanels::changes(std::vector<PixelRect>& out) const {
  const std::size_t n = std::max(pieces_.size(), lastPieces_.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Piece* now = i < pieces_.size() ? &pieces_[i] : nullptr;
    const Piece* then = i < lastPieces_.size() ? &lastPieces_[i] : nullptr;
    if (now && then && *now == *then) continue;
    if (now) out.push_back(now->rect);
    if (then) out.push_back(then->rect);
  }
}

void ScreenPanels::drawThrough(osg::Group* group, const ScissorPasses* passes, int scale) {
  passes_ = passes;
  scale_ = scale;
  camera_->removeChild(geode_);
  group->addChild(geode_);
  camera_->addChild(group);
}

void ScreenPanels::quad(float x0, float y0, float x1, float y1, const osg::Vec4& colour) {
  char what[128];
  std::snprintf(what, sizeof what, "%g,%g,%g,%g:%g,%g,%g,%g", x0, y0, x1, y1, colour.r(), colour.g(), colour.b(), colour.a());
  pieces_.push_back({PixelRect::around(x0, y0, x1, y1, 2), what});
  auto* v = static_cast<osg::Vec3Array*>(quads_->getVertexArray());
  auto* c = static_cast<osg::Vec4Array*>(quads_->getColorArray());
  for (osg::Vec3 p : {osg::Vec3(x0, y0, 0), osg::Vec3(x1, y0, 0), osg::Vec3(x1, y1, 0), osg::Vec3(x0, y0, 0),
                      osg::Vec3(x1, y1, 0), osg::Vec3(x0, y1, 0)}) {
    v->push_back(p);
    c->push_back(colour);
  }
}

// A light panel with a thin dark border: text on it reads over any picture.
void ScreenPanels::panelBehind(float x0, float y0, float x1, float y1) {
  quad(x0 - 1, y0 - 1, x1 + 1, y1 + 1, osg::Vec4(0.2f, 0.2f, 0.25f, 0.55f));
  quad(x0, y0, x1, y1, osg::Vec4(1, 1, 1, 0.86f));
}

void ScreenPanels::update(const plugin::Simulation& sim, const plugin::Visuals& visuals, double unitsPerPixel,
                          const std::map<std::string, core::Colour>& modes) {
  used_ = 0;
  lastPieces_ = std::move(pieces_);
  pieces_.clear();
  static_cast<osg::Vec3Array*>(quads_->getVertexArray())->clear();
  static_cast<osg::Vec4Array*>(quads_->getColorArray())->clear();
  const float h = float(height_), pad = 6, line = 18;
  if (options_.hud) {
    char t[64];
    std::snprintf(t, sizeof t, "%.1f s", sim.world().time());
    const std::string first = "frame " + std::to_string(sim.frame()) + "   " + t;
    // How far the run has got, in its world's words, then the agents.
    std::string second = "agents " + std::to_string(sim.agents().size());
    if (const std::string progress = sim.worldPlugin().progressBrief(); !progress.empty()) second = progress + "   " + second;
    const float right = std::max(lineOfWords(first, 8 + pad, h - 8 - pad - 14),
                                 lineOfWords(second, 8 + pad, h - 8 - pad - 14 - line)) + pad;
    panelBehind(8, h - 8 - 2 * pad - 14 - line - 4, right, h - 8);
  }
  if (options_.legend) {
    std::vector<std::pair<std::string, osg::Vec4>> rows;
    for (const auto& [m, colour] : modes) rows.emplace_back(m.empty() ? "(no mode)" : m, vec(colour));
    for (const plugin::VisualLegendEntry& e : visuals.legend) rows.emplace_back(e.name, vec(e.colour));
    float widest = 0;
    const float top = h - 8 - pad;
    std::vector<osgText::Text*> texts;
    texts.push_back(text("agents by mode", 0, top - 13, 13.0f));
    for (std::size_t i = 0; i < rows.size(); ++i) texts.push_back(text(rows[i].first, 0, top - 13 - line * float(i + 1), 13.0f));
    for (osgText::Text* t : texts) widest = std::max(widest, t->getBoundingBox().xMax() - t->getBoundingBox().xMin());
    const float x0 = float(width_) - 8 - 2 * pad - 18 - widest;
    for (std::size_t i = 0; i < texts.size(); ++i)
      texts[i]->setPosition(osg::Vec3(x0 + pad + (i ? 18 : 0), top - 13 - line * float(i), 0));
    panelBehind(x0, top - 13 - line * float(rows.size()) - pad, float(width_) - 8, h - 8);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const float y = top - 13 - line * float(i + 1);
      quad(x0 + pad, y - 1, x0 + pad + 12, y + 11, rows[i].second);
    }
  }
  if (unitsPerPixel > 0) {  // the top view's scale bar, bottom left
    const double length = roundLength(0.18 * width_ * unitsPerPixel);
    const float px = float(length / unitsPerPixel);
    osgText::Text* t = text(number(length) + (visuals.unit.empty() ? "" : " " + visuals.unit), 8 + pad + px + 8, 8 + pad, 13.0f);
    panelBehind(8, 8, t->getBoundingBox().xMax() + pad, 8 + 2 * pad + 14);
    quad(8 + pad, 8 + pad + 4, 8 + pad + px, 8 + pad + 8, osg::Vec4(0.1f, 0.1f, 0.12f, 1));
  }
  for (std::size_t i = used_; i < texts_.size(); ++i)
    if (!texts_[i]->getText().empty()) texts_[i]->setText("");
  for (std::size_t i = 0; i < used_; ++i) {
    const osgText::Text& t = *texts_[i];
    const PixelRect r = drawnArea(t);
    if (i < textCulls_.size()) textCulls_[i]->rect = {r.x0 * scale_, r.y0 * scale_, r.x1 * scale_, r.y1 * scale_};
    char at[96];
    std::snprintf(at, sizeof at, "@%g,%g,%g", t.getPosition().x(), t.getPosition().y(), t.getCharacterHeight());
    pieces_.push_back({r, t.getText().createUTF8EncodedString() + at});
  }
  static_cast<osg::DrawArrays*>(quads_->getPrimitiveSet(0))->setCount(
      static_cast<GLsizei>(static_cast<osg::Vec3Array*>(quads_->getVertexArray())->size()));
  quads_->getVertexArray()->dirty();
  quads_->getColorArray()->dirty();
  quads_->dirtyBound();
}

}  // namespace ves::render
