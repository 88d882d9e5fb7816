#pragma once
// An off-screen OpenGL context on OSMesa (Mesa's software rasterizer): no
// display, no X server, nothing but memory. Drawing goes into a framebuffer
// object; readBack() returns the finished image top row first.
//
// Antialiasing, and why supersampling is the default: llvmpipe does support
// 4x multisampling, but resolving it costs about 7 ms per 800x800 frame on one
// core, more than the whole 200 fps budget. Drawing at twice the size and
// box-filtering on read-back gives the same 4 samples per pixel for about a
// quarter of that. Multisampling stays available (Antialiasing::Multisample),
// and is used under Auto only when supersampling would exceed the GL's
// framebuffer size limit.

#include <memory>
#include <string>

#include "lookout/render/image.hpp"

namespace lookout::render {

enum class Antialiasing {
  Auto,         // samples <= 1: Smooth; else Supersample (Multisample when too large)
  Smooth,       // one sample per pixel, GL line and point smoothing
  Multisample,  // MSAA framebuffer, resolved on read-back
  Supersample,  // drawn at k times the size (k = ceil(sqrt(samples))), box-filtered on read-back
};

const char* antialiasingName(Antialiasing mode);

struct GlContextConfig {
  int width = 800;   // px of the output image
  int height = 800;  // px
  int samples = 4;   // samples per pixel wanted (1 = none)
  Antialiasing antialiasing = Antialiasing::Auto;
};

class GlContext {
 public:
  // Throws std::runtime_error when OSMesa cannot create the context or the
  // framebuffers (the message says why), std::invalid_argument on a size
  // that is not positive.
  explicit GlContext(const GlContextConfig& config);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  int width() const;
  int height() const;
  // Drawing-buffer pixels per output pixel: multiply line widths and point
  // sizes by it (1 except when supersampling).
  double pixelScale() const;
  Antialiasing antialiasing() const;  // the mode in use (never Auto)
  int samples() const;                // samples per pixel actually taken
  std::string renderer() const;       // GL_RENDERER, e.g. "llvmpipe (LLVM 15...)"

  // Makes this context the current one (the others keep their state).
  void makeCurrent();
  // Makes the context current, binds the drawing buffer, clears it to
  // `clear`, and sets a projection in output pixels: x right, y down, (0, 0)
  // the image's top-left corner.
  void beginFrame(const Color& clear);
  // Backgrounds: what stays the same from frame to frame, drawn once.
  // Either draw a frame's background and keep it with saveBackground()
  // (same size as the frame), or draw a larger one directly after
  // beginBackground() (for a camera that moves without zooming).
  void saveBackground();
  // Binds a background buffer of width x height output pixels, cleared, with
  // a projection in its own output pixels (x right, y down).
  void beginBackground(int width, int height, const Color& clear);
  bool hasBackground() const;
  // Starts a frame from the background with its top-left corner at (x, y)
  // drawing-buffer pixels (pixelScale() per output pixel, y down); the part
  // of the frame it does not cover is cleared to `clear`.
  void beginFrameFromBackground(int x = 0, int y = 0, const Color& clear = Color{});
  // Largest buffer side the GL allows, in drawing-buffer pixels.
  int maxBufferSize() const;
  // Finishes drawing and writes the image (resized as needed) into out.
  void readBack(Image& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lookout::render
