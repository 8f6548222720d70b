#include "cipher/geometry/footprint.hpp"

#include <cmath>
#include <limits>

namespace cipher::geometry {

std::vector<Body> footprintAt(const Footprint& fp, const Eigen::Vector2d& position, double yaw,
                              double trailerYaw) {
  std::vector<Body> bodies;
  Body main;
  main.centre = position;
  main.radius = fp.bodyRadius();
  if (fp.shape == FootprintShape::Box) {
    main.isBox = true;
    main.box = OrientedBox::fromPose(position, yaw, fp.length, fp.width);
  }
  bodies.push_back(main);
  if (fp.trailer) {
    const Trailer& t = *fp.trailer;
    Body trailer;
    trailer.isBox = true;
    trailer.centre = position - t.hitchLength * Eigen::Vector2d(std::cos(trailerYaw), std::sin(trailerYaw));
    trailer.radius = 0.5 * std::hypot(t.length, t.width);
    trailer.box = OrientedBox::fromPose(trailer.centre, trailerYaw, t.length, t.width);
    bodies.push_back(trailer);
  }
  return bodies;
}

std::vector<Body> footprintAt(const RobotType& type, const Eigen::VectorXd& state) {
  const Footprint& fp = type.footprint;
  const double yaw = type.yawIndex >= 0 && type.yawIndex < state.size() ? state[type.yawIndex] : 0.0;
  if (fp.trailer && fp.trailer->yawIndex >= state.size()) {
    Footprint body = fp;  // a malformed state: the main body only
    body.trailer.reset();
    return footprintAt(body, state.head<2>(), yaw, 0.0);
  }
  return footprintAt(fp, state.head<2>(), yaw, fp.trailer ? state[fp.trailer->yawIndex] : 0.0);
}

double bodyDistance(const Body& a, const Body& b) {
  if (a.isBox && b.isBox) return boxSignedDistance(a.box, b.box);
  if (a.isBox) return pointBoxSignedDistance(b.centre, a.box) - b.radius;
  if (b.isBox) return pointBoxSignedDistance(a.centre, b.box) - a.radius;
  return (a.centre - b.centre).norm() - a.radius - b.radius;
}

double bodyObstacleDistance(const Body& body, const Box& obstacle) {
  const OrientedBox box = OrientedBox::fromAxisAligned(obstacle);
  if (body.isBox) return boxSignedDistance(body.box, box);
  return pointBoxSignedDistance(body.centre, box) - body.radius;
}

double footprintDistance(const std::vector<Body>& a, const std::vector<Body>& b) {
  double best = std::numeric_limits<double>::infinity();
  for (const Body& x : a) {
    for (const Body& y : b) best = std::min(best, bodyDistance(x, y));
  }
  return best;
}

ObstacleClearance obstacleClearance(const std::vector<Body>& footprint, const Workspace& ws) {
  ObstacleClearance out{std::numeric_limits<double>::infinity(), -1};
  for (std::size_t i = 0; i < ws.obstacles.size(); ++i) {
    for (const Body& body : footprint) {
      // Cheap rejection first: the bounding disk of the body is clear.
      if (pointBoxDistance(body.centre, ws.obstacles[i]) - body.radius >= out.distance) continue;
      const double d = bodyObstacleDistance(body, ws.obstacles[i]);
      if (d < out.distance) out = {d, static_cast<int>(i)};
    }
  }
  return out;
}

}  // namespace cipher::geometry
