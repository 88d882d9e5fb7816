#pragma once
// Text through FreeType, blended straight into a read-back image on the CPU:
// glyphs are rasterized once per size and cached, so an overlay of a few
// lines costs a few microseconds and is sharp whatever the GL antialiasing.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace lookout::render {

constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// How far a line of text reaches, in px: width from the pen start, ascent
// above and descent below the baseline.
struct TextExtent {
  int width = 0;
  int ascent = 0;
  int descent = 0;
};

enum class TextAlign { Left, Center, Right };

class Font {
 public:
  // Throws std::runtime_error naming the file when it is missing or not a
  // font FreeType can read (install fonts-dejavu-core for the default).
  explicit Font(const std::string& path = kDefaultFontPath);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  TextExtent measure(const std::string& text, int size_px);
  // Left, centre or right of the text at x, baseline at y. UTF-8.
  void draw(Image& image, double x, double y, const std::string& text, int size_px, const Color& color,
            TextAlign align = TextAlign::Left);
  // Reading upwards (rotated 90 degrees counter-clockwise), centred on
  // (x, y), for a vertical axis label; x is the baseline's column.
  void drawVertical(Image& image, double x, double y, const std::string& text, int size_px, const Color& color);

 private:
  struct Glyph {
    int width = 0, rows = 0;  // bitmap size
    int left = 0, top = 0;    // bitmap offset from the pen, top above the baseline
    int advance = 0;          // px
    std::vector<unsigned char> coverage;
  };
  const Glyph& glyph(char32_t code, int size_px);
  struct Library;
  std::unique_ptr<Library> library_;
  std::map<std::pair<int, char32_t>, Glyph> cache_;
};

// Unicode code points of a UTF-8 string (invalid bytes become U+FFFD).
std::u32string decodeUtf8(const std::string& text);

}  // namespace lookout::render
