#pragma once
// Grasps on a real photo (`graspack grasp --image photo.png --camera cam.json`):
// the object modeller and the planners on one image, without ground truth.
// Assumptions: the camera looks straight down at a flat table (camera JSON:
// vision::parse_camera), the table is one smooth colour (the modeller fits
// it from the image border, so the border must show table only, or from the
// edge of the region `table_roi` gives), objects differ from it in colour or
// brightness, and nothing touches the border (or the region's edge).
#include <string>
#include <vector>

#include "graspack/core/gripper.hpp"
#include "graspack/io/atomic_file.hpp"

namespace graspack::experiment {

struct PhotoOptions {
  std::string image;              ///< the photo (any format OpenCV reads)
  std::string camera;             ///< camera JSON, inline or a file; empty: the simulated wrist camera
  std::string table_roi;          ///< the table's region: a pixel polygon or a mask file (vision/table_region.hpp); empty: the whole image
  std::string planner = "antipodal";  ///< registered planners, a comma list
  core::Gripper gripper;
  std::string out;                ///< CSV: one row per grasp (best first) per whole object and planner
  std::string draw;               ///< optional: the photo with boxes and each object's best grasp (Figure 5)
};

struct PhotoResult {
  int objects = 0;     ///< modelled objects
  int planned = 0;     ///< objects with at least one grasp (first planner)
  std::string summary;
};

/// Checks the outputs before any work, then models, plans and writes.
/// Throws io::InputError on a bad image or camera.
PhotoResult plan_photo(const PhotoOptions& o, io::Overwrite overwrite);

}  // namespace graspack::experiment
