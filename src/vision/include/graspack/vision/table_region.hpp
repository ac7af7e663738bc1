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

/// The spec that asks for the table's region to be found (find_table_region).
inline constexpr const char* kAutoTableRegion = "auto";

/// The table's region found in a photo: the largest smooth region of one
/// colour (8 px cells whose texture is at most twice the photo's typical
/// cell's, joined to neighbours whose mean colour differs by under 4 %,
/// so that shading across the table joins and a floor's tiles, parted by
/// their joints, do not), with the objects on it (its holes) filled in, one
/// cell in from its edge. Returns a CV_8U mask (255: table); throws
/// io::InputError naming `what` when the largest such region covers under a
/// tenth of the photo (no table to be seen).
cv::Mat find_table_region(const cv::Mat& bgr, const std::string& what);

/// The table region of a width x height photo: `spec` is kAutoTableRegion
/// (find it in `bgr`), a polygon of pixel
/// vertices ("x,y x,y ...", at least 3, each inside the image) or an image
/// file of the photo's size whose non-zero pixels are the table. Returns a
/// CV_8U mask (255: table). Throws io::InputError naming `what` (the flag)
/// or the file on a malformed polygon, a vertex outside the image, a mask
/// of another size, or a region too small to learn the table's colour from.
cv::Mat parse_table_region(const std::string& spec, const cv::Mat& bgr, const std::string& what);

}  // namespace graspack::vision
