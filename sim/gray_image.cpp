// Map image decoding. PGM is parsed by hand (it is a few lines); PNG goes
// through libpng with its classic interface, since its simplified interface
// converts colour to gray by luminance and 16-bit by gamma, unlike map_server,
// which averages the colour channels of the raw values.

#include "lookout/sim/gray_image.hpp"

#include <png.h>

#include <cctype>
#include <csetjmp>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>

#include "lookout/sim/input_error.hpp"
#include "lookout/sim/occupancy_grid.hpp"

namespace lookout::sim {

namespace {

// A map image has one pixel per grid cell.
constexpr long long kMaxPixels = kMaxGridCells;

[[noreturn]] void fail(const std::string& path, const std::string& rule) {
  throw InputError(path, 0, "", rule);
}

void checkSize(const std::string& path, long long width, long long height) {
  if (width <= 0 || height <= 0) fail(path, "image has no pixels");
  // Each side first: the product of two sides read as 2^32 overflows.
  if (width > kMaxPixels || height > kMaxPixels || width * height > kMaxPixels) {
    fail(path, "image is too large (" + std::to_string(width) + " x " + std::to_string(height) +
                   " pixels, at most " + std::to_string(kMaxPixels) + ")");
  }
}

// --- PGM ---------------------------------------------------------------

class PgmReader {
 public:
  PgmReader(const std::string& path, const std::string& data) : path_(path), data_(data) {}

  GrayImage read() {
    const bool ascii = data_[1] == '2';
    pos_ = 2;
    const long long width = number();
    const long long height = number();
    const long long maxval = number();
    checkSize(path_, width, height);
    if (maxval <= 0 || maxval > 65535) fail(path_, "PGM maxval must be in 1..65535");
    GrayImage image;
    image.width = static_cast<int>(width);
    image.height = static_cast<int>(height);
    image.pixels.resize(static_cast<std::size_t>(width * height));
    if (!ascii) {
      // Exactly one whitespace byte separates the header from the samples.
      if (pos_ >= data_.size() || !std::isspace(static_cast<unsigned char>(data_[pos_])))
        fail(path_, "PGM header is malformed");
      ++pos_;
    }
    const int bytes = maxval > 255 ? 2 : 1;
    for (auto& px : image.pixels) {
      long long v = 0;
      if (ascii) {
        v = number();
      } else {
        if (pos_ + bytes > data_.size()) fail(path_, "PGM pixel data is truncated");
        v = static_cast<unsigned char>(data_[pos_]);
        if (bytes == 2) v = v * 256 + static_cast<unsigned char>(data_[pos_ + 1]);
        pos_ += bytes;
      }
      if (v > maxval) fail(path_, "PGM sample exceeds maxval");
      px = static_cast<std::uint8_t>((v * 255 + maxval / 2) / maxval);
    }
    return image;
  }

 private:
  // Next decimal number, skipping whitespace and '#' comments.
  long long number() {
    for (;;) {
      while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
      if (pos_ < data_.size() && data_[pos_] == '#') {
        while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
        continue;
      }
      break;
    }
    if (pos_ >= data_.size() || !std::isdigit(static_cast<unsigned char>(data_[pos_])))
      fail(path_, "PGM is malformed or truncated");
    long long v = 0;
    while (pos_ < data_.size() && std::isdigit(static_cast<unsigned char>(data_[pos_]))) {
      v = v * 10 + (data_[pos_++] - '0');
      if (v > (1LL << 40)) fail(path_, "PGM number is too large");
    }
    return v;
  }

  const std::string& path_;
  const std::string& data_;
  std::size_t pos_ = 0;
};

// --- PNG ---------------------------------------------------------------

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// Raw decoded rows, filled by decodePng. Kept outside decodePng so that
// libpng's longjmp skips no C++ destructor.
struct PngRows {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int channels = 0;
  bool alpha = false;
  std::vector<png_byte> data;
  std::vector<png_bytep> rows;
};

// libpng's message, kept for Lookout's own error instead of libpng printing
// it to stderr (its default handlers do).
struct PngMessage {
  char text[160] = {};
};

void keepPngError(png_structp png, png_const_charp message) {
  auto* kept = static_cast<PngMessage*>(png_get_error_ptr(png));
  if (kept != nullptr && message != nullptr) std::snprintf(kept->text, sizeof kept->text, "%s", message);
  png_longjmp(png, 1);
}

void ignorePngWarning(png_structp, png_const_charp) {}

// Returns false on any libpng error (reported through longjmp).
bool decodePng(std::FILE* file, PngRows& out, bool& too_large, PngMessage& message) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &message, keepPngError, ignorePngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_read_info(png, info);
  if (static_cast<long long>(png_get_image_width(png, info)) *
          static_cast<long long>(png_get_image_height(png, info)) >
      kMaxPixels) {
    too_large = true;
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  // To 8 bits per channel: palettes to RGB, low-bit gray widened, 16-bit
  // scaled down, transparency to an alpha channel (ignored below).
  png_set_expand(png);
  png_set_scale_16(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  out.width = png_get_image_width(png, info);
  out.height = png_get_image_height(png, info);
  out.channels = png_get_channels(png, info);
  out.alpha = (png_get_color_type(png, info) & PNG_COLOR_MASK_ALPHA) != 0;
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  out.data.resize(row_bytes * out.height);
  out.rows.resize(out.height);
  for (png_uint_32 r = 0; r < out.height; ++r) out.rows[r] = out.data.data() + r * row_bytes;
  png_read_image(png, out.rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

GrayImage readPng(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) fail(path, "cannot open image file");
  PngRows raw;
  bool too_large = false;
  PngMessage message;
  if (!decodePng(file.get(), raw, too_large, message)) {
    if (too_large) fail(path, "image is too large");
    const std::string detail = message.text[0] != 0 ? std::string(" (libpng: ") + message.text + ")" : "";
    fail(path, "not a readable PNG image" + detail);
  }
  checkSize(path, raw.width, raw.height);
  GrayImage image;
  image.width = static_cast<int>(raw.width);
  image.height = static_cast<int>(raw.height);
  image.pixels.resize(static_cast<std::size_t>(raw.width) * raw.height);
  // map_server: the average of the colour channels, alpha left out.
  const int colours = raw.alpha ? raw.channels - 1 : raw.channels;
  for (png_uint_32 r = 0; r < raw.height; ++r) {
    const png_byte* row = raw.rows[r];
    for (png_uint_32 x = 0; x < raw.width; ++x) {
      int sum = 0;
      for (int c = 0; c < colours; ++c) sum += row[x * raw.channels + c];
      image.pixels[static_cast<std::size_t>(r) * raw.width + x] =
          static_cast<std::uint8_t>(sum / colours);
    }
  }
  return image;
}

bool encodePng(std::FILE* file, const GrayImage& image, std::vector<png_bytep>& rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, keepPngError, ignorePngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

GrayImage readGrayImage(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "image file not found or not readable");
  char magic[8] = {};
  in.read(magic, 8);
  const std::streamsize got = in.gcount();
  if (got >= 8 && static_cast<unsigned char>(magic[0]) == 0x89 && magic[1] == 'P' &&
      magic[2] == 'N' && magic[3] == 'G') {
    in.close();
    return readPng(path);
  }
  if (got >= 2 && magic[0] == 'P' && (magic[1] == '5' || magic[1] == '2')) {
    in.seekg(0);
    const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return PgmReader(path, data).read();
  }
  fail(path, "not a PGM (P5 or P2) or PNG image");
}

void writeGrayPng(const std::string& path, const GrayImage& image) {
  checkSize(path, image.width, image.height);
  if (image.pixels.size() != static_cast<std::size_t>(image.width) * image.height)
    fail(path, "pixel count does not match width x height");
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (!file) fail(path, "cannot create image file");
  std::vector<png_bytep> rows(image.height);
  std::vector<std::uint8_t> copy = image.pixels;
  for (int r = 0; r < image.height; ++r) rows[r] = copy.data() + static_cast<std::size_t>(r) * image.width;
  if (!encodePng(file.get(), image, rows)) fail(path, "could not write PNG");
}

}  // namespace lookout::sim
