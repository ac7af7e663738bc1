#pragma once
// The ideal pinhole image POV-Ray renders for a camera: the camera's focal
// lengths, the principal point at the canvas's centre, and wide enough that
// every pixel of the distorted image finds its ray inside it.
#include "graspack/vision/camera.hpp"

namespace graspack::photoreal {

struct Canvas {
  int width = 0, height = 0;
  /// True when the canvas is the camera's image itself (no distortion, the
  /// principal point at the centre): nothing to remap.
  bool identity = false;
  /// Canvas pixel of an undistorted normalised image point.
  [[nodiscard]] double x_of(double nx, const vision::Intrinsics& k) const { return k.fx * nx + (width - 1) / 2.0; }
  [[nodiscard]] double y_of(double ny, const vision::Intrinsics& k) const { return k.fy * ny + (height - 1) / 2.0; }
};

Canvas canvas_of(const vision::Camera& camera);

}  // namespace graspack::photoreal
