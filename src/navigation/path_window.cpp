#include "terranav/navigation/path_window.hpp"

#include <algorithm>
#include <cmath>

namespace terranav {

Path pathAhead(const Path& path, const Pose2& pose, double length) {
  if (path.size() < 2) return path;
  std::size_t best_segment = 0;
  double best_d2 = INFINITY, best_t = 0.0;
  const Eigen::Vector2d p = pose.position();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d a = path[i].position(), d = path[i + 1].position() - a;
    const double t =
        d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    const double d2 = (a + t * d - p).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best_segment = i, best_t = t;
  }
  const Eigen::Vector2d a = path[best_segment].position();
  const Eigen::Vector2d on = a + best_t * (path[best_segment + 1].position() - a);
  Path ahead{{on.x(), on.y(), path[best_segment].yaw}};
  double left = length;
  const std::size_t max_points = std::isfinite(length) ? 60 : path.size() + 1;
  for (std::size_t i = best_segment + 1; i < path.size() && left > 0 && ahead.size() < max_points;
       ++i) {
    const double d = distance(ahead.back(), path[i]);
    if (d > left) {  // the window ends inside this segment
      const double t = left / d;
      ahead.push_back({ahead.back().x + t * (path[i].x - ahead.back().x),
                       ahead.back().y + t * (path[i].y - ahead.back().y), path[i].yaw});
      break;
    }
    left -= d;
    ahead.push_back(path[i]);
  }
  return ahead;
}

}  // namespace terranav
