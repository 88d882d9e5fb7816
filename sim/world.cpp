// The Box2D world. Body kinds ride in each body's user data (id + 1 for the
// discs, 0 for the one static body), so that the contact listener can count
// events by pair kind without a lookup table keyed by pointers.

#include "lookout/sim/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "lookout/sim/input_error.hpp"
#include "lookout/sim/merge_cells.hpp"
#include "lookout/sim/programmer_error.hpp"

namespace lookout::sim {

namespace {

// Vertices closer than this are merged: Box2D welds points within half its
// linear slop (0.5 cm) and refuses chain links shorter than the slop.
constexpr double kMinVertexGap = 0.01;

b2Vec2 toB2(const Vec2& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }

std::vector<Vec2> cleanVertices(const Polygon& polygon) {
  std::vector<Vec2> pts;
  for (const Vec2& p : polygon.points) {
    LOOKOUT_CHECK(p.allFinite(), "wall coordinates must be finite (the reader refuses others)");
    if (pts.empty() || (p - pts.back()).norm() >= kMinVertexGap) pts.push_back(p);
  }
  while (pts.size() > 1 && (pts.front() - pts.back()).norm() < kMinVertexGap) pts.pop_back();
  return pts;
}

}  // namespace

bool wallHasShape(const Polygon& wall) {
  for (const Vec2& p : wall.points) {
    if (!p.allFinite()) return false;
  }
  return cleanVertices(wall).size() >= 2;
}

struct World::ContactListener : public b2ContactListener {
  explicit ContactListener(const std::vector<BodyKind>& kinds) : kinds_(kinds) {}

  void BeginContact(b2Contact* contact) override {
    const auto key = pairOf(contact);
    if (touching_[key]++ > 0) return;  // already touching through another fixture
    const BodyKind a = kindOf(key.first);
    const BodyKind b = kindOf(key.second);
    auto is = [&](BodyKind x, BodyKind y) { return (a == x && b == y) || (a == y && b == x); };
    if (is(BodyKind::Robot, BodyKind::Human)) ++counts.robot_human;
    else if (is(BodyKind::Robot, BodyKind::Wall)) ++counts.robot_wall;
    else if (is(BodyKind::Human, BodyKind::Wall)) ++counts.human_wall;
    else if (is(BodyKind::Human, BodyKind::Human)) ++counts.human_human;
  }

  void EndContact(b2Contact* contact) override {
    const auto it = touching_.find(pairOf(contact));
    if (it != touching_.end() && --it->second <= 0) touching_.erase(it);
  }

  ContactCounts counts;

 private:
  using Pair = std::pair<std::uintptr_t, std::uintptr_t>;

  static Pair pairOf(b2Contact* contact) {
    const std::uintptr_t a = contact->GetFixtureA()->GetBody()->GetUserData().pointer;
    const std::uintptr_t b = contact->GetFixtureB()->GetBody()->GetUserData().pointer;
    return std::minmax(a, b);
  }
  BodyKind kindOf(std::uintptr_t tag) const { return tag == 0 ? BodyKind::Wall : kinds_[tag - 1]; }

  const std::vector<BodyKind>& kinds_;
  std::map<Pair, int> touching_;  // fixture contacts now touching, per body pair
};

World::World(const WorldConfig& config, const OccupancyGrid& grid, const std::vector<Polygon>& walls)
    : config_(config),
      world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))),
      listener_(std::make_unique<ContactListener>(kinds_)) {
  world_->SetContactListener(listener_.get());

  b2BodyDef static_def;
  static_def.type = b2_staticBody;
  static_def.userData.pointer = 0;
  b2Body* ground = world_->CreateBody(&static_def);

  // Grid cells, merged.
  const double res = grid.resolution();
  for (const CellRect& r : mergeBlockedCells(grid)) {
    const Vec2 lo = grid.origin() + res * Vec2(r.x0, r.y0);
    const Vec2 hi = grid.origin() + res * Vec2(r.x1 + 1, r.y1 + 1);
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(0.5 * (hi.x() - lo.x())), static_cast<float>(0.5 * (hi.y() - lo.y())),
                 toB2(0.5 * (lo + hi)), 0.0f);
    ground->CreateFixture(&box, 0.0f);
    ++static_shapes_;
  }

  // Scenario walls, exact.
  for (std::size_t i = 0; i < walls.size(); ++i) {
    std::vector<Vec2> pts = cleanVertices(walls[i]);
    const Polygon clean{pts};
    LOOKOUT_CHECK(pts.size() >= 2, "wall " + std::to_string(i) + " is smaller than 1 cm (see wallHasShape)");
    if (signedArea(clean) < 0.0) std::reverse(pts.begin(), pts.end());
    std::vector<b2Vec2> verts;
    for (const Vec2& p : pts) verts.push_back(toB2(p));
    // A sliver thinner than Box2D's weld distance becomes a two-sided edge.
    const bool sliver = pts.size() == 2 || std::abs(signedArea(clean)) < kMinVertexGap * kMinVertexGap;
    if (sliver) {
      std::size_t far = 1;
      for (std::size_t k = 2; k < pts.size(); ++k) {
        if ((pts[k] - pts[0]).norm() > (pts[far] - pts[0]).norm()) far = k;
      }
      b2EdgeShape edge;
      edge.SetTwoSided(toB2(pts[0]), toB2(pts[far]));
      ground->CreateFixture(&edge, 0.0f);
    } else if (pts.size() <= b2_maxPolygonVertices && isConvex(clean)) {
      b2PolygonShape shape;
      shape.Set(verts.data(), static_cast<int32>(verts.size()));
      ground->CreateFixture(&shape, 0.0f);
    } else {
      b2ChainShape chain;
      chain.CreateLoop(verts.data(), static_cast<int32>(verts.size()));
      ground->CreateFixture(&chain, 0.0f);
    }
    ++static_shapes_;
  }
}

World::~World() {
  world_->SetContactListener(nullptr);
  world_.reset();
}

namespace {

b2Body* createDisc(b2World& world, const Vec2& position, double yaw, double radius, double mass,
                   bool fixed_rotation, std::uintptr_t tag) {
  LOOKOUT_CHECK(radius > 0.0 && std::isfinite(radius), "a disc's radius must be > 0 (the reader's rule)");
  // Box2D keeps single-precision floats: a coordinate past 1e6 m, or a
  // non-finite one, has no place in a floor plan.
  if (!position.allFinite() || position.cwiseAbs().maxCoeff() > 1e6 || !std::isfinite(yaw))
    throw InputError("", 0, "start", "position must be finite and within 1e6 m of the origin");
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = toB2(position);
  def.angle = static_cast<float>(wrapAngle(yaw));
  def.fixedRotation = fixed_rotation;
  def.allowSleep = false;
  def.linearDamping = 0.0f;
  def.angularDamping = 0.0f;
  def.userData.pointer = tag;
  b2Body* body = world.CreateBody(&def);
  b2CircleShape circle;
  circle.m_radius = static_cast<float>(radius);
  b2FixtureDef fixture;
  fixture.shape = &circle;
  fixture.density = static_cast<float>(mass / (kPi * radius * radius));
  fixture.friction = 0.0f;
  fixture.restitution = 0.0f;
  body->CreateFixture(&fixture);
  return body;
}

}  // namespace

BodyId World::addRobot(const Pose2& start, double radius) {
  const BodyId id = static_cast<BodyId>(bodies_.size());
  kinds_.push_back(BodyKind::Robot);
  bodies_.push_back(createDisc(*world_, start.position(), start.yaw, radius, config_.robot_mass, false,
                               static_cast<std::uintptr_t>(id) + 1));
  commanded_linear_.push_back(Vec2::Zero());
  commanded_angular_.push_back(0.0);
  return id;
}

BodyId World::addHuman(const Vec2& position, double radius) {
  const BodyId id = static_cast<BodyId>(bodies_.size());
  kinds_.push_back(BodyKind::Human);
  bodies_.push_back(createDisc(*world_, position, 0.0, radius, config_.human_mass, true,
                               static_cast<std::uintptr_t>(id) + 1));
  commanded_linear_.push_back(Vec2::Zero());
  commanded_angular_.push_back(0.0);
  return id;
}

void World::setVelocity(BodyId body, const Vec2& linear, double angular) {
  commanded_linear_.at(body) = linear.allFinite() ? linear : Vec2::Zero();
  commanded_angular_.at(body) = std::isfinite(angular) ? angular : 0.0;
}

Pose2 World::pose(BodyId body) const {
  const b2Body* b = bodies_.at(body);
  return {b->GetPosition().x, b->GetPosition().y, wrapAngle(b->GetAngle())};
}

Vec2 World::linearVelocity(BodyId body) const {
  const b2Vec2 v = bodies_.at(body)->GetLinearVelocity();
  return {v.x, v.y};
}

double World::angularVelocity(BodyId body) const { return bodies_.at(body)->GetAngularVelocity(); }

BodyKind World::kind(BodyId body) const { return kinds_.at(body); }

void World::step() {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    bodies_[i]->SetLinearVelocity(toB2(commanded_linear_[i]));
    if (!bodies_[i]->IsFixedRotation()) bodies_[i]->SetAngularVelocity(static_cast<float>(commanded_angular_[i]));
  }
  world_->Step(static_cast<float>(config_.time_step), config_.velocity_iterations, config_.position_iterations);
  ++steps_;
}

const ContactCounts& World::contacts() const { return listener_->counts; }

bool World::touching(BodyId a, BodyId b) const {
  const b2Body* other = bodies_.at(b);
  for (const b2ContactEdge* e = bodies_.at(a)->GetContactList(); e; e = e->next) {
    if (e->other == other && e->contact->IsTouching()) return true;
  }
  return false;
}

bool World::touchingWall(BodyId body) const {
  for (const b2ContactEdge* e = bodies_.at(body)->GetContactList(); e; e = e->next) {
    if (e->other->GetType() == b2_staticBody && e->contact->IsTouching()) return true;
  }
  return false;
}

namespace {

class NearestStaticHit : public b2RayCastCallback {
 public:
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (fixture->GetBody()->GetType() != b2_staticBody) return -1.0f;  // ignore, go on
    nearest = std::min(nearest, fraction);
    return fraction;  // clip the ray here: only nearer hits are reported after
  }
  float nearest = 2.0f;
};

}  // namespace

std::optional<double> World::rayCastStatic(const Vec2& from, const Vec2& to) const {
  if (!from.allFinite() || !to.allFinite() || (to - from).squaredNorm() < 1e-12) return std::nullopt;
  NearestStaticHit hit;
  world_->RayCast(&hit, toB2(from), toB2(to));
  if (hit.nearest > 1.0f) return std::nullopt;
  return static_cast<double>(hit.nearest);
}

}  // namespace lookout::sim
