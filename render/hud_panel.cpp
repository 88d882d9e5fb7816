// The HUD panel above the map (see hud_panel.hpp).

#include "lookout/render/hud_panel.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lookout/render/canvas.hpp"

namespace lookout::render {

namespace {

constexpr int kRows = 3;  // lines per column

int even(double v) { return 2 * static_cast<int>(std::ceil(0.5 * v)); }

}  // namespace

FrameLayout frameLayout(const scenarios::EpisodeInfo& info, const WorldBox& scene, const SceneStyle& style) {
  const auto& r = info.render;
  FrameLayout layout;
  layout.width = r.width;
  layout.text_px = std::clamp(static_cast<int>(std::lround(r.width * style.text_size_fraction)), style.min_text_px, 24);
  layout.panel_height = style.overlay ? even(kRows * 1.3 * layout.text_px + 0.9 * layout.text_px) : 0;
  const int room = r.height;
  const double margin = style.fit_margin_px;
  if (r.camera == scenarios::CameraMode::Follow || !(scene.width() > 0.0) || !(scene.height() > 0.0)) {
    layout.map_height = room;
  } else {
    const double scale = std::min((r.width - 2.0 * margin) / scene.width(), (room - 2.0 * margin) / scene.height());
    layout.map_height = std::min(room, std::max(even(scene.height() * scale + 2.0 * margin), 2));
  }
  layout.height = layout.panel_height + layout.map_height;
  return layout;
}

double scaleBarMeters(double pixels_per_meter, double max_px) {
  const double most = max_px / pixels_per_meter;
  double best = 0.0;
  for (double power = std::pow(10.0, std::floor(std::log10(most)) - 1.0); power <= most; power *= 10.0) {
    for (double m : {1.0, 2.0, 5.0}) {
      if (m * power <= most * (1.0 + 1e-9)) best = std::max(best, m * power);
    }
  }
  return best;
}

HudPanel::HudPanel(const FrameLayout& layout, const SceneStyle& style) : layout_(layout), style_(style) {
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, std::max(1, layout.width), std::max(1, layout.panel_height));
  canvas_ = std::make_unique<Canvas>(surface_, style.font_path);
}

HudPanel::~HudPanel() {
  canvas_.reset();
  cairo_surface_destroy(surface_);
}

void HudPanel::draw(Image& frame, const HudState& state) {
  if (layout_.panel_height <= 0) return;
  Canvas& c = *canvas_;
  const double fp = layout_.text_px, w = layout_.width;
  c.fill(style_.panel);
  c.line({0.0, layout_.panel_height - 0.5}, {w, layout_.panel_height - 0.5}, 1.0, style_.text.withAlpha(0.5f));

  // The scale bar at the right, its label above it.
  const double bar_m = scaleBarMeters(state.pixels_per_meter, 0.18 * w);
  const double bar_px = bar_m * state.pixels_per_meter;
  const double right = w - fp, base = layout_.panel_height - 0.7 * fp;
  c.line({right - bar_px, base}, {right, base}, 3.0, style_.text);
  c.line({right - bar_px, base - 0.4 * fp}, {right - bar_px, base + 0.2 * fp}, 1.5, style_.text);
  c.line({right, base - 0.4 * fp}, {right, base + 0.2 * fp}, 1.5, style_.text);
  char label[32];
  std::snprintf(label, sizeof label, bar_m >= 1.0 ? "%.0f m" : "%.1f m", bar_m);
  c.text(right - 0.5 * bar_px, base - 0.6 * fp, label, fp, style_.text, TextAlign::Center);

  // Two columns of lines, left of the scale bar; the collision note in red.
  std::vector<std::pair<std::string, Color>> items;
  for (const auto& line : state.lines) items.push_back({line, style_.text});
  if (!state.collision.empty()) items.push_back({state.collision, style_.collision});
  const double column = 0.5 * (w - 0.2 * w - 2.0 * fp);
  c.clip({{0.0, 0.0}, {right - std::max(bar_px, c.measure(label, fp).width) - fp, double(layout_.panel_height)}});
  for (std::size_t i = 0; i < items.size() && i < 2 * kRows; ++i) {
    const double x = 0.6 * fp + (i < kRows ? 0.0 : column), row = static_cast<double>(i % kRows);
    c.text(x, 0.45 * fp + fp + row * 1.3 * fp - 0.15 * fp, items[i].first, fp, items[i].second);
  }
  c.unclip();

  // Into the frame's top rows (Cairo's premultiplied ARGB words to RGBA).
  cairo_surface_flush(surface_);
  const unsigned char* data = cairo_image_surface_get_data(surface_);
  const int stride = cairo_image_surface_get_stride(surface_);
  for (int y = 0; y < layout_.panel_height && y < frame.height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
    for (int x = 0; x < layout_.width && x < frame.width; ++x) {
      const std::uint32_t p = row[x];  // the panel is opaque: no unpremultiplying needed
      std::uint8_t* out = frame.pixel(x, y);
      out[0] = (p >> 16) & 0xff;
      out[1] = (p >> 8) & 0xff;
      out[2] = p & 0xff;
      out[3] = 255;
    }
  }
}

}  // namespace lookout::render
