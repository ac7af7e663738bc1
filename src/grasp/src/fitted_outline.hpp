#pragma once
// The object's outline as the antipodal planner searches it: straight
// lines fitted to the contour's pixels, pushed out, corners mitred.
//
// Douglas-Peucker (Ramer 1972) at `eps` px finds the stretches: above a
// pixel on purpose, since a straight edge a few degrees off the pixel grid
// is a staircase of 1 px steps, and every step kept would look to a jaw
// like a long flat contact the object does not have. A line is fitted to
// each stretch's pixels (total least squares: direction and place to a
// fraction of a pixel). Where a stretch's pixels stray from its line by more
// than `fit_px`, it is a curve, not a staircase (a staircase strays by half a
// pixel), and it is split at the farthest pixel until every line fits:
// a chord across a curve reads as a flat contact along its whole length,
// while the object touches a jaw over a much shorter arc (a capsule's end,
// an animal's head: most of the contact_too_short failures on unseen
// shapes before this split).
#include <opencv2/core/types.hpp>

#include <vector>

namespace graspack::grasp::detail {

struct OutlineFit {
  double eps_px = 1.5;      ///< Douglas-Peucker tolerance of the first stretches
  double fit_px = 0.75;     ///< a stretch whose pixels stray further from its line is split
  double push_px = 0.5;     ///< every line moved outwards by this (pixel centres lie inside the edge)
  double mitre_limit = 5;   ///< a corner moves at most this x push_px
};

/// The fitted outline's vertices (pixels), in the contour's order; empty
/// when fewer than 3 stretches remain.
std::vector<cv::Point2d> fitted_outline(const std::vector<cv::Point>& contour, const OutlineFit& fit);

}  // namespace graspack::grasp::detail
