// OSMesa context, framebuffer objects and read-back (see gl_context.hpp for
// the antialiasing choice).

#include "lookout/render/gl_context.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "lookout/render/gl_api.hpp"
#include "lookout/render/supersample.hpp"

namespace lookout::render {

const char* antialiasingName(Antialiasing mode) {
  switch (mode) {
    case Antialiasing::Auto: return "auto";
    case Antialiasing::Smooth: return "smooth";
    case Antialiasing::Multisample: return "multisample";
    case Antialiasing::Supersample: return "supersample";
  }
  return "?";
}

namespace {

struct Framebuffer {
  GLuint fbo = 0;
  GLuint color = 0;
};

Framebuffer makeFramebuffer(int width, int height, int samples) {
  Framebuffer fb;
  glGenFramebuffers(1, &fb.fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fb.fbo);
  glGenRenderbuffers(1, &fb.color);
  glBindRenderbuffer(GL_RENDERBUFFER, fb.color);
  if (samples > 1) {
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  } else {
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  }
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, fb.color);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("OpenGL framebuffer " + std::to_string(width) + "x" +
                             std::to_string(height) + " with " + std::to_string(samples) +
                             " samples is incomplete (status " + std::to_string(status) + ")");
  }
  return fb;
}

void deleteFramebuffer(Framebuffer& fb) {
  if (fb.fbo) glDeleteFramebuffers(1, &fb.fbo);
  if (fb.color) glDeleteRenderbuffers(1, &fb.color);
  fb = Framebuffer{};
}

void blit(const Framebuffer& from, const Framebuffer& to, int width, int height) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from.fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to.fbo);
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

}  // namespace

struct GlContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> window;  // OSMesa's own (unused) colour buffer
  int width = 0, height = 0;          // output image
  int draw_width = 0, draw_height = 0;
  int scale = 1;  // supersampling factor per axis
  int samples = 1;
  Antialiasing mode = Antialiasing::Smooth;
  Framebuffer draw;        // where primitives go
  Framebuffer resolve;     // single-sample copy of an MSAA buffer
  Framebuffer background;  // saved by saveBackground() or drawn after beginBackground()
  int background_width = 0, background_height = 0;  // drawing px
  bool has_background = false;
  int max_size = 0;
  std::vector<unsigned char> readback;  // drawing-buffer rows (a band of them), bottom row first

  void makeCurrent() {
    if (OSMesaGetCurrentContext() == context) return;
    if (!OSMesaMakeCurrent(context, window.data(), GL_UNSIGNED_BYTE, kWindow, kWindow)) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
  }
  void setupFrame() { setupBuffer(draw, draw_width, draw_height); }
  void setupBuffer(const Framebuffer& fb, int buffer_width, int buffer_height) {
    glBindFramebuffer(GL_FRAMEBUFFER, fb.fbo);
    glViewport(0, 0, buffer_width, buffer_height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, static_cast<double>(buffer_width) / scale, static_cast<double>(buffer_height) / scale, 0.0, -1.0,
            1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    if (mode == Antialiasing::Smooth) {
      glEnable(GL_LINE_SMOOTH);
      glEnable(GL_POINT_SMOOTH);
      glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    } else {
      glDisable(GL_LINE_SMOOTH);
      glDisable(GL_POINT_SMOOTH);
    }
    if (mode == Antialiasing::Multisample) glEnable(GL_MULTISAMPLE);
  }
  static constexpr int kWindow = 16;
  static constexpr int kBandRows = 32;  // output rows per read-back band
};

GlContext::GlContext(const GlContextConfig& config) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  if (config.width <= 0 || config.height <= 0) {
    throw std::invalid_argument("render size must be positive, got " + std::to_string(config.width) +
                                "x" + std::to_string(config.height));
  }
  s.width = config.width;
  s.height = config.height;

  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                            OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 0, 0};
  s.context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!s.context) {
    throw std::runtime_error("OSMesa could not create an OpenGL 3.0 compatibility context "
                             "(is libosmesa6 installed?)");
  }
  s.window.assign(Impl::kWindow * Impl::kWindow * 4, 0);
  s.makeCurrent();

  GLint max_samples = 0, max_size = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  s.max_size = max_size;
  const int wanted = std::max(1, config.samples);
  const int factor = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(wanted)) - 1e-9));
  const bool fits = std::max(s.width, s.height) * factor <= max_size;

  s.mode = config.antialiasing;
  if (s.mode == Antialiasing::Auto) {
    if (wanted <= 1) s.mode = Antialiasing::Smooth;
    else if (fits) s.mode = Antialiasing::Supersample;
    else if (max_samples > 1) s.mode = Antialiasing::Multisample;
    else s.mode = Antialiasing::Smooth;
  }
  if (s.mode == Antialiasing::Multisample && max_samples <= 1) s.mode = Antialiasing::Supersample;
  if (s.mode == Antialiasing::Supersample && !fits) {
    throw std::runtime_error("supersampled framebuffer " + std::to_string(s.width * factor) + " px exceeds "
                             "the GL limit of " + std::to_string(max_size) + " px");
  }

  s.draw_width = s.width;
  s.draw_height = s.height;
  switch (s.mode) {
    case Antialiasing::Supersample:
      s.scale = factor;
      s.samples = factor * factor;
      s.draw_width = s.width * factor;
      s.draw_height = s.height * factor;
      break;
    case Antialiasing::Multisample:
      s.samples = std::min(wanted, static_cast<int>(max_samples));
      break;
    default:
      s.samples = 1;
      break;
  }
  s.draw = makeFramebuffer(s.draw_width, s.draw_height, s.mode == Antialiasing::Multisample ? s.samples : 1);
  if (s.mode == Antialiasing::Multisample) s.resolve = makeFramebuffer(s.width, s.height, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
}

GlContext::~GlContext() {
  Impl& s = *impl_;
  if (!s.context) return;
  if (OSMesaMakeCurrent(s.context, s.window.data(), GL_UNSIGNED_BYTE, Impl::kWindow, Impl::kWindow)) {
    deleteFramebuffer(s.draw);
    deleteFramebuffer(s.resolve);
    deleteFramebuffer(s.background);
  }
  OSMesaDestroyContext(s.context);
}

int GlContext::width() const { return impl_->width; }
int GlContext::height() const { return impl_->height; }
double GlContext::pixelScale() const { return impl_->scale; }
Antialiasing GlContext::antialiasing() const { return impl_->mode; }
int GlContext::samples() const { return impl_->samples; }
bool GlContext::hasBackground() const { return impl_->has_background; }

void GlContext::makeCurrent() { impl_->makeCurrent(); }

std::string GlContext::renderer() const {
  impl_->makeCurrent();
  const GLubyte* name = glGetString(GL_RENDERER);
  return name ? reinterpret_cast<const char*>(name) : "";
}

void GlContext::beginFrame(const Color& clear) {
  Impl& s = *impl_;
  s.makeCurrent();
  s.setupFrame();
  glClearColor(clear.r, clear.g, clear.b, clear.a);
  glClear(GL_COLOR_BUFFER_BIT);
}

int GlContext::maxBufferSize() const { return impl_->max_size; }

void GlContext::saveBackground() {
  Impl& s = *impl_;
  s.makeCurrent();
  if (!s.background.fbo || s.background_width != s.draw_width || s.background_height != s.draw_height) {
    deleteFramebuffer(s.background);
    s.background = makeFramebuffer(s.draw_width, s.draw_height, s.mode == Antialiasing::Multisample ? s.samples : 1);
    s.background_width = s.draw_width;
    s.background_height = s.draw_height;
  }
  blit(s.draw, s.background, s.draw_width, s.draw_height);
  s.has_background = true;
  glBindFramebuffer(GL_FRAMEBUFFER, s.draw.fbo);
}

void GlContext::beginBackground(int width, int height, const Color& clear) {
  Impl& s = *impl_;
  if (s.mode == Antialiasing::Multisample) {
    throw std::logic_error("a background of its own size needs single-sample buffers (not Multisample)");
  }
  if (width <= 0 || height <= 0 || width * s.scale > s.max_size || height * s.scale > s.max_size) {
    throw std::invalid_argument("background of " + std::to_string(width) + "x" + std::to_string(height) +
                                " px exceeds the GL buffer limit");
  }
  s.makeCurrent();
  deleteFramebuffer(s.background);
  s.background_width = width * s.scale;
  s.background_height = height * s.scale;
  s.background = makeFramebuffer(s.background_width, s.background_height, 1);
  s.has_background = true;
  s.setupBuffer(s.background, s.background_width, s.background_height);
  glClearColor(clear.r, clear.g, clear.b, clear.a);
  glClear(GL_COLOR_BUFFER_BIT);
}

void GlContext::beginFrameFromBackground(int x, int y, const Color& clear) {
  Impl& s = *impl_;
  if (!s.has_background) throw std::logic_error("beginFrameFromBackground before a background was made");
  s.makeCurrent();
  const int bw = s.background_width, bh = s.background_height, dw = s.draw_width, dh = s.draw_height;
  // The part of the frame the background covers, in frame pixels (y down).
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(dw, x + bw), y1 = std::min(dh, y + bh);
  const bool covers = x0 == 0 && y0 == 0 && x1 == dw && y1 == dh;
  const bool overlaps = x1 > x0 && y1 > y0;
  if (!covers) {
    // A full clear: llvmpipe's scissored clears measured slower than this.
    glBindFramebuffer(GL_FRAMEBUFFER, s.draw.fbo);
    glClearColor(clear.r, clear.g, clear.b, clear.a);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  if (overlaps) {
    // GL rows count from the bottom of each buffer.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, s.background.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.draw.fbo);
    glBlitFramebuffer(x0 - x, bh - (y1 - y), x1 - x, bh - (y0 - y), x0, dh - y1, x1, dh - y0, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  }
  s.setupFrame();
}

void GlContext::readBack(Image& out) {
  Impl& s = *impl_;
  s.makeCurrent();
  out.width = s.width;
  out.height = s.height;
  out.rgba.resize(static_cast<std::size_t>(s.width) * s.height * 4);

  if (s.mode == Antialiasing::Multisample) {
    blit(s.draw, s.resolve, s.width, s.height);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, s.resolve.fbo);
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, s.draw.fbo);
  }
  // GL rows run bottom to top: flip while copying.
  if (s.scale == 1) {
    s.readback.resize(static_cast<std::size_t>(s.width) * s.height * 4);
    glReadPixels(0, 0, s.width, s.height, GL_RGBA, GL_UNSIGNED_BYTE, s.readback.data());
    const std::size_t row = static_cast<std::size_t>(s.width) * 4;
    for (int y = 0; y < s.height; ++y) {
      std::memcpy(out.pixel(0, y), &s.readback[(s.height - 1 - y) * row], row);
    }
  } else {
    // Supersampled: read in bands small enough to stay in cache while they
    // are box-filtered (measured 25 % faster than one read of the whole buffer).
    const int band = Impl::kBandRows * s.scale;
    s.readback.resize(static_cast<std::size_t>(s.draw_width) * band * 4);
    for (int y0 = 0; y0 < s.draw_height; y0 += band) {
      const int rows = std::min(band, s.draw_height - y0);
      glReadPixels(0, y0, s.draw_width, rows, GL_RGBA, GL_UNSIGNED_BYTE, s.readback.data());
      boxDownsampleFlip(s.readback.data(), s.draw_width, rows, s.scale, out, (s.draw_height - y0 - rows) / s.scale);
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, s.draw.fbo);
}

}  // namespace lookout::render
