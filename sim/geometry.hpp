#pragma once
// Plain 2D geometry shared by every layer. Positions are Eigen vectors so that
// planners can do linear algebra on them without conversions.

#include <Eigen/Core>
#include <vector>

namespace lookout::sim {

using Vec2 = Eigen::Vector2d;

// Pose of a body in the world frame: position and heading (radians, CCW from +x).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  Vec2 position() const { return {x, y}; }
};

// Linear and angular velocity of a differential-drive base, in its own frame.
struct Twist {
  double v = 0.0;  // m/s, forward positive
  double w = 0.0;  // rad/s, CCW positive
};

struct Segment {
  Vec2 a = Vec2::Zero();
  Vec2 b = Vec2::Zero();
};

// A simple polygon (convex or not), vertices in order, closed implicitly.
struct Polygon {
  std::vector<Vec2> points;
};

constexpr double kPi = 3.14159265358979323846;

// Angle wrapped into [-pi, pi).
double wrapAngle(double angle);

// Distance from p to the closest point of segment s.
double distanceToSegment(const Vec2& p, const Segment& s);

// Twice the signed area of triangle (a, b, c): positive when c lies left of a->b.
double cross(const Vec2& a, const Vec2& b, const Vec2& c);

// True when p lies inside polygon (even-odd rule; boundary counts as inside
// up to floating-point rounding).
bool pointInPolygon(const Vec2& p, const Polygon& polygon);

// True when segments (p1, p2) and (q1, q2) intersect, touching included.
bool segmentsIntersect(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2);

// Signed area (positive when counter-clockwise).
double signedArea(const Polygon& polygon);

bool isConvex(const Polygon& polygon);

}  // namespace lookout::sim
