#include "graspack/vision/camera.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

namespace graspack::vision {

Camera Camera::looking_down(double height_mm, double x_mm, double y_mm, double yaw, const Intrinsics& k, double tilt) {
  if (!(height_mm > 0) || !std::isfinite(height_mm)) throw std::invalid_argument("camera height must be positive");
  // Camera x = table x, camera y = -table y (image rows grow downwards),
  // camera z = -table z (looking down); then the yaw about the vertical.
  Eigen::Matrix3d down;
  down << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  const Eigen::Matrix3d yaw_m = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  if (!(std::abs(tilt) < 1.4)) throw std::invalid_argument("camera tilt must be within 80 degrees of straight down");
  const Eigen::Matrix3d tip = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return Camera(k, tip * down * yaw_m.transpose(), Eigen::Vector3d(x_mm, y_mm, height_mm));
}

double Camera::tilt() const noexcept { return std::atan2(R_(1, 2), -R_(2, 2)); }

Camera::Camera(const Intrinsics& k, const Eigen::Matrix3d& R, const Eigen::Vector3d& C) : k_(k), R_(R), C_(C) {
  if (k.width < kMinImageSide || k.height < kMinImageSide || k.width > kMaxImageSide || k.height > kMaxImageSide)
    throw std::invalid_argument("camera image size must be " + std::to_string(kMinImageSide) + ".." +
                                std::to_string(kMaxImageSide) + " pixels per side");
  if (!(k.fx > 0) || !(k.fy > 0) || !std::isfinite(k.cx) || !std::isfinite(k.cy) || !std::isfinite(k.k1) ||
      !std::isfinite(k.k2))
    throw std::invalid_argument("camera intrinsics must be finite with positive focal lengths");
}

Eigen::Vector2d Camera::distort(const Eigen::Vector2d& n) const {
  const double r2 = n.squaredNorm();
  return n * (1 + k_.k1 * r2 + k_.k2 * r2 * r2);
}

Eigen::Vector2d Camera::undistort(const Eigen::Vector2d& d) const {
  if (k_.k1 == 0 && k_.k2 == 0) return d;
  Eigen::Vector2d n = d;
  for (int i = 0; i < 50; ++i) {
    const double r2 = n.squaredNorm();
    const Eigen::Vector2d next = d / (1 + k_.k1 * r2 + k_.k2 * r2 * r2);
    if ((next - n).squaredNorm() < 1e-30) return next;
    n = next;
  }
  return n;
}

Eigen::Vector2d Camera::table_to_pixel(const Eigen::Vector2d& mm) const {
  const Eigen::Vector3d pc = R_ * (Eigen::Vector3d(mm.x(), mm.y(), 0) - C_);
  const Eigen::Vector2d d = distort(Eigen::Vector2d(pc.x() / pc.z(), pc.y() / pc.z()));
  return {k_.fx * d.x() + k_.cx, k_.fy * d.y() + k_.cy};
}

Eigen::Vector2d Camera::pixel_to_table(const Eigen::Vector2d& px) const {
  const Eigen::Vector2d n = undistort(Eigen::Vector2d((px.x() - k_.cx) / k_.fx, (px.y() - k_.cy) / k_.fy));
  const Eigen::Vector3d ray = R_.transpose() * Eigen::Vector3d(n.x(), n.y(), 1.0);
  const double t = -C_.z() / ray.z();
  return {C_.x() + t * ray.x(), C_.y() + t * ray.y()};
}

Camera Camera::for_plane(double z_mm) const {
  if (!std::isfinite(z_mm) || !(z_mm < C_.z())) throw std::invalid_argument("a plane seen by the camera lies below it");
  Camera c = *this;
  c.C_.z() -= z_mm;  // a ray meets z = z_mm where, from a camera z_mm lower, it meets z = 0
  return c;
}

double Camera::mm_per_pixel() const {
  const Eigen::Vector2d a = pixel_to_table({k_.cx, k_.cy}), b = pixel_to_table({k_.cx + 1, k_.cy});
  return (b - a).norm();
}

}  // namespace graspack::vision
