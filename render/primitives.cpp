// Primitives on legacy GL: immediate mode for the few large shapes, client
// vertex arrays for batches (see primitives.hpp).

#include "lookout/render/primitives.hpp"

#include <algorithm>
#include <cmath>

#include "lookout/render/gl_api.hpp"
#include "lookout/render/gl_context.hpp"

namespace lookout::render {

namespace {

void color(const Color& c) { glColor4f(c.r, c.g, c.b, c.a); }
void vertex(const Vec2& p) { glVertex2d(p.x(), p.y()); }

void pushColor(std::vector<float>& rgba, const Color& c) {
  rgba.insert(rgba.end(), {c.r, c.g, c.b, c.a});
}

}  // namespace

void LineBatch::add(const Vec2& a, const Vec2& b, const Color& c) { add(a, b, c, c); }

void LineBatch::add(const Vec2& a, const Vec2& b, const Color& ca, const Color& cb) {
  xy.insert(xy.end(), {static_cast<float>(a.x()), static_cast<float>(a.y()), static_cast<float>(b.x()),
                       static_cast<float>(b.y())});
  pushColor(rgba, ca);
  pushColor(rgba, cb);
}

Painter::Painter(const GlContext& context)
    : scale_(context.pixelScale()), smooth_edges_(context.antialiasing() == Antialiasing::Smooth) {}

int Painter::circleSegments(double radius) {
  // About 5 px per segment: round to a fraction of a pixel, and few enough
  // joints that smoothed lines (which overlap at each joint) look even.
  return std::clamp(static_cast<int>(std::ceil(2.0 * sim::kPi * radius / 5.0)), 16, 256);
}

void Painter::line(const Vec2& a, const Vec2& b, double width, const Color& c) const {
  glLineWidth(static_cast<float>(width * scale_));
  color(c);
  glBegin(GL_LINES);
  vertex(a);
  vertex(b);
  glEnd();
}

void Painter::polyline(const std::vector<Vec2>& points, double width, const Color& c, bool closed) const {
  if (points.size() < 2) return;
  glLineWidth(static_cast<float>(width * scale_));
  color(c);
  glBegin(closed ? GL_LINE_LOOP : GL_LINE_STRIP);
  for (const Vec2& p : points) vertex(p);
  glEnd();
}

void Painter::lines(const LineBatch& batch, double width) const {
  if (batch.empty()) return;
  glLineWidth(static_cast<float>(width * scale_));
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, batch.xy.data());
  glColorPointer(4, GL_FLOAT, 0, batch.rgba.data());
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(batch.xy.size() / 2));
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void Painter::circle(const Vec2& center, double radius, double width, const Color& c) const {
  const int n = circleSegments(radius);
  glLineWidth(static_cast<float>(width * scale_));
  color(c);
  glBegin(GL_LINE_LOOP);
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * sim::kPi * i / n;
    glVertex2d(center.x() + radius * std::cos(a), center.y() + radius * std::sin(a));
  }
  glEnd();
}

void Painter::disc(const Vec2& center, double radius, const Color& c) const {
  const int n = circleSegments(radius);
  color(c);
  glBegin(GL_TRIANGLE_FAN);
  vertex(center);
  for (int i = 0; i <= n; ++i) {
    const double a = 2.0 * sim::kPi * i / n;
    glVertex2d(center.x() + radius * std::cos(a), center.y() + radius * std::sin(a));
  }
  glEnd();
  // One sample per pixel: a smooth line along the rim hides the jagged edge.
  if (smooth_edges_ && radius > 1.0) circle(center, radius - 0.25, 1.0, c);
}

void Painter::arrow(const Vec2& from, const Vec2& to, double width, double head, const Color& c) const {
  const Vec2 d = to - from;
  const double length = d.norm();
  if (!(length > 1e-9)) return;
  const Vec2 u = d / length;
  const Vec2 n(-u.y(), u.x());
  head = std::min(head, length);
  const Vec2 base = to - head * u;
  line(from, base + 0.1 * head * u, width, c);
  triangles({to, base + 0.45 * head * n, base - 0.45 * head * n}, c);
}

void Painter::triangles(const std::vector<Vec2>& corners, const Color& c) const {
  color(c);
  glBegin(GL_TRIANGLES);
  for (const Vec2& p : corners) vertex(p);
  glEnd();
  if (!smooth_edges_) return;
  glLineWidth(1.0f);
  for (std::size_t i = 0; i + 2 < corners.size(); i += 3) {
    glBegin(GL_LINE_LOOP);
    for (std::size_t k = 0; k < 3; ++k) vertex(corners[i + k]);
    glEnd();
  }
}

void Painter::rect(const Vec2& min, const Vec2& max, const Color& c) const {
  color(c);
  glRectd(min.x(), min.y(), max.x(), max.y());
}

}  // namespace lookout::render
