#include "lookout/scenarios/maze/maze_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "lookout/sim/input_error.hpp"
#include "lookout/sim/text_file.hpp"

namespace lookout::scenarios {

namespace {

constexpr std::uint8_t kFree = 254;
constexpr std::uint8_t kOccupied = 0;

// Pixel columns [x0, x1] and rows [r0, r1] (rows counted from the top)
// whose centres may lie in the box [lo, hi].
struct PixelBox {
  int x0, x1, r0, r1;
};

PixelBox pixelsOf(const MazeImage& m, double res, sim::Vec2 lo, sim::Vec2 hi) {
  const int h = m.image.height;
  const auto col = [&](double x) { return static_cast<int>(std::floor((x - m.origin.x()) / res)); };
  const auto rowOf = [&](double y) { return h - 1 - static_cast<int>(std::floor((y - m.origin.y()) / res)); };
  PixelBox b{std::max(0, col(lo.x())), std::min(m.image.width - 1, col(hi.x())), std::max(0, rowOf(hi.y())),
             std::min(h - 1, rowOf(lo.y()))};
  return b;
}

sim::Vec2 pixelCentre(const MazeImage& m, double res, int x, int row) {
  return m.origin + sim::Vec2((x + 0.5) * res, (m.image.height - 1 - row + 0.5) * res);
}

std::string number(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

}  // namespace

MazeImage drawMaze(const Maze& maze) {
  const double res = maze.config.resolution;
  sim::Vec2 lo = maze.cells.front().shape.points.front(), hi = lo;
  for (const MazeCell& c : maze.cells) {
    for (const sim::Vec2& p : c.shape.points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  const double margin = maze.config.wall_thickness + 2.0 * res;
  MazeImage m;
  m.origin = lo - sim::Vec2(margin, margin);
  m.image.width = static_cast<int>(std::ceil((hi.x() - lo.x() + 2.0 * margin) / res));
  m.image.height = static_cast<int>(std::ceil((hi.y() - lo.y() + 2.0 * margin) / res));
  m.image.pixels.assign(static_cast<std::size_t>(m.image.width) * m.image.height, kOccupied);
  auto& px = m.image.pixels;
  // The cells' insides free.
  for (const MazeCell& c : maze.cells) {
    sim::Vec2 clo = c.shape.points.front(), chi = clo;
    for (const sim::Vec2& p : c.shape.points) {
      clo = clo.cwiseMin(p);
      chi = chi.cwiseMax(p);
    }
    const PixelBox b = pixelsOf(m, res, clo, chi);
    for (int row = b.r0; row <= b.r1; ++row) {
      for (int x = b.x0; x <= b.x1; ++x) {
        if (sim::pointInPolygon(pixelCentre(m, res, x, row), c.shape)) px[row * m.image.width + x] = kFree;
      }
    }
  }
  // The closed walls over them.
  const double half = maze.config.wall_thickness / 2.0;
  for (const MazeWall& w : maze.walls) {
    if (w.open) continue;
    for (const sim::Segment& s : w.segments) {
      const sim::Vec2 pad(half, half);
      const PixelBox b = pixelsOf(m, res, s.a.cwiseMin(s.b) - pad, s.a.cwiseMax(s.b) + pad);
      for (int row = b.r0; row <= b.r1; ++row) {
        for (int x = b.x0; x <= b.x1; ++x) {
          if (sim::distanceToSegment(pixelCentre(m, res, x, row), s) <= half) px[row * m.image.width + x] = kOccupied;
        }
      }
    }
  }
  return m;
}

std::string mazeYaml(const Maze& maze, const MazeImage& drawn, const std::string& image_name) {
  const MazeConfig& c = maze.config;
  std::ostringstream out;
  out << "# lookout maze --style " << mazeStyleNames().name(c.style);
  if (c.style == MazeStyle::Rectangular) {
    out << " --width " << c.width << " --height " << c.height;
  } else {
    out << " --size " << c.size;
  }
  out << " --cell " << number(c.cell_size) << " --wall " << number(c.wall_thickness) << " --resolution "
      << number(c.resolution) << " --seed " << c.seed << "\n";
  out << "image: " << image_name << "\n";
  out << "resolution: " << number(c.resolution) << "\n";
  out << "origin: [" << number(drawn.origin.x()) << ", " << number(drawn.origin.y()) << ", 0.0]\n";
  out << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  return out.str();
}

std::string pgmBytes(const sim::GrayImage& image) {
  std::string bytes = "P5\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n255\n";
  bytes.append(image.pixels.begin(), image.pixels.end());
  return bytes;
}

void writeMazeMap(const Maze& maze, const std::string& yaml_path) {
  const std::filesystem::path path(yaml_path);
  if (path.extension() != ".yaml") throw sim::InputError(yaml_path, 0, "--out", "must name a .yaml file");
  std::filesystem::path image = path;
  image.replace_extension(".pgm");
  const MazeImage drawn = drawMaze(maze);
  std::error_code made;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), made);
  if (made) throw sim::InputError(yaml_path, 0, "--out", "cannot create the folder: " + made.message());
  try {
    sim::writeTextFile(image.string(), pgmBytes(drawn.image));
  } catch (const std::exception& e) {
    throw sim::InputError(image.string(), 0, "--out", std::string("cannot write the map image: ") + e.what());
  }
  try {
    sim::writeTextFile(yaml_path, mazeYaml(maze, drawn, image.filename().string()));
  } catch (const std::exception& e) {
    std::error_code ignored;
    std::filesystem::remove(image, ignored);
    throw sim::InputError(yaml_path, 0, "--out", std::string("cannot write the map file: ") + e.what());
  }
}

}  // namespace lookout::scenarios
