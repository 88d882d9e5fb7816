// ROS map loading: hand-made PGMs and PNGs whose cells are worked out below,
// the origin and resolution mapping, the row flip, each class of bad input,
// and the repository's floor plans (tests/fixtures/maps, drawn by its
// draw_maps.py) cell for cell where their drawing says.

#include "lookout/sim/ros_map.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "lookout/sim/gray_image.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::sim {
namespace {

namespace fs = std::filesystem;

constexpr Cell F = Cell::Free;
constexpr Cell O = Cell::Occupied;
constexpr Cell U = Cell::Unknown;

class RosMapTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / (std::string("lookout_ros_map_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& contents) const {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << contents;
    return path.string();
  }

  // The 4x3 test image, top row first, as binary PGM (P5).
  std::string writeTestPgm(const std::string& name) const {
    const std::vector<unsigned char> pixels = {0,   254, 205, 128,   // top row    -> cy = 2
                                               255, 50,  200, 166,   // middle row -> cy = 1
                                               89,  90,  206, 255};  // bottom row -> cy = 0
    return write(name, "P5\n# made by hand\n4 3\n255\n" + std::string(pixels.begin(), pixels.end()));
  }

  std::string writeYaml(const std::string& image, const std::string& extra = "") const {
    return write("map.yaml", "image: " + image +
                                 "\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\n"
                                 "occupied_thresh: 0.65\nfree_thresh: 0.196\n" + extra);
  }

  static std::vector<Cell> cellsTopFirst(const OccupancyGrid& grid) {
    std::vector<Cell> out;
    for (int cy = grid.height() - 1; cy >= 0; --cy)
      for (int cx = 0; cx < grid.width(); ++cx) out.push_back(grid.at(cx, cy));
    return out;
  }

  // Loads yaml and returns the InputError it must throw.
  static InputError errorOf(const std::string& yaml) {
    try {
      loadRosMap(yaml);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no InputError for " << yaml;
    return InputError("", 0, "", "");
  }

  fs::path dir_;
};

// p = (255 - v) / 255; occupied when p > 0.65, free when p < 0.196:
//   0 -> 1.000 O     254 -> 0.004 F    205 -> 0.196078 U (just above 0.196)
//   128 -> 0.498 U   255 -> 0 F         50 -> 0.804 O     200 -> 0.216 U
//   166 -> 0.349 U    89 -> 0.65098 O (just above 0.65)   90 -> 0.647 U
//   206 -> 0.19216 F (just below 0.196)
TEST_F(RosMapTest, TrinaryThresholdsAndRowFlip) {
  writeTestPgm("map.pgm");
  const OccupancyGrid grid = loadRosMap(writeYaml("map.pgm", "negate: 0\n"));
  ASSERT_EQ(grid.width(), 4);
  ASSERT_EQ(grid.height(), 3);
  EXPECT_EQ(cellsTopFirst(grid), (std::vector<Cell>{O, F, U, U,  //
                                                    F, O, U, U,  //
                                                    O, U, F, F}));
  // Image row 0 is the top of the map: the bottom-left cell is pixel 89.
  EXPECT_EQ(grid.at(0, 0), O);
  EXPECT_EQ(grid.at(0, 2), O);  // pixel 0, top-left
  EXPECT_EQ(grid.at(3, 0), F);  // pixel 255, bottom-right
}

// negate: p = v / 255:
//   0 -> 0 F   254 -> 0.996 O   205 -> 0.804 O   128 -> 0.502 U
//   255 -> 1 O  50 -> 0.196078 U  200 -> 0.784 O  166 -> 0.651 O
//   89 -> 0.349 U  90 -> 0.353 U  206 -> 0.808 O  255 -> 1 O
TEST_F(RosMapTest, NegateInvertsTheScale) {
  writeTestPgm("map.pgm");
  const OccupancyGrid grid = loadRosMap(writeYaml("map.pgm", "negate: 1\n"));
  EXPECT_EQ(cellsTopFirst(grid), (std::vector<Cell>{F, O, O, U,  //
                                                    O, U, O, O,  //
                                                    U, U, O, O}));
}

// origin (-1, 2), resolution 0.5: cell (cx, cy) spans x in [-1 + 0.5 cx, ...).
//   centre of (0, 0) = (-0.75, 2.25); centre of (3, 2) = (-1 + 1.75, 2 + 1.25).
//   (0.1, 2.9): cx = floor(1.1 / 0.5) = 2, cy = floor(0.9 / 0.5) = 1.
//   (-1.01, 2.0): cx = floor(-0.02) = -1 (outside), cy = 0.
TEST_F(RosMapTest, OriginAndResolutionMapping) {
  writeTestPgm("map.pgm");
  const OccupancyGrid grid = loadRosMap(writeYaml("map.pgm"));
  EXPECT_DOUBLE_EQ(grid.resolution(), 0.5);
  EXPECT_EQ(grid.origin(), Vec2(-1.0, 2.0));
  EXPECT_TRUE(grid.cellCenter(0, 0).isApprox(Vec2(-0.75, 2.25)));
  EXPECT_TRUE(grid.cellCenter(3, 2).isApprox(Vec2(0.75, 3.25)));
  EXPECT_EQ(grid.cellOf(Vec2(0.1, 2.9)), CellIndex(2, 1));
  EXPECT_EQ(grid.cellOf(Vec2(-1.01, 2.0)), CellIndex(-1, 0));
  EXPECT_FALSE(grid.contains(Vec2(-1.01, 2.0)));
  EXPECT_TRUE(grid.blockedAt(Vec2(-1.01, 2.0)));   // outside counts as blocked
  EXPECT_TRUE(grid.blockedAt(Vec2(-0.75, 2.25)));  // cell (0, 0), occupied
  EXPECT_FALSE(grid.blockedAt(Vec2(0.25, 2.25)));  // cell (2, 0), free
  EXPECT_DOUBLE_EQ(grid.widthMeters(), 2.0);
  EXPECT_DOUBLE_EQ(grid.heightMeters(), 1.5);
}

// ASCII PGM with maxval 15: samples scale by 255 / 15 = 17:
//   0 -> 0 O   15 -> 255 F   12 -> 204 (p = 0.2) U   3 -> 51 (p = 0.8) O
TEST_F(RosMapTest, AsciiPgmWithSmallMaxval) {
  const std::string path = write("map.pgm", "P2\n# comment\n2 2\n15\n0 15\n12\n3\n");
  const OccupancyGrid grid = gridFromImage(path, RosMapInfo{});
  EXPECT_EQ(cellsTopFirst(grid), (std::vector<Cell>{O, F, U, O}));
}

TEST_F(RosMapTest, YamlResolvesImageAgainstItsFolder) {
  fs::create_directories(dir_ / "maps");
  writeTestPgm("maps/floor.pgm");
  const std::string yaml =
      write("maps/floor.yaml", "image: floor.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  // Defaults: negate 0, thresholds 0.65 and 0.196, as in the first test.
  const OccupancyGrid grid = loadRosMap(yaml);
  EXPECT_EQ(grid.at(0, 0), O);
  EXPECT_EQ(grid.at(2, 0), F);
  EXPECT_DOUBLE_EQ(grid.resolution(), 0.1);
}

// Each PNG is 2x2, made by data/make_pngs.py; cells listed top row first.
// Colour is the plain average of the colour channels, alpha ignored:
//   rgb8:  (255,0,0) -> 85 (p 0.667) O; (0,255,255) -> 170 (p 0.333) U;
//          white F; (10,20,30) -> 20 O.            rgba8: the same, any alpha.
//   gray_alpha8: 0 O, 255 F, 205 U, 254 F.
//   gray16: 0 O, 65535 F, 205 * 257 -> 205 U, 128 * 257 -> 128 U.
//   gray1: bits 1 0 / 0 1 -> 255 0 / 0 255 -> F O / O F.
//   palette8: black, white / grey 205, white -> O F / U F.
TEST_F(RosMapTest, PngColourTypesAndBitDepths) {
  const std::string data = std::string(LOOKOUT_SOURCE_DIR) + "/tests/sim/data/";
  const RosMapInfo info;
  EXPECT_EQ(cellsTopFirst(gridFromImage(data + "rgb8.png", info)), (std::vector<Cell>{O, U, F, O}));
  EXPECT_EQ(cellsTopFirst(gridFromImage(data + "rgba8.png", info)), (std::vector<Cell>{O, U, F, O}));
  EXPECT_EQ(cellsTopFirst(gridFromImage(data + "gray_alpha8.png", info)), (std::vector<Cell>{O, F, U, F}));
  EXPECT_EQ(cellsTopFirst(gridFromImage(data + "gray16.png", info)), (std::vector<Cell>{O, F, U, U}));
  EXPECT_EQ(cellsTopFirst(gridFromImage(data + "gray1.png", info)), (std::vector<Cell>{F, O, O, F}));
  EXPECT_EQ(cellsTopFirst(gridFromImage(data + "palette8.png", info)), (std::vector<Cell>{O, F, U, F}));
}

// A PNG written by writeGrayPng reads back the same pixels.
TEST_F(RosMapTest, GrayPngRoundTrip) {
  GrayImage image;
  image.width = 3;
  image.height = 2;
  image.pixels = {0, 100, 205, 254, 255, 7};
  const std::string path = (dir_ / "round.png").string();
  writeGrayPng(path, image);
  const GrayImage back = readGrayImage(path);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.pixels, image.pixels);
}

TEST_F(RosMapTest, ErrorMessageNamesFileLineAndKey) {
  EXPECT_STREQ(InputError("a.yaml", 3, "image", "not found").what(), "a.yaml:3: image: not found");
  EXPECT_STREQ(InputError("a.yaml", 0, "image", "not found").what(), "a.yaml: image: not found");
  EXPECT_STREQ(InputError("a.yaml", 7, "", "syntax").what(), "a.yaml:7: syntax");
}

TEST_F(RosMapTest, UnknownKeyIsAnError) {
  writeTestPgm("map.pgm");
  // writeYaml's lines: 1 image, 2 resolution, 3 origin, 4 occupied, 5 free, 6 extra.
  const InputError e = errorOf(writeYaml("map.pgm", "occupied_tresh: 0.6\n"));
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.key(), "occupied_tresh");
  EXPECT_NE(std::string(e.what()).find("map.yaml:6: occupied_tresh: unknown key"), std::string::npos);
}

TEST_F(RosMapTest, WrongTypeIsAnError) {
  writeTestPgm("map.pgm");
  const InputError e = errorOf(write("map.yaml", "image: map.pgm\nresolution: fine\norigin: [0, 0, 0]\n"));
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "resolution");
  const InputError origin = errorOf(write("map.yaml", "image: map.pgm\nresolution: 1\norigin: 3\n"));
  EXPECT_EQ(origin.line(), 3);
  EXPECT_EQ(origin.key(), "origin");
  const InputError negate = errorOf(writeYaml("map.pgm", "negate: maybe\n"));
  EXPECT_EQ(negate.line(), 6);
  EXPECT_EQ(negate.key(), "negate");
}

TEST_F(RosMapTest, MissingImageFileIsAnError) {
  const InputError e = errorOf(writeYaml("nothere.pgm"));
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.key(), "image");
  EXPECT_NE(e.rule().find("nothere.pgm"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("map.yaml:1: image:"), std::string::npos);
}

TEST_F(RosMapTest, UnreadableImageIsAnError) {
  write("map.pgm", "P5\n4 3\n255\n\x01\x02");  // 2 of 12 pixels
  const InputError e = errorOf(writeYaml("map.pgm"));
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.key(), "image");
  write("text.png", "hello");
  EXPECT_EQ(errorOf(writeYaml("text.png")).key(), "image");
}

TEST_F(RosMapTest, BadThresholdsAreErrors) {
  writeTestPgm("map.pgm");
  // free_thresh (line 5) must be below occupied_thresh.
  const InputError order = errorOf(
      write("map.yaml", "image: map.pgm\nresolution: 0.5\norigin: [0, 0, 0]\noccupied_thresh: 0.5\nfree_thresh: 0.6\n"));
  EXPECT_EQ(order.line(), 5);
  EXPECT_EQ(order.key(), "free_thresh");
  const InputError range = errorOf(
      write("map.yaml", "image: map.pgm\nresolution: 0.5\norigin: [0, 0, 0]\noccupied_thresh: 1.5\n"));
  EXPECT_EQ(range.line(), 4);
  EXPECT_EQ(range.key(), "occupied_thresh");
}

TEST_F(RosMapTest, OtherBadValuesAreErrors) {
  writeTestPgm("map.pgm");
  const InputError zero = errorOf(write("map.yaml", "image: map.pgm\nresolution: 0\norigin: [0, 0, 0]\n"));
  EXPECT_EQ(zero.line(), 2);
  EXPECT_EQ(zero.key(), "resolution");
  const InputError yaw = errorOf(write("map.yaml", "image: map.pgm\nresolution: 1\norigin: [0, 0, 0.5]\n"));
  EXPECT_EQ(yaw.line(), 3);
  EXPECT_EQ(yaw.key(), "origin");
  EXPECT_NE(yaw.rule().find("not supported"), std::string::npos);
  const InputError raw = errorOf(writeYaml("map.pgm", "mode: raw\n"));
  EXPECT_EQ(raw.line(), 6);
  EXPECT_EQ(raw.key(), "mode");
  // A missing key is reported at the mapping's first line.
  const InputError missing = errorOf(write("map.yaml", "image: map.pgm\norigin: [0, 0, 0]\n"));
  EXPECT_EQ(missing.line(), 1);
  EXPECT_EQ(missing.key(), "resolution");
  // The YAML itself absent: no line.
  const InputError absent = errorOf((dir_ / "absent.yaml").string());
  EXPECT_EQ(absent.line(), 0);
  // A syntax error: the unclosed list starts on line 3.
  const InputError syntax = errorOf(write("map.yaml", "image: map.pgm\nresolution: 1\norigin: [0, 0\n"));
  EXPECT_GE(syntax.line(), 3);
}

// What a floor plan of tests/fixtures/maps must load as: its size, frame, the
// cell counts where they are worked out, and cells at named points.
struct DrawnMap {
  const char* name;
  int width, height;  // cells
  double resolution;
  Vec2 origin;
  int occupied, free, unknown;  // -1: not counted by hand
  std::vector<std::pair<Vec2, Cell>> points;
};

TEST_F(RosMapTest, RepositoryFloorPlansLoadAsDrawn) {
  const std::vector<DrawnMap> maps = {
      // 8 x 5 m at 0.05 m: 160 x 100. Occupied: the outer walls, two cells
      // thick, 2 * 2 * 160 + 2 * 2 * (100 - 4) = 1024, and the dividing wall,
      // two columns of (2.0 - 0.1) / 0.05 + (4.9 - 3.0) / 0.05 = 76 cells, 152:
      // 1176 in all; the other 16000 - 1176 = 14824 free.
      {"two_rooms", 160, 100, 0.05, Vec2(0.0, 0.0), 1176, 14824, 0,
       {{Vec2(2.0, 2.5), F},      // the west room
        {Vec2(4.05, 1.0), O},     // the dividing wall x in [4.0, 4.1]
        {Vec2(4.05, 2.5), F},     // its door, y in [2.0, 3.0]
        {Vec2(4.05, 3.05), O},    // the upper jamb
        {Vec2(0.05, 0.05), O},    // the outer wall's corner
        {Vec2(7.95, 4.95), O}}},
      // 13 x 8 m at 0.05 m: 260 x 160, origin (-6.5, -4.0). Unknown: all but
      // the building's 12 x 7 m, 41600 - 240 * 140 = 8000 (205 reads
      // p = 0.196078, just above free_thresh).
      {"offices", 260, 160, 0.05, Vec2(-6.5, -4.0), -1, -1, 8000,
       {{Vec2(-6.25, 0.0), U},    // the band outside the building
        {Vec2(6.25, 3.75), U},
        {Vec2(-5.95, 0.0), O},    // the west outer wall x in [-6.0, -5.9]
        {Vec2(0.0, 0.0), F},      // the corridor, at the world origin
        {Vec2(-1.2, 0.0), O},     // the pillar [-1.4, -1.0] x [-0.2, 0.2]
        {Vec2(-1.0, 1.025), O},   // the one-cell north corridor wall y in [1.0, 1.05]
        {Vec2(0.0, 1.025), F},    // its door x in [-0.5, 0.5]
        {Vec2(0.0, -1.025), F},   // the south door x in [-0.45, 0.45]
        {Vec2(-0.6, -1.025), O},  // just past it
        {Vec2(-2.025, 2.0), O},   // the one-cell office wall x in [-2.05, -2.0]
        {Vec2(5.6, -3.0), O}}},   // the cabinet [5.3, 5.9] x [-3.4, -2.4]
      // 8 x 8 m at 0.04 m: 200 x 200, negate 1, thresholds 0.5 / 0.25. The
      // walls' rectangles: 180 x 50 + 50 x 180 - 50 x 50 (shared) = 15500
      // cells, the rest, 24500, unknown. Free: the legs, 170 x 40 + 40 x 170
      // - 40 x 40 = 12000, less the 10 x 10 post: 11900. Occupied:
      // 15500 - 12000 walls + 100 post = 3600.
      {"l_corridor", 200, 200, 0.04, Vec2(0.0, 0.0), 3600, 11900, 24500,
       {{Vec2(3.0, 1.4), F},      // floor 50: free through negate and free_thresh 0.25
        {Vec2(3.0, 0.5), O},      // the south wall y in [0.4, 0.6]
        {Vec2(6.8, 1.2), O},      // the post 150: occupied through occupied_thresh 0.5
        {Vec2(6.6, 5.0), F},      // the leg along y
        {Vec2(3.0, 5.0), U},      // outside the L
        {Vec2(0.2, 0.2), U}}},
      // 7.5 x 5 m at 0.025 m: 300 x 200.
      {"pillar_hall", 300, 200, 0.025, Vec2(0.0, 0.0), -1, -1, 0,
       {{Vec2(2.5, 2.5), F},
        {Vec2(1.75, 3.5), O},     // a square pillar's centre
        {Vec2(3.75, 1.5), O},     // a round pillar's centre
        // cell (159, 60), centre (3.9875, 1.5125): 0.2378 m from (3.75, 1.5), in the disc
        {Vec2(3.99, 1.5), O},
        // cell (158, 68), centre (3.9625, 1.7125): 0.3005 m away, outside it
        {Vec2(3.95, 1.7), F},
        {Vec2(6.4125, 4.8875), O},  // the screen's first cell (256, 195)
        {Vec2(7.3875, 3.9125), O},  // and its last, (295, 156)
        {Vec2(6.4375, 4.8875), F},  // (257, 195): the closed-off triangle
        {Vec2(6.3875, 4.8625), F}}},  // (255, 194): the hall's side
  };
  for (const DrawnMap& m : maps) {
    SCOPED_TRACE(m.name);
    const OccupancyGrid grid = loadRosMap(std::string(LOOKOUT_TEST_MAPS_DIR) + "/" + m.name + ".yaml");
    EXPECT_EQ(grid.width(), m.width);
    EXPECT_EQ(grid.height(), m.height);
    EXPECT_DOUBLE_EQ(grid.resolution(), m.resolution);
    EXPECT_TRUE(grid.origin().isApprox(m.origin));
    int occupied = 0, free = 0, unknown = 0;
    for (Cell c : grid.cells()) {
      occupied += c == Cell::Occupied;
      free += c == Cell::Free;
      unknown += c == Cell::Unknown;
    }
    EXPECT_GT(occupied, 0);
    EXPECT_GT(free, 0);
    if (m.occupied >= 0) {
      EXPECT_EQ(occupied, m.occupied);
    }
    if (m.free >= 0) {
      EXPECT_EQ(free, m.free);
    }
    EXPECT_EQ(unknown, m.unknown);
    for (const auto& [p, cell] : m.points) {
      const CellIndex c = grid.cellOf(p);
      ASSERT_TRUE(grid.inBounds(c.x(), c.y())) << p.transpose();
      EXPECT_EQ(grid.at(c.x(), c.y()), cell) << "at (" << p.x() << ", " << p.y() << ")";
    }
  }
}

// The origin offset: offices' image starts at (-6.5, -4.0), so the world
// origin is 6.5 / 0.05 = 130 cells right and 4.0 / 0.05 = 80 up, and the
// image's bottom-left cell is the band of unknown.
TEST_F(RosMapTest, OriginOffsetOfTheOfficesPlan) {
  const OccupancyGrid grid = loadRosMap(std::string(LOOKOUT_TEST_MAPS_DIR) + "/offices.yaml");
  EXPECT_EQ(grid.cellOf(Vec2(0.01, 0.01)), CellIndex(130, 80));
  EXPECT_EQ(grid.cellOf(Vec2(-6.49, -3.99)), CellIndex(0, 0));
  EXPECT_EQ(grid.at(0, 0), U);
  EXPECT_TRUE(grid.cellCenter(130, 80).isApprox(Vec2(0.025, 0.025)));
  EXPECT_FALSE(grid.contains(Vec2(-6.51, 0.0)));
  EXPECT_TRUE(grid.contains(Vec2(6.49, 3.99)));
  EXPECT_FALSE(grid.contains(Vec2(6.51, 0.0)));
}

}  // namespace
}  // namespace lookout::sim
