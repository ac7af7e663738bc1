#pragma once
// Stage 3b of the modeller (modeller.hpp): the thin parts of an object —
// legs, antennae, wires, a fork's tines — that the first stages miss.
//
// The coarse detection samples every f-th pixel, so a part a pixel or two
// wide is found only where a sample happens to fall on it, and its
// blurred pixels stay under the half-contrast cut even where it is found.
// A jaw that comes down on such a part collides (insects and animals:
// most failures of the antipodal planner before this stage). So the
// outline is followed outwards: every pixel unlike the table at the
// detection threshold that connects to the object is taken (a flood fill,
// beyond the blob's region of interest). Along the whole outline the fill
// takes the soft rim, which the half-contrast cut put outside on purpose
// (the outline sits at 50 % coverage); of what it adds, only what reaches
// further than the rim is a thin part, and is kept together with the rim
// pixels that join it to the object.
//
// Beyond the literature's hysteresis thresholding (Canny 1986: strong
// pixels seed, weak connected pixels follow), the rim is excluded, so
// thin parts grow while the outline of the body stays at 50 %.
#include <opencv2/core/mat.hpp>

#include <vector>

#include "table_model.hpp"

namespace graspack::vision::detail {

struct ThinPartParams {
  int reach_px = 48;     ///< how far beyond the region of interest a part is followed
  int rim_px = 2;        ///< the fill's pixels this close to the object are its soft rim, not a part
  int min_part_px = 3;   ///< a part has at least this many pixels beyond the rim
  double max_growth = 3; ///< a fill larger than this x the object's area is not a part (no table model there): dropped
};

/// Grows `mask` (region of interest `roi` of the image) by the thin parts
/// connected to it; on return both cover the widened region. The fill
/// enters the coarse cells (`labels`, CV_32S; `stats` as OpenCV gives them)
/// of blobs marked `foreign` (other objects) only at the object's own
/// contrast and only where such a blob lies wholly in the widened region:
/// a neck the coarse samples missed splits one object into blobs, and the
/// blobs the fill so reaches are part of this object (`joined`, by label;
/// they are not modelled again). `full` is the object's score at full
/// coverage (parts are cut at half their own contrast, at most half of it).
void follow_thin_parts(const cv::Mat& bgr, const TableModel& table, const Thresholds& t, int f, const cv::Mat& labels,
                       const cv::Mat& stats, const std::vector<bool>& foreign, float full, cv::Mat& mask, cv::Rect& roi,
                       std::vector<bool>& joined, const ThinPartParams& params = {});

}  // namespace graspack::vision::detail
