#pragma once
// Figures through Cairo: one drawing gives PNG, SVG or PDF (figure_file.hpp
// picks the surface), with text set in a real font. Why Cairo: it is in
// Debian (libcairo2-dev), it writes raster and vector output from the same
// calls, it sets text through FreeType with antialiasing and kerning, and it
// needs no GL, so a figure costs neither a GL context nor loading OSMesa.
//
// Coordinates are figure units, x right and y down from the top-left corner;
// a PNG has one pixel per unit, SVG and PDF one point per unit. The font is
// read from a file through FreeType (DejaVu Sans by default), never looked up
// through fontconfig, so that the same figure comes out on every machine.

#include <memory>
#include <string>
#include <vector>

#include "lookout/render/image.hpp"
#include "lookout/sim/geometry.hpp"

typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;

namespace lookout::render {

using sim::Vec2;

constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

enum class TextAlign { Left, Center, Right };

// How far a line of text reaches from its pen position: width, ascent above
// and descent below the baseline.
struct TextExtent {
  double width = 0.0;
  double ascent = 0.0;
  double descent = 0.0;
};

// A rectangle in figure units (for label placement and tests).
struct Box {
  Vec2 min = Vec2::Zero();
  Vec2 max = Vec2::Zero();
  bool overlaps(const Box& o) const {
    return min.x() < o.max.x() && o.min.x() < max.x() && min.y() < o.max.y() && o.min.y() < max.y();
  }
  bool inside(double width, double height) const {
    return min.x() >= 0.0 && min.y() >= 0.0 && max.x() <= width && max.y() <= height;
  }
};

class Canvas {
 public:
  // Draws on `surface` (kept referenced). Throws std::runtime_error naming
  // the font file when FreeType cannot read it (install fonts-dejavu-core).
  Canvas(cairo_surface_t* surface, const std::string& font_path = kDefaultFontPath);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  void fill(const Color& c);  // the whole surface
  void line(const Vec2& a, const Vec2& b, double width, const Color& c, double dash = 0.0);
  void polyline(const std::vector<Vec2>& points, double width, const Color& c, bool closed = false,
                double dash = 0.0);
  void polygon(const std::vector<Vec2>& points, const Color& c);  // filled (even-odd)
  void rect(const Vec2& min, const Vec2& max, const Color& c);    // filled
  void rectOutline(const Vec2& min, const Vec2& max, double width, const Color& c);
  void disc(const Vec2& center, double radius, const Color& c);
  void circle(const Vec2& center, double radius, double width, const Color& c);
  void square(const Vec2& center, double half, const Color& fill, const Color& rim);
  void cross(const Vec2& center, double half, double width, const Color& c);
  // An RGBA image (one texel per unit before scaling) drawn into the box,
  // nearest-neighbour so that map cells stay sharp.
  void image(const Image& texels, const Box& into);
  // Restricts drawing to the box until unclip().
  void clip(const Box& box);
  void unclip();

  TextExtent measure(const std::string& text, double size);
  // The text's ink-and-advance box when drawn at (x, baseline y).
  Box textBox(double x, double y, const std::string& text, double size, TextAlign align = TextAlign::Left);
  // UTF-8 text, its baseline at y; `align` says where x is on it.
  void text(double x, double y, const std::string& text, double size, const Color& c,
            TextAlign align = TextAlign::Left);
  // Reading upwards, centred on (x, y), x the baseline's column (a y axis label).
  void textUp(double x, double y, const std::string& text, double size, const Color& c);

  cairo_t* cairo() { return cr_; }

 private:
  void setColor(const Color& c);
  void setFont(double size);
  cairo_t* cr_ = nullptr;
  struct Font;
  std::unique_ptr<Font> font_;
};

}  // namespace lookout::render
