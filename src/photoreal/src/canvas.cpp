#include "canvas.hpp"

#include <algorithm>
#include <cmath>

namespace graspack::photoreal {

Canvas canvas_of(const vision::Camera& camera) {
  const vision::Intrinsics& k = camera.intrinsics();
  Canvas c;
  if (k.k1 == 0 && k.k2 == 0 && k.cx == (k.width - 1) / 2.0 && k.cy == (k.height - 1) / 2.0) {
    c.width = k.width;
    c.height = k.height;
    c.identity = true;
    return c;
  }
  // The undistorted extent of the image's border, sampled every 4 pixels
  // (the distortion is radial and smooth), plus two pixels for the bilinear
  // lookup.
  double half_x = 0, half_y = 0;
  const auto reach = [&](double u, double v) {
    const Eigen::Vector2d n = camera.undistort({(u - k.cx) / k.fx, (v - k.cy) / k.fy});
    half_x = std::max(half_x, std::abs(n.x()) * k.fx);
    half_y = std::max(half_y, std::abs(n.y()) * k.fy);
  };
  for (int u = 0; u <= k.width; u += 4) {
    reach(std::min(u, k.width - 1), 0);
    reach(std::min(u, k.width - 1), k.height - 1);
  }
  for (int v = 0; v <= k.height; v += 4) {
    reach(0, std::min(v, k.height - 1));
    reach(k.width - 1, std::min(v, k.height - 1));
  }
  // A strong barrel distortion's border lies far out: past four times the
  // image, the rays miss the canvas and see black.
  c.width = std::min(2 * static_cast<int>(std::ceil(half_x)) + 4, 4 * k.width);
  c.height = std::min(2 * static_cast<int>(std::ceil(half_y)) + 4, 4 * k.height);
  return c;
}

}  // namespace graspack::photoreal
