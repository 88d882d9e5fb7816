// Cairo drawing with a FreeType font (see canvas.hpp).

#include "lookout/render/canvas.hpp"

#include <cairo-ft.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <fstream>
#include <memory>
#include <stdexcept>

namespace lookout::render {

// One FreeType library and face per canvas: figures are drawn on several
// threads at once in a sweep, and FreeType objects are not shared safely.
// Cairo may keep a font face in its caches after the canvas is gone, so the
// FreeType objects are freed by the face's own destroy callback, when Cairo
// lets go of it last.
struct Canvas::Font {
  cairo_font_face_t* cairo_face = nullptr;

  struct FreeTypeFace {
    FT_Library library = nullptr;
    FT_Face face = nullptr;
  };
  static void release(void* data) {
    auto* ft = static_cast<FreeTypeFace*>(data);
    FT_Done_Face(ft->face);
    FT_Done_FreeType(ft->library);
    delete ft;
  }

  explicit Font(const std::string& path) {
    if (!std::ifstream(path).good()) {
      throw std::runtime_error("font file not found: " + path +
                               " (figures need a TrueType font: install fonts-dejavu-core)");
    }
    auto ft = std::make_unique<FreeTypeFace>();
    if (FT_Init_FreeType(&ft->library) != 0) throw std::runtime_error("FreeType failed to start");
    if (FT_New_Face(ft->library, path.c_str(), 0, &ft->face) != 0) {
      FT_Done_FreeType(ft->library);
      throw std::runtime_error("FreeType cannot read the font " + path);
    }
    cairo_face = cairo_ft_font_face_create_for_ft_face(ft->face, 0);
    static const cairo_user_data_key_t key{};
    if (cairo_font_face_set_user_data(cairo_face, &key, ft.get(), &Font::release) != CAIRO_STATUS_SUCCESS) {
      cairo_font_face_destroy(cairo_face);
      FT_Done_Face(ft->face);
      FT_Done_FreeType(ft->library);
      throw std::runtime_error("Cairo cannot take the font " + path);
    }
    ft.release();
  }
  ~Font() { cairo_font_face_destroy(cairo_face); }
};

Canvas::Canvas(cairo_surface_t* surface, const std::string& font_path)
    : cr_(cairo_create(surface)), font_(std::make_unique<Font>(font_path)) {
  cairo_set_font_face(cr_, font_->cairo_face);
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
}

Canvas::~Canvas() {
  cairo_destroy(cr_);
}

void Canvas::setColor(const Color& c) { cairo_set_source_rgba(cr_, c.r, c.g, c.b, c.a); }

void Canvas::setFont(double size) { cairo_set_font_size(cr_, size); }

void Canvas::fill(const Color& c) {
  setColor(c);
  cairo_paint(cr_);
}

void Canvas::line(const Vec2& a, const Vec2& b, double width, const Color& c, double dash) {
  polyline({a, b}, width, c, false, dash);
}

void Canvas::polyline(const std::vector<Vec2>& points, double width, const Color& c, bool closed, double dash) {
  if (points.size() < 2) return;
  cairo_new_path(cr_);
  cairo_move_to(cr_, points[0].x(), points[0].y());
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr_, points[i].x(), points[i].y());
  if (closed) cairo_close_path(cr_);
  if (dash > 0.0) {
    const double pattern[2] = {dash, dash};
    cairo_set_dash(cr_, pattern, 2, 0.0);
  }
  cairo_set_line_width(cr_, width);
  setColor(c);
  cairo_stroke(cr_);
  cairo_set_dash(cr_, nullptr, 0, 0.0);
}

void Canvas::polygon(const std::vector<Vec2>& points, const Color& c) {
  if (points.size() < 3) return;
  cairo_new_path(cr_);
  cairo_move_to(cr_, points[0].x(), points[0].y());
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr_, points[i].x(), points[i].y());
  cairo_close_path(cr_);
  cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_EVEN_ODD);
  setColor(c);
  cairo_fill(cr_);
}

void Canvas::rect(const Vec2& min, const Vec2& max, const Color& c) {
  cairo_new_path(cr_);
  cairo_rectangle(cr_, min.x(), min.y(), max.x() - min.x(), max.y() - min.y());
  setColor(c);
  cairo_fill(cr_);
}

void Canvas::rectOutline(const Vec2& min, const Vec2& max, double width, const Color& c) {
  polyline({min, {max.x(), min.y()}, max, {min.x(), max.y()}}, width, c, true);
}

void Canvas::disc(const Vec2& center, double radius, const Color& c) {
  cairo_new_path(cr_);
  cairo_arc(cr_, center.x(), center.y(), radius, 0.0, 2.0 * M_PI);
  setColor(c);
  cairo_fill(cr_);
}

void Canvas::circle(const Vec2& center, double radius, double width, const Color& c) {
  cairo_new_path(cr_);
  cairo_arc(cr_, center.x(), center.y(), radius, 0.0, 2.0 * M_PI);
  cairo_set_line_width(cr_, width);
  setColor(c);
  cairo_stroke(cr_);
}

void Canvas::square(const Vec2& center, double half, const Color& fill, const Color& rim) {
  const Vec2 d(half, half);
  rect(center - d, center + d, fill);
  rectOutline(center - d, center + d, 1.2, rim);
}

void Canvas::cross(const Vec2& center, double half, double width, const Color& c) {
  line(center - Vec2(half, half), center + Vec2(half, half), width, c);
  line(center - Vec2(half, -half), center + Vec2(half, -half), width, c);
}

void Canvas::image(const Image& texels, const Box& into) {
  if (texels.empty()) return;
  // Cairo's ARGB32 is premultiplied, native-endian 32-bit words.
  cairo_surface_t* source = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, texels.width, texels.height);
  cairo_surface_flush(source);
  unsigned char* data = cairo_image_surface_get_data(source);
  const int stride = cairo_image_surface_get_stride(source);
  for (int y = 0; y < texels.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
    for (int x = 0; x < texels.width; ++x) {
      const std::uint8_t* p = texels.pixel(x, y);
      const std::uint32_t a = p[3];
      row[x] = a << 24 | (p[0] * a / 255) << 16 | (p[1] * a / 255) << 8 | (p[2] * a / 255);
    }
  }
  cairo_surface_mark_dirty(source);
  cairo_save(cr_);
  cairo_translate(cr_, into.min.x(), into.min.y());
  cairo_scale(cr_, (into.max.x() - into.min.x()) / texels.width, (into.max.y() - into.min.y()) / texels.height);
  cairo_set_source_surface(cr_, source, 0.0, 0.0);
  cairo_pattern_set_filter(cairo_get_source(cr_), CAIRO_FILTER_NEAREST);
  cairo_rectangle(cr_, 0.0, 0.0, texels.width, texels.height);
  cairo_fill(cr_);
  cairo_restore(cr_);
  cairo_surface_destroy(source);
}

void Canvas::clip(const Box& box) {
  cairo_save(cr_);
  cairo_new_path(cr_);
  cairo_rectangle(cr_, box.min.x(), box.min.y(), box.max.x() - box.min.x(), box.max.y() - box.min.y());
  cairo_clip(cr_);
}

void Canvas::unclip() { cairo_restore(cr_); }

TextExtent Canvas::measure(const std::string& text, double size) {
  setFont(size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr_, text.c_str(), &extents);
  cairo_font_extents_t font;
  cairo_font_extents(cr_, &font);
  return {extents.x_advance, font.ascent, font.descent};
}

Box Canvas::textBox(double x, double y, const std::string& text, double size, TextAlign align) {
  const TextExtent e = measure(text, size);
  const double left = align == TextAlign::Left ? x : align == TextAlign::Center ? x - 0.5 * e.width : x - e.width;
  return {{left, y - e.ascent}, {left + e.width, y + e.descent}};
}

void Canvas::text(double x, double y, const std::string& text, double size, const Color& c, TextAlign align) {
  const Box box = textBox(x, y, text, size, align);
  setColor(c);
  cairo_move_to(cr_, box.min.x(), y);
  cairo_show_text(cr_, text.c_str());
  cairo_new_path(cr_);
}

void Canvas::textUp(double x, double y, const std::string& text, double size, const Color& c) {
  const double width = measure(text, size).width;
  cairo_save(cr_);
  cairo_translate(cr_, x, y);
  cairo_rotate(cr_, -0.5 * M_PI);
  setColor(c);
  cairo_move_to(cr_, -0.5 * width, 0.0);
  cairo_show_text(cr_, text.c_str());
  cairo_new_path(cr_);
  cairo_restore(cr_);
}

}  // namespace lookout::render
