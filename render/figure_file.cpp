// PNG, SVG and PDF surfaces (see figure_file.hpp).

#include "lookout/render/figure_file.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "lookout/sim/input_error.hpp"

namespace lookout::render {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// Cairo's ARGB32 (premultiplied, native-endian words) to straight RGBA bytes.
Image toImage(cairo_surface_t* surface) {
  cairo_surface_flush(surface);
  const int width = cairo_image_surface_get_width(surface), height = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
    for (int x = 0; x < width; ++x) {
      const std::uint32_t p = row[x];
      const unsigned a = p >> 24;
      std::uint8_t* out = image.pixel(x, y);
      for (int k = 0; k < 3; ++k) {
        const unsigned c = (p >> (16 - 8 * k)) & 0xff;
        out[k] = static_cast<std::uint8_t>(a == 0 ? 0 : std::min(255u, (c * 255 + a / 2) / a));
      }
      out[3] = static_cast<std::uint8_t>(a);
    }
  }
  return image;
}

void drawOn(cairo_surface_t* surface, const DrawFigure& draw, const std::string& font_path) {
  Canvas canvas(surface, font_path);
  draw(canvas);
}

// Writes the figure into `file` (the temporary name); false when Cairo failed.
bool render(const std::string& file, FigureFormat format, double width, double height, const DrawFigure& draw,
            const std::string& font_path) {
  cairo_surface_t* surface = nullptr;
  switch (format) {
    case FigureFormat::Png:
      surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(std::ceil(width)),
                                           static_cast<int>(std::ceil(height)));
      break;
    case FigureFormat::Svg: surface = cairo_svg_surface_create(file.c_str(), width, height); break;
    case FigureFormat::Pdf: surface = cairo_pdf_surface_create(file.c_str(), width, height); break;
  }
  try {
    drawOn(surface, draw, font_path);
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_status_t status = CAIRO_STATUS_SUCCESS;
  if (format == FigureFormat::Png) status = cairo_surface_write_to_png(surface, file.c_str());
  cairo_surface_finish(surface);
  if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  return status == CAIRO_STATUS_SUCCESS;
}

}  // namespace

const char* figureExtension(FigureFormat format) {
  switch (format) {
    case FigureFormat::Png: return ".png";
    case FigureFormat::Svg: return ".svg";
    case FigureFormat::Pdf: return ".pdf";
  }
  return ".png";
}

FigureFormat figureFormatOf(const std::string& path, const std::string& option) {
  const std::string extension = lower(fs::path(path).extension().string());
  for (FigureFormat f : {FigureFormat::Png, FigureFormat::Svg, FigureFormat::Pdf}) {
    if (extension == figureExtension(f)) return f;
  }
  throw sim::InputError(path, 0, option, "a figure's name must end in .png, .svg or .pdf");
}

std::vector<FigureFormat> parseFigureFormats(const std::string& text, const std::string& option) {
  std::vector<FigureFormat> formats;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    const std::string name = lower(item);
    FigureFormat format;
    if (name == "png") format = FigureFormat::Png;
    else if (name == "svg") format = FigureFormat::Svg;
    else if (name == "pdf") format = FigureFormat::Pdf;
    else throw sim::InputError(option, 0, item, "not a figure format: give png, svg or pdf, or several as png,pdf");
    if (std::find(formats.begin(), formats.end(), format) == formats.end()) formats.push_back(format);
  }
  if (formats.empty()) throw sim::InputError(option, 0, text, "give at least one of png, svg, pdf");
  return formats;
}

void writeFigure(const std::string& path, double width, double height, const DrawFigure& draw,
                 const std::string& font_path) {
  const FigureFormat format = figureFormatOf(path, "");
  const fs::path target(path);
  std::error_code error;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), error);
    if (error || !fs::is_directory(target.parent_path())) {
      throw sim::InputError(path, 0, "", "the figure's folder cannot be created");
    }
  }
  if (fs::is_directory(target, error)) throw sim::InputError(path, 0, "", "is a folder, not a figure file");
  const std::string partial = path + ".part";
  bool written = false;
  try {
    written = render(partial, format, width, height, draw, font_path);
  } catch (...) {
    fs::remove(partial, error);
    throw;
  }
  if (written) fs::rename(partial, target, error);
  if (!written || error) {
    fs::remove(partial, error);
    throw sim::InputError(path, 0, "", "the figure cannot be written");
  }
}

Image rasterFigure(int width, int height, const DrawFigure& draw, const std::string& font_path) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  try {
    drawOn(surface, draw, font_path);
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  Image image = toImage(surface);
  cairo_surface_destroy(surface);
  return image;
}

void withMeasuringCanvas(const std::string& font_path, const DrawFigure& use) {
  (void)rasterFigure(1, 1, use, font_path);
}

}  // namespace lookout::render
