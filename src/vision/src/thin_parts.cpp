#include "thin_parts.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace graspack::vision::detail {
namespace {

// Pixel states in the widened region of interest.
enum : std::uint8_t { kFree = 0, kObject = 1, kRim = 2, kBeyond = 3, kPart = 4 };

constexpr int kDx[8] = {-1, 0, 1, -1, 1, -1, 0, 1}, kDy[8] = {-1, -1, -1, 0, 0, 1, 1, 1};

struct Region {
  cv::Rect area;
  cv::Mat state;  ///< CV_8U, the states above
  cv::Mat score;  ///< CV_32F, the filled pixels' scores
  [[nodiscard]] bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < area.width && y < area.height; }
};

/// The flood fill, a breadth-first search out of the object's outline: every
/// pixel unlike the table at the detection threshold, 8-connected to the
/// object, in other objects' blobs only at `strong` and above and where the
/// blob lies wholly in the region (`joined`: the blobs so reached). Pixels reached within rim_px
/// steps are the rim, the rest beyond. The object's pixels lie in `own`.
/// Returns the pixels beyond, or nothing when the fill passes `limit`
/// pixels (no table model there).
std::vector<cv::Point> flood(const cv::Mat& bgr, const TableModel& table, const Thresholds& t, int f, const cv::Mat& labels,
                             const std::vector<bool>& foreign, const std::vector<bool>& joinable, float strong,
                             std::vector<bool>& joined, Region& rg, const cv::Rect& own, int rim_px, std::size_t limit) {
  std::vector<cv::Point> layer, next, beyond;
  // The object's outline pixels: only the object's own region holds any.
  const auto object_at = [&rg](int x, int y) { return rg.inside(x, y) && rg.state.ptr<std::uint8_t>(y)[x] == kObject; };
  for (int y = own.y; y < own.y + own.height; ++y) {
    const std::uint8_t* row = rg.state.ptr<std::uint8_t>(y);
    for (int x = own.x; x < own.x + own.width; ++x)
      if (row[x] == kObject && !(object_at(x - 1, y) && object_at(x + 1, y) && object_at(x, y - 1) && object_at(x, y + 1)))
        layer.emplace_back(x, y);
  }
  std::size_t filled = 0;
  for (int depth = 1; !layer.empty(); ++depth, layer.swap(next)) {
    next.clear();
    for (const cv::Point& p : layer)
      for (int k = 0; k < 8; ++k) {
        const int x = p.x + kDx[k], y = p.y + kDy[k];
        if (!rg.inside(x, y) || rg.state.at<std::uint8_t>(y, x) != kFree) continue;
        const int X = rg.area.x + x, Y = rg.area.y + y;
        const float sc = score2(bgr.ptr<std::uint8_t>(Y) + 3 * X, table.at(X / f, Y / f), t);
        if (sc < 1.f) continue;
        const auto cell = static_cast<std::size_t>(labels.at<int>(std::min(Y / f, labels.rows - 1), std::min(X / f, labels.cols - 1)));
        if (foreign[cell]) {
          // Into another blob's cells only at the object's own contrast: a
          // neck the coarse samples missed joins two blobs of one object,
          // touching rims of two objects do not. Reaching the pixel the
          // blob was detected at joins the blob.
          if (!joinable[cell] || sc < strong) continue;
          if (X % f == f / 2 && Y % f == f / 2) joined[cell] = true;
        }
        rg.state.at<std::uint8_t>(y, x) = depth <= rim_px ? kRim : kBeyond;
        rg.score.at<float>(y, x) = sc;
        if (depth > rim_px) beyond.emplace_back(x, y);
        if (++filled > limit) return {};
        next.emplace_back(x, y);
      }
  }
  return beyond;
}

/// The pixels beyond the rim in 8-connected parts; a part of at least
/// min_px pixels is kept where it reaches half its own contrast (at most
/// half the object's, `full`): marked kPart.
bool keep_parts(Region& rg, const std::vector<cv::Point>& beyond, int min_px, float full) {
  bool any = false;
  std::vector<cv::Point> part;
  for (const cv::Point& seed : beyond) {
    if (rg.state.at<std::uint8_t>(seed) != kBeyond) continue;
    part = {seed};
    rg.state.at<std::uint8_t>(seed) = kFree;  // taken; restored or promoted below
    float peak = 0;
    for (std::size_t i = 0; i < part.size(); ++i) {
      peak = std::max(peak, rg.score.at<float>(part[i]));
      for (int k = 0; k < 8; ++k) {
        const cv::Point q(part[i].x + kDx[k], part[i].y + kDy[k]);
        if (rg.inside(q.x, q.y) && rg.state.at<std::uint8_t>(q) == kBeyond) {
          rg.state.at<std::uint8_t>(q) = kFree;
          part.push_back(q);
        }
      }
    }
    const float cut = std::max(1.f, 0.25f * std::min(peak, full));
    const bool big = static_cast<int>(part.size()) >= min_px;
    for (const cv::Point& q : part)
      if (big && rg.score.at<float>(q) >= cut) {
        rg.state.at<std::uint8_t>(q) = kPart;
        any = true;
      }
  }
  return any;
}

/// The rim pixels that join the parts to the object: those within
/// rim_px + 1 steps of a part through the rim.
void join_parts(Region& rg, int rim_px) {
  std::vector<cv::Point> layer, next;
  for (int y = 0; y < rg.state.rows; ++y)
    for (int x = 0; x < rg.state.cols; ++x)
      if (rg.state.at<std::uint8_t>(y, x) == kPart) layer.emplace_back(x, y);
  for (int step = 0; step <= rim_px && !layer.empty(); ++step, layer.swap(next)) {
    next.clear();
    for (const cv::Point& p : layer)
      for (int k = 0; k < 8; ++k) {
        const int x = p.x + kDx[k], y = p.y + kDy[k];
        if (rg.inside(x, y) && rg.state.at<std::uint8_t>(y, x) == kRim) {
          rg.state.at<std::uint8_t>(y, x) = kPart;
          next.emplace_back(x, y);
        }
      }
  }
}

}  // namespace

void follow_thin_parts(const cv::Mat& bgr, const TableModel& table, const Thresholds& t, int f, const cv::Mat& labels,
                       const cv::Mat& stats, const std::vector<bool>& foreign, float full, cv::Mat& mask, cv::Rect& roi,
                       std::vector<bool>& joined, const ThinPartParams& p) {
  const int r = p.reach_px;
  Region rg;
  rg.area = cv::Rect(roi.x - r, roi.y - r, roi.width + 2 * r, roi.height + 2 * r) & cv::Rect(0, 0, bgr.cols, bgr.rows);
  rg.state = cv::Mat::zeros(rg.area.size(), CV_8U);
  rg.score = cv::Mat::zeros(rg.area.size(), CV_32F);
  const cv::Rect inner(roi.x - rg.area.x, roi.y - rg.area.y, roi.width, roi.height);
  rg.state(inner).setTo(kObject, mask);
  const auto own = static_cast<std::size_t>(cv::countNonZero(mask));
  if (own == 0) return;
  std::vector<bool> joinable(foreign.size(), false);
  for (std::size_t i = 0; i < foreign.size(); ++i) {
    if (!foreign[i]) continue;  // the background's row may hold no box at all (INT_MAX)
    const int* st = stats.ptr<int>(static_cast<int>(i));
    const cv::Rect cells(st[cv::CC_STAT_LEFT] * f, st[cv::CC_STAT_TOP] * f, st[cv::CC_STAT_WIDTH] * f, st[cv::CC_STAT_HEIGHT] * f);
    joinable[i] = (cells & rg.area) == cells;
  }
  const std::vector<cv::Point> beyond =
      flood(bgr, table, t, f, labels, foreign, joinable, std::max(1.f, 0.25f * full), joined, rg, inner, p.rim_px,
            static_cast<std::size_t>(p.max_growth * static_cast<double>(own)));
  if (beyond.empty() || !keep_parts(rg, beyond, p.min_part_px, full)) {
    std::fill(joined.begin(), joined.end(), false);  // nothing kept: nothing joined
    return;
  }
  join_parts(rg, p.rim_px);
  cv::Mat grown = (rg.state == kObject) | (rg.state == kPart);
  mask = grown;
  roi = rg.area;
}

}  // namespace graspack::vision::detail
