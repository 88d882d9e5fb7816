// Map texture (see map_layer.hpp). Magnified cells stay sharp (nearest);
// minified maps are mipmapped so that thin walls do not flicker away.

#include "lookout/render/map_layer.hpp"

#include <stdexcept>
#include <string>

#include "lookout/render/gl_api.hpp"

namespace lookout::render {

Image mapTexels(const sim::OccupancyGrid& grid, const MapColors& colors) {
  Image texels(grid.width(), grid.height());
  const Rgba8 free = toRgba8(colors.free), occupied = toRgba8(colors.occupied), unknown = toRgba8(colors.unknown);
  for (int cy = 0; cy < grid.height(); ++cy) {
    for (int cx = 0; cx < grid.width(); ++cx) {
      const sim::Cell cell = grid.at(cx, cy);
      const Rgba8& c = cell == sim::Cell::Free ? free : cell == sim::Cell::Occupied ? occupied : unknown;
      std::uint8_t* p = texels.pixel(cx, cy);
      p[0] = c.r;
      p[1] = c.g;
      p[2] = c.b;
      p[3] = c.a;
    }
  }
  return texels;
}

WorldBox gridBox(const sim::OccupancyGrid& grid) {
  return {grid.origin(), grid.origin() + sim::Vec2(grid.widthMeters(), grid.heightMeters())};
}

MapLayer::MapLayer(const sim::OccupancyGrid& grid, const MapColors& colors) : box_(gridBox(grid)) {
  if (grid.width() <= 0 || grid.height() <= 0) return;
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  if (grid.width() > max_size || grid.height() > max_size) {
    throw std::runtime_error("map of " + std::to_string(grid.width()) + "x" + std::to_string(grid.height()) +
                             " cells exceeds the GL texture limit of " + std::to_string(max_size));
  }
  const Image texels = mapTexels(grid, colors);
  GLuint id = 0;
  glGenTextures(1, &id);
  texture_ = id;
  glBindTexture(GL_TEXTURE_2D, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, grid.width(), grid.height(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
               texels.rgba.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
}

MapLayer::~MapLayer() {
  if (texture_) {
    const GLuint id = texture_;
    glDeleteTextures(1, &id);
  }
}

void MapLayer::draw(const Camera& camera) const {
  if (!texture_) return;
  const sim::Vec2 a = camera.toPixel(box_.min);  // bottom-left of the map: texel row 0
  const sim::Vec2 b = camera.toPixel(box_.max);
  glDisable(GL_BLEND);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glBegin(GL_QUADS);
  glTexCoord2f(0.0f, 0.0f);
  glVertex2d(a.x(), a.y());
  glTexCoord2f(1.0f, 0.0f);
  glVertex2d(b.x(), a.y());
  glTexCoord2f(1.0f, 1.0f);
  glVertex2d(b.x(), b.y());
  glTexCoord2f(0.0f, 1.0f);
  glVertex2d(a.x(), b.y());
  glEnd();
  glBindTexture(GL_TEXTURE_2D, 0);
  glDisable(GL_TEXTURE_2D);
  glEnable(GL_BLEND);
}

}  // namespace lookout::render
