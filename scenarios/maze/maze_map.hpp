#pragma once
// A maze drawn as a ROS map: free (254) inside the cells, occupied (0) on
// the closed walls (a band wall_thickness wide centred on each wall segment)
// and outside the maze, with a margin of one wall thickness around it.

#include <string>

#include "lookout/scenarios/maze/maze.hpp"
#include "lookout/sim/gray_image.hpp"

namespace lookout::scenarios {

struct MazeImage {
  sim::GrayImage image;              // row 0 at the top, as in the PGM
  sim::Vec2 origin = sim::Vec2::Zero();  // world position of the bottom-left pixel's corner
};

MazeImage drawMaze(const Maze& maze);

// The map's YAML text, naming `image_name` (a path relative to the YAML).
std::string mazeYaml(const Maze& maze, const MazeImage& drawn, const std::string& image_name);
// The image as binary PGM (P5, maxval 255).
std::string pgmBytes(const sim::GrayImage& image);

// Writes PATH.yaml's image (same stem, .pgm) and then the YAML, each whole or
// not at all, making the folder if need be; yaml_path must end in .yaml. Throws sim::InputError (the path,
// --out) when it does not or a file cannot be written (the image is then
// removed).
void writeMazeMap(const Maze& maze, const std::string& yaml_path);

}  // namespace lookout::scenarios
