#pragma once
// The table's region in a photo (`graspack grasp --image P --table-roi R`).
// A photo from an oblique camera shows the floor, chair feet and the robot
// around the table; the modeller, which learns the table's colour from the
// image border, then models those (19-23 "objects" on such photos). Given
// the region, the modeller learns the colour along its edge, looks for
// objects inside it, and flags objects its edge cuts
// (ModellerParams::table_region).
#include <opencv2/core/mat.hpp>

#include <string>

namespace graspack::vision {

/// The table region of a width x height photo: `spec` is a polygon of pixel
/// vertices ("x,y x,y ...", at least 3, each inside the image) or an image
/// file of the photo's size whose non-zero pixels are the table. Returns a
/// CV_8U mask (255: table). Throws io::InputError naming `what` (the flag)
/// or the file on a malformed polygon, a vertex outside the image, a mask
/// of another size, or a region too small to learn the table's colour from.
cv::Mat parse_table_region(const std::string& spec, int width, int height, const std::string& what);

}  // namespace graspack::vision
