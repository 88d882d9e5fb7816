#pragma once
// A figure drawn once and written as PNG, SVG or PDF, the format named by
// the file's extension (see canvas.hpp for why Cairo). Files are written
// beside the target and renamed, so a failed write leaves nothing half done.

#include <functional>
#include <string>
#include <vector>

#include "lookout/render/canvas.hpp"
#include "lookout/render/image.hpp"

namespace lookout::render {

enum class FigureFormat { Png, Svg, Pdf };

const char* figureExtension(FigureFormat format);  // ".png", ".svg", ".pdf"

// The format a file name's extension names (any case). Throws
// sim::InputError naming the file and `option` otherwise.
FigureFormat figureFormatOf(const std::string& path, const std::string& option);

// "png,svg" -> {Png, Svg}: the formats of `--plot-formats`, each once, in the
// order given. Throws sim::InputError naming `option` on an unknown one or
// an empty list.
std::vector<FigureFormat> parseFigureFormats(const std::string& text, const std::string& option);

using DrawFigure = std::function<void(Canvas&)>;

// Draws the figure (width x height units) and writes it. Throws
// sim::InputError naming the file when its folder cannot be created or it
// cannot be written, std::runtime_error when the font cannot be read.
void writeFigure(const std::string& path, double width, double height, const DrawFigure& draw,
                 const std::string& font_path = kDefaultFontPath);

// The figure as an RGBA image, width x height pixels (what its PNG holds).
Image rasterFigure(int width, int height, const DrawFigure& draw, const std::string& font_path = kDefaultFontPath);

// A 1 x 1 canvas for layouts alone (they measure text before the figure's
// size is known).
void withMeasuringCanvas(const std::string& font_path, const DrawFigure& use);

}  // namespace lookout::render
