#pragma once
// The layers of one recorded step, each a function that draws one kind of
// thing through a Painter under a Camera. The scene renderer calls them in
// order, bottom to top; tests and plots can call them on their own.

#include <vector>

#include "lookout/perception/perception_result.hpp"
#include "lookout/planner/local_planner.hpp"
#include "lookout/render/camera.hpp"
#include "lookout/render/primitives.hpp"
#include "lookout/render/scene_style.hpp"
#include "lookout/scenarios/step_record.hpp"

namespace lookout::render {

struct LayerContext {
  const Painter& painter;
  const Camera& camera;
  const SceneStyle& style;

  Vec2 px(const Vec2& world) const { return camera.toPixel(world); }
  double len(double metres) const { return metres * camera.pixelsPerMeter(); }
};

void drawWalls(const LayerContext& c, const std::vector<std::vector<Vec2>>& wall_triangles,
               const std::vector<sim::Polygon>& walls);
void drawPolylineWorld(const LayerContext& c, const std::vector<Vec2>& points, double width_px, const Color& color);
// The map scan's contour, coloured as in the paper's Fig. 1a.
void drawScanContour(const LayerContext& c, const perception::Scan& scan);
void drawCorners(const LayerContext& c, const std::vector<perception::CornerPair>& corners);
void drawPassage(const LayerContext& c, const perception::Passage& passage);
// Poses of the local plan, coloured by their time blue -> red.
void drawPlan(const LayerContext& c, const planner::TimedTrajectory& plan);
void drawHumans(const LayerContext& c, const std::vector<scenarios::HumanRecord>& humans);
void drawInvisibleHumans(const LayerContext& c, const std::vector<perception::InvisibleHuman>& humans);
void drawGoal(const LayerContext& c, const sim::Pose2& goal);
void drawRobot(const LayerContext& c, const sim::Pose2& pose, double radius);
// A collision: a red ring round the robot and a red disc at the contact.
void drawCollision(const LayerContext& c, const Vec2& robot, double radius, const Vec2& contact, bool with_person);

}  // namespace lookout::render
