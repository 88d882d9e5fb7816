// FreeType rasterization and CPU blending (see text.hpp).

#include "render/text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace lookout::render {

struct Font::Library {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  int size = 0;  // the pixel size the face is set to
};

std::u32string decodeUtf8(const std::string& text) {
  std::u32string out;
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xe ? 2 : (c >> 3) == 0x1e ? 3 : -1;
    if (extra < 0 || i + extra >= text.size()) {
      out.push_back(0xfffd);
      ++i;
      continue;
    }
    char32_t code = extra == 0 ? c : c & (0x3f >> extra);
    bool valid = true;
    for (int k = 1; k <= extra; ++k) {
      const unsigned char d = static_cast<unsigned char>(text[i + k]);
      if ((d >> 6) != 0x2) valid = false;
      code = (code << 6) | (d & 0x3f);
    }
    out.push_back(valid ? code : 0xfffd);
    i += valid ? extra + 1 : 1;
  }
  return out;
}

Font::Font(const std::string& path) : library_(std::make_unique<Library>()) {
  if (!std::ifstream(path).good()) {
    throw std::runtime_error("font file not found: " + path +
                             " (the renderer needs a TrueType font: install fonts-dejavu-core)");
  }
  if (FT_Init_FreeType(&library_->library) != 0) throw std::runtime_error("FreeType failed to start");
  if (FT_New_Face(library_->library, path.c_str(), 0, &library_->face) != 0) {
    FT_Done_FreeType(library_->library);
    throw std::runtime_error("FreeType cannot read the font " + path);
  }
}

Font::~Font() {
  if (library_->face) FT_Done_Face(library_->face);
  if (library_->library) FT_Done_FreeType(library_->library);
}

const Font::Glyph& Font::glyph(char32_t code, int size_px) {
  const auto key = std::make_pair(size_px, code);
  auto found = cache_.find(key);
  if (found != cache_.end()) return found->second;

  FT_Face face = library_->face;
  if (library_->size != size_px) {
    FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(size_px));
    library_->size = size_px;
  }
  Glyph g;
  if (FT_Load_Char(face, code, FT_LOAD_RENDER | FT_LOAD_TARGET_NORMAL) == 0) {
    const FT_Bitmap& bitmap = face->glyph->bitmap;
    g.width = static_cast<int>(bitmap.width);
    g.rows = static_cast<int>(bitmap.rows);
    g.left = face->glyph->bitmap_left;
    g.top = face->glyph->bitmap_top;
    g.advance = static_cast<int>(face->glyph->advance.x >> 6);
    g.coverage.resize(static_cast<std::size_t>(g.width) * g.rows);
    for (int r = 0; r < g.rows; ++r) {
      for (int c = 0; c < g.width; ++c) g.coverage[r * g.width + c] = bitmap.buffer[r * bitmap.pitch + c];
    }
  }
  return cache_.emplace(key, std::move(g)).first->second;
}

TextExtent Font::measure(const std::string& text, int size_px) {
  TextExtent extent;
  for (char32_t code : decodeUtf8(text)) {
    const Glyph& g = glyph(code, size_px);
    extent.width += g.advance;
    extent.ascent = std::max(extent.ascent, g.top);
    extent.descent = std::max(extent.descent, g.rows - g.top);
  }
  return extent;
}

void Font::draw(Image& image, double x, double y, const std::string& text, int size_px, const Color& color,
                TextAlign align) {
  int pen_x = static_cast<int>(std::lround(x));
  const int base_y = static_cast<int>(std::lround(y));
  if (align != TextAlign::Left) {
    const int w = measure(text, size_px).width;
    pen_x -= align == TextAlign::Center ? w / 2 : w;
  }
  for (char32_t code : decodeUtf8(text)) {
    const Glyph& g = glyph(code, size_px);
    for (int r = 0; r < g.rows; ++r) {
      for (int c = 0; c < g.width; ++c) {
        const unsigned char cov = g.coverage[r * g.width + c];
        if (cov) blendPixel(image, pen_x + g.left + c, base_y - g.top + r, color, cov / 255.0f);
      }
    }
    pen_x += g.advance;
  }
}

void Font::drawVertical(Image& image, double x, double y, const std::string& text, int size_px,
                        const Color& color) {
  // Lay the text out horizontally in an alpha buffer, then blend it rotated.
  const TextExtent extent = measure(text, size_px);
  const int w = extent.width, h = extent.ascent + extent.descent;
  if (w <= 0 || h <= 0) return;
  std::vector<float> alpha(static_cast<std::size_t>(w) * h, 0.0f);
  int pen = 0;
  for (char32_t code : decodeUtf8(text)) {
    const Glyph& g = glyph(code, size_px);
    for (int r = 0; r < g.rows; ++r) {
      for (int c = 0; c < g.width; ++c) {
        const int ax = pen + g.left + c, ay = extent.ascent - g.top + r;
        if (ax >= 0 && ax < w && ay >= 0 && ay < h) alpha[ay * w + ax] = g.coverage[r * g.width + c] / 255.0f;
      }
    }
    pen += g.advance;
  }
  // Counter-clockwise: text column ax goes up the image, text row ay goes right.
  const int x0 = static_cast<int>(std::lround(x)) - extent.ascent;
  const int y0 = static_cast<int>(std::lround(y)) + w / 2;
  for (int ay = 0; ay < h; ++ay) {
    for (int ax = 0; ax < w; ++ax) {
      const float a = alpha[ay * w + ax];
      if (a > 0.0f) blendPixel(image, x0 + ay, y0 - ax, color, a);
    }
  }
}

}  // namespace lookout::render
