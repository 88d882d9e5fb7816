// The `simulation:` and `render:` blocks: the clock, the seed, when an
// episode ends, and how it is drawn.

#include "scenarios/scenario_fields.hpp"

namespace lookout::scenarios {

void readSimulation(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  FieldReader f(node, file, "simulation");
  SimulationSpec& sim = scenario.simulation;
  f.number("time_step", sim.time_step, 1e-4, 0.1);
  f.number("control_rate", sim.control_rate, 0.5, 100.0);
  f.number("time_limit", sim.time_limit, 0.1, 86400.0);
  f.seed("seed", sim.seed);
  std::string rule = collisionRuleName(sim.end_on_collision);
  f.choice("end_on_collision", rule, {"never", "human", "static", "any"});
  sim.end_on_collision = rule == "human"    ? CollisionRule::Human
                         : rule == "static" ? CollisionRule::Static
                         : rule == "any"    ? CollisionRule::Any
                                            : CollisionRule::Never;
  f.finish();
  if (sim.control_rate * sim.time_step > 1.0) {
    f.fail("control_rate", "the control period must be at least one physics time step");
  }
}

const char* cameraModeName(CameraMode mode) {
  switch (mode) {
    case CameraMode::Fit: return "fit";
    case CameraMode::Follow: return "follow";
  }
  return "fit";
}

void readRender(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  FieldReader f(node, file, "render");
  RenderSettings& render = scenario.render;
  f.integer("width", render.width, 16, 8192);
  f.integer("height", render.height, 16, 8192);
  f.number("fps", render.fps, 0.5, 240.0);
  std::string camera = cameraModeName(render.camera);
  f.choice("camera", camera, {cameraModeName(CameraMode::Fit), cameraModeName(CameraMode::Follow)});
  render.camera = camera == cameraModeName(CameraMode::Follow) ? CameraMode::Follow : CameraMode::Fit;
  f.positive("follow_extent", render.follow_extent);
  f.integer("samples", render.samples, 1, 8);
  f.finish();
  if (render.width % 2 != 0 || render.height % 2 != 0) {
    f.fail(render.width % 2 != 0 ? "width" : "height", "must be even (H.264 in yuv420p needs even sizes)");
  }
}

}  // namespace lookout::scenarios
