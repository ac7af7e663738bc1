#include "thin_parts.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <vector>

namespace graspack::vision::detail {
namespace {

/// The flood fill from the mask's pixels: every pixel of `area` (image
/// coordinates; the mask and the fill in its coordinates) unlike the table
/// at the detection threshold and 8-connected to the mask, outside the
/// cells of other blobs (a neighbour within a rim's width is not a part).
/// False when the fill passes `limit` pixels.
bool flood(const cv::Mat& bgr, const TableModel& table, const Thresholds& t, int f, const cv::Mat& labels, int blob,
           const cv::Rect& area, const cv::Mat& mask, cv::Mat& fill, std::size_t limit) {
  fill = cv::Mat::zeros(area.size(), CV_8U);
  std::vector<cv::Point> queue;
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x)
      if (mask.at<std::uint8_t>(y, x)) queue.emplace_back(x, y);
  std::size_t added = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const cv::Point p = queue[head];
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const cv::Point q(p.x + dx, p.y + dy);
        if (q.x < 0 || q.y < 0 || q.x >= area.width || q.y >= area.height) continue;
        if (mask.at<std::uint8_t>(q) || fill.at<std::uint8_t>(q)) continue;
        const int X = area.x + q.x, Y = area.y + q.y;
        const int cell = labels.at<int>(std::min(Y / f, labels.rows - 1), std::min(X / f, labels.cols - 1));
        if (cell != 0 && cell != blob) continue;
        if (score2(bgr.ptr<std::uint8_t>(Y) + 3 * X, table.at(X / f, Y / f), t) < 1.f) continue;
        fill.at<std::uint8_t>(q) = 255;
        if (++added > limit) return false;
        queue.push_back(q);
      }
  }
  return true;
}

}  // namespace

void follow_thin_parts(const cv::Mat& bgr, const TableModel& table, const Thresholds& t, int f, const cv::Mat& labels,
                       int blob, cv::Mat& mask, cv::Rect& roi, const ThinPartParams& p) {
  const int r = p.reach_px;
  const cv::Rect area = cv::Rect(roi.x - r, roi.y - r, roi.width + 2 * r, roi.height + 2 * r) & cv::Rect(0, 0, bgr.cols, bgr.rows);
  cv::Mat grown = cv::Mat::zeros(area.size(), CV_8U);
  mask.copyTo(grown(cv::Rect(roi.x - area.x, roi.y - area.y, roi.width, roi.height)));
  const auto own = static_cast<std::size_t>(cv::countNonZero(grown));
  cv::Mat fill;
  if (own == 0 || !flood(bgr, table, t, f, labels, blob, area, grown, fill, static_cast<std::size_t>(p.max_growth * static_cast<double>(own))))
    return;
  cv::Mat rim, beyond;
  const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * p.rim_px + 1, 2 * p.rim_px + 1));
  cv::dilate(grown, rim, disc);
  cv::bitwise_and(fill, ~rim, beyond);
  if (cv::countNonZero(beyond) == 0) return;
  // A part is thin: its pixels lie within thin_px of its side (a wide
  // component beyond the rim is something else the fill reached).
  cv::Mat parts_of, stats, centroids, half_width;
  const int n = cv::connectedComponentsWithStats(beyond, parts_of, stats, centroids, 8, CV_32S);
  cv::distanceTransform(beyond, half_width, cv::DIST_L2, 3);
  std::vector<float> widest(static_cast<std::size_t>(n), 0.f);
  for (int y = 0; y < beyond.rows; ++y)
    for (int x = 0; x < beyond.cols; ++x) {
      const auto i = static_cast<std::size_t>(parts_of.at<int>(y, x));
      widest[i] = std::max(widest[i], half_width.at<float>(y, x));
    }
  cv::Mat parts = cv::Mat::zeros(area.size(), CV_8U);
  for (int y = 0; y < beyond.rows; ++y)
    for (int x = 0; x < beyond.cols; ++x) {
      const int i = parts_of.at<int>(y, x);
      if (i > 0 && stats.at<int>(i, cv::CC_STAT_AREA) >= p.min_part_px && widest[static_cast<std::size_t>(i)] <= p.thin_px)
        parts.at<std::uint8_t>(y, x) = 255;
    }
  if (cv::countNonZero(parts) == 0) return;
  // The rim pixels that join each part to the object: the fill within the rim's width of a part.
  cv::Mat joint;
  cv::dilate(parts, joint, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * p.rim_px + 3, 2 * p.rim_px + 3)));
  cv::bitwise_and(joint, fill, joint);
  cv::bitwise_or(grown, parts, grown);
  cv::bitwise_or(grown, joint, grown);
  mask = grown;
  roi = area;
}

}  // namespace graspack::vision::detail
