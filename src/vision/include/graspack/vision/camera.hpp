#pragma once
// The wrist camera: a pinhole with optional radial distortion, looking at
// the table plane z = 0. Millimetres on the table, pixels in the image
// (x right, y down; pixel centres at integer coordinates).
#include <Eigen/Core>

namespace graspack::vision {

/// Sides of camera images, in pixels: below the minimum the modeller cannot
/// fit the table's colour field (4 x 4 detection cells); above the maximum a
/// photo costs more than 200 MB.
inline constexpr int kMinImageSide = 32;
inline constexpr int kMaxImageSide = 8192;

struct Intrinsics {
  int width = 640, height = 480;  ///< pixels
  double fx = 600, fy = 600;      ///< focal lengths, pixels (about 56 deg horizontal field of view)
  double cx = 319.5, cy = 239.5;  ///< principal point, pixels
  double k1 = 0, k2 = 0;          ///< radial distortion of normalised coordinates: r' = r (1 + k1 r^2 + k2 r^4)
};

class Camera {
 public:
  /// Straight down from `height_mm` above table point (x_mm, y_mm), image x
  /// along the table's x axis turned by `yaw` (rad). Default: a webcam on the
  /// robot's wrist 500 mm above the table, about 0.83 mm per pixel.
  /// `tilt` (rad) then tips it about its image x axis: an oblique camera whose
  /// optical axis meets the table at (x_mm, y_mm - height_mm tan(tilt)) for
  /// yaw 0, the image's top edge seeing furthest.
  static Camera looking_down(double height_mm = 500, double x_mm = 0, double y_mm = 0, double yaw = 0,
                             const Intrinsics& k = {}, double tilt = 0);
  /// The tilt of a camera made by looking_down (rad): 0 straight down.
  [[nodiscard]] double tilt() const noexcept;
  /// A general pose: world-to-camera rotation and the camera centre (mm).
  Camera(const Intrinsics& k, const Eigen::Matrix3d& R_world_to_camera, const Eigen::Vector3d& centre_mm);

  /// Table point (mm, z = 0) to pixel, distortion applied.
  [[nodiscard]] Eigen::Vector2d table_to_pixel(const Eigen::Vector2d& mm) const;
  /// Pixel to table point (mm): undistorts by fixed-point iteration, then
  /// intersects the viewing ray with z = 0. Exact for the undistorted model.
  [[nodiscard]] Eigen::Vector2d pixel_to_table(const Eigen::Vector2d& px) const;
  /// The same camera with the plane z = `z_mm` as its table: pixel_to_table
  /// then gives where a point seen at that height lies (an object's top),
  /// table_to_pixel where a point at that height is seen. Table x and y are
  /// unchanged; `z_mm` must lie below the camera.
  [[nodiscard]] Camera for_plane(double z_mm) const;
  /// Millimetres per pixel at the image centre (for tolerances and messages).
  [[nodiscard]] double mm_per_pixel() const;

  [[nodiscard]] const Intrinsics& intrinsics() const noexcept { return k_; }
  [[nodiscard]] const Eigen::Matrix3d& rotation() const noexcept { return R_; }
  [[nodiscard]] const Eigen::Vector3d& centre() const noexcept { return C_; }

  /// Normalised image coordinates with and without distortion.
  [[nodiscard]] Eigen::Vector2d distort(const Eigen::Vector2d& n) const;
  [[nodiscard]] Eigen::Vector2d undistort(const Eigen::Vector2d& d) const;

 private:
  Intrinsics k_;
  Eigen::Matrix3d R_;
  Eigen::Vector3d C_;
};

}  // namespace graspack::vision
