#include "graspack/vision/modeller.hpp"

#include <Eigen/Dense>
#include <fmt/format.h>
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "graspack/vision/image_io.hpp"
#include "sensor_noise.hpp"
#include "table_model.hpp"
#include "dim_objects.hpp"
#include "outline_confidence.hpp"
#include "raised_tops.hpp"
#include "side_faces.hpp"
#include "thin_parts.hpp"

namespace graspack::vision {
namespace {

using detail::TableModel;
using detail::Thresholds;
using detail::fit_table;
using detail::score2;
using detail::PieceLook;
using detail::look_of;
using detail::join_side_faces;

Box to_box(const cv::RotatedRect& r, double grow) {
  Box b;
  b.cx = r.center.x;
  b.cy = r.center.y;
  double w = r.size.width, h = r.size.height, a = r.angle * CV_PI / 180.0;
  if (h > w) {
    std::swap(w, h);
    a += CV_PI / 2;
  }
  a = std::fmod(a, CV_PI);
  if (a < 0) a += CV_PI;
  b.w = w + grow;
  b.h = h + grow;
  b.angle = a;
  return b;
}

/// Whether pixel p lies beside the table region's edge (a 4-neighbour outside it).
bool at_region_edge(const cv::Mat& region, const cv::Point& p) {
  if (region.empty()) return false;
  for (const cv::Point d : {cv::Point(1, 0), cv::Point(-1, 0), cv::Point(0, 1), cv::Point(0, -1)}) {
    const cv::Point q = p + d;
    if (q.x >= 0 && q.y >= 0 && q.x < region.cols && q.y < region.rows && !region.at<std::uint8_t>(q)) return true;
  }
  return false;
}

ObjectModel make_model(std::vector<cv::Point> contour, const Camera& cam, int W, int H, const cv::Mat& region) {
  ObjectModel m;
  m.area_px = cv::contourArea(contour);
  // Outline pixels are the outermost pixels at >= 50 % coverage. For an edge
  // along a pixel row the true edge lies on average half a pixel beyond their
  // centres, for a slanted one the extreme pixels reach it: measured over
  // random poses the box is unbiased without correction (results/modeller.csv).
  m.box_px = to_box(cv::minAreaRect(contour), 0.0);
  std::vector<cv::Point2f> mm;
  mm.reserve(contour.size());
  for (const cv::Point& p : contour) {
    const Eigen::Vector2d t = cam.pixel_to_table({p.x, p.y});
    mm.emplace_back(static_cast<float>(t.x()), static_cast<float>(t.y()));
    m.touches_border = m.touches_border || p.x <= 0 || p.y <= 0 || p.x >= W - 1 || p.y >= H - 1 || at_region_edge(region, p);
  }
  m.box_mm = to_box(cv::minAreaRect(mm), 0.0);
  m.contour = std::move(contour);
  return m;
}

std::vector<std::vector<cv::Point>> sizeable_contours(const cv::Mat& mask, cv::Point offset, double min_area) {
  std::vector<std::vector<cv::Point>> contours, out;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, offset);
  for (auto& c : contours)
    if (c.size() >= 8 && cv::contourArea(c) >= min_area) out.push_back(std::move(c));
  return out;
}

double solidity(const std::vector<cv::Point>& c) {
  if (c.size() < 3) return 0;
  std::vector<cv::Point> hull;
  cv::convexHull(c, hull);
  const double h = cv::contourArea(hull);
  return h > 0 ? cv::contourArea(c) / h : 0;
}

/// The seam of part a against part b: the longest cyclic run of a's outline
/// pixels next to b (b_near: b dilated, in roi coordinates). Empty (len 0)
/// when shorter than 16 pixels or when a lies wholly along b.
struct Seam {
  std::size_t start = 0, len = 0;
};

Seam seam_of(const std::vector<cv::Point>& a, const cv::Mat& b_near, cv::Point origin) {
  const std::size_t n = a.size();
  if (n < 16) return {};
  std::vector<bool> near(n);
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point q = a[i] - origin;
    near[i] = q.x >= 0 && q.y >= 0 && q.x < b_near.cols && q.y < b_near.rows && b_near.at<std::uint8_t>(q) != 0;
  }
  Seam best;
  const std::size_t first_far = static_cast<std::size_t>(std::find(near.begin(), near.end(), false) - near.begin());
  if (first_far == n) return {};
  for (std::size_t k = 0, len = 0; k < n; ++k) {
    const std::size_t i = (first_far + 1 + k) % n;
    len = near[i] ? len + 1 : 0;
    if (len > best.len) best = {(i + n + 1 - len) % n, len};
  }
  return best.len >= 16 ? best : Seam{};
}

/// Where parts a and b of one blob meet, the seam is the outline of the one on
/// top, and most objects are convex there: the seam bulges into the part
/// below. Returns by how much (px, mean sagitta of chords across the seam):
/// positive when a's outline is convex along the seam (a on top), about 0 for
/// a straight seam, 0 without a seam.
double seam_bulge(const std::vector<cv::Point>& a, const Seam& seam) {
  if (seam.len == 0) return 0;
  const std::size_t n = a.size();
  double sum = 0;
  int count = 0;
  for (double u : {0.05, 0.15, 0.25, 0.35}) {
    const auto at = [&](double f) { return a[(seam.start + static_cast<std::size_t>(f * static_cast<double>(seam.len - 1))) % n]; };
    const cv::Point p0 = at(u), p1 = at(1 - u);
    const cv::Point2f mid((p0.x + p1.x) / 2.0f, (p0.y + p1.y) / 2.0f);
    sum += cv::pointPolygonTest(a, mid, true);  // > 0 inside a
    ++count;
  }
  return sum / count;
}

/// How sharply a's outline turns where its seam ends (radians, mean of both
/// ends). The seam is the top object's own edge, which runs on past the seam
/// into its outline against the table; the object below meets it at a
/// T-junction and turns away along its own edge.
double seam_end_turn(const std::vector<cv::Point>& a, const Seam& seam) {
  constexpr std::size_t kIn = 10, kGap = 3, kOut = 12;
  const std::size_t n = a.size();
  if (seam.len < kIn + 4 || n < seam.len + kGap + kOut + 4) return 0;
  const auto at = [&](std::size_t i) { return cv::Point2d(a[i % n].x, a[i % n].y); };
  const auto angle = [](cv::Point2d u, cv::Point2d v) {
    const double nu = std::hypot(u.x, u.y), nv = std::hypot(v.x, v.y);
    if (nu == 0 || nv == 0) return 0.0;
    return std::acos(std::clamp((u.x * v.x + u.y * v.y) / (nu * nv), -1.0, 1.0));
  };
  const std::size_t s = seam.start + n, e = seam.start + seam.len - 1 + n;
  // Leaving the seam's far end forwards, and its near end backwards.
  const double out_end = angle(at(e) - at(e - kIn), at(e + kGap + kOut) - at(e + kGap));
  const double out_start = angle(at(s) - at(s + kIn), at(s - kGap - kOut) - at(s - kGap));
  return 0.5 * (out_end + out_start);
}

/// Splits a blob by the colour of its pixels (d, relative to the table),
/// recursively (up to four objects), appending each part's outline.
struct Part {
  std::vector<cv::Point> contour;
  Eigen::Vector3f colour = Eigen::Vector3f::Zero();  ///< mean colour d of its pixels
  bool coloured = false;                              ///< colour measured (the blob was split by colour)
  /// Too small to be an object (under min_area_px): never a model, but it
  /// shows that the object of its colour goes on under its neighbours.
  bool evidence_only = false;
};
/// A piece of a split blob at least this large (px) counts as evidence.
constexpr double kEvidenceArea = 40;

constexpr int kMaxDepth = 3;
/// Colours d (relative to the table) at least this far apart are two
/// objects'; one object's stripes, speckle and noise spread its pixels by
/// about 0.05.
constexpr float kColourStep = 0.35f;
constexpr std::size_t kMinSamples = 40;
/// The band along a blob's edge (px) where the optics' blur and the 50 %
/// cut mix object and table colours.
constexpr float kRimWidth = 2.0f;

// The colour split of one blob (Stage 4): the blob's fixed inputs, and its
// parts as they are found.
struct ColourSplit {
  const cv::Mat& bgr;
  const TableModel& table;
  int f;
  const Thresholds& tf;
  const cv::Rect& roi;
  const cv::Mat& blob;
  cv::Mat& table_dist;  // each blob pixel's distance to the table, filled when first needed
  double min_area;
  std::vector<Part>& out;

  Eigen::Vector3f dir_at(int x, int y) const {
    float d[3];
    score2(bgr.ptr<std::uint8_t>(roi.y + y) + 3 * (roi.x + x), table.at((roi.x + x) / f, (roi.y + y) / f), tf, d);
    return Eigen::Vector3f(d[0], d[1], d[2]);
  }
  void keep_whole(const cv::Mat& mask, int depth);
  bool two_means(const std::vector<Eigen::Vector3f>& D, Eigen::Vector3f& c1, Eigen::Vector3f& c2, std::size_t& n1) const;
  bool only_at_the_rim(const std::vector<Eigen::Vector3f>& D, const std::vector<cv::Point>& at, const Eigen::Vector3f& c1,
                       const Eigen::Vector3f& c2);
  void split(const cv::Mat& mask, int depth);
  void join_shaded_sides(const cv::Mat& mask, std::vector<cv::Mat>& pieces) const;
};

void ColourSplit::keep_whole(const cv::Mat& mask, int depth) {
  // Blobs merged at the coarse level may still be apart at full resolution:
  // every sizeable outline is an object of its own.
  // (Below an object's size, a piece of a colour split is kept as evidence:
  // a crescent of a disc between two shakers lying on it.)
  auto contours = sizeable_contours(mask, roi.tl(), depth > 0 ? std::min(kEvidenceArea, min_area) : min_area);
  // A blob that stays one part is never compared by colour: skip measuring it.
  const bool measure = depth > 0 || contours.size() > 1;
  for (auto& c : contours) {
    if (!measure) {
      out.push_back({std::move(c), Eigen::Vector3f::Zero(), false});
      continue;
    }
    const bool evidence_only = cv::contourArea(c) < min_area;
    cv::Mat own = cv::Mat::zeros(mask.size(), CV_8U);
    cv::drawContours(own, std::vector<std::vector<cv::Point>>{c}, 0, cv::Scalar(255), cv::FILLED, cv::LINE_8, cv::noArray(),
                     INT_MAX, -roi.tl());
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    int n = 0;
    for (int y = 0; y < own.rows; y += 2)
      for (int x = 0; x < own.cols; x += 2)
        if (own.at<std::uint8_t>(y, x) && mask.at<std::uint8_t>(y, x)) {
          sum += dir_at(x, y);
          ++n;
        }
    out.push_back({std::move(c), n ? Eigen::Vector3f(sum / static_cast<float>(n)) : sum, n > 0, evidence_only});
  }
}

// 2-means of the colours, started from the halves either side of the mean
// along their main axis; false when they are one colour.
bool ColourSplit::two_means(const std::vector<Eigen::Vector3f>& D, Eigen::Vector3f& c1, Eigen::Vector3f& c2, std::size_t& n1) const {
  // Start from the halves either side of the mean along the colours' main
  // axis: between two colours that axis joins them, whatever a few mixed
  // pixels on the seams do (a farthest-pixel start can seed on one of those
  // and leave the second colour unsplit).
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();
  for (const auto& v : D) mean += v;
  mean /= static_cast<float>(D.size());
  Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
  for (const auto& v : D) cov += (v - mean) * (v - mean).transpose();
  // Two colours kColourStep apart, the smaller a share p >= 1/50 of the
  // samples, spread the colours by at least p (1 - p) kColourStep^2 (the
  // between-cluster part of the total variance): a single colour, the common
  // case, needs no 2-means.
  const float least_spread = (1.f / 50) * (49.f / 50) * kColourStep * kColourStep;
  if (cov.trace() / static_cast<float>(D.size()) < 0.99f * least_spread) return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eig(cov);
  const Eigen::Vector3f axis = eig.eigenvectors().col(2);
  c1 = Eigen::Vector3f::Zero(), c2 = Eigen::Vector3f::Zero();
  std::size_t below = 0;
  for (const auto& v : D)
    if (axis.dot(v - mean) < 0) {
      c1 += v;
      ++below;
    } else {
      c2 += v;
    }
  if (below == 0 || below == D.size()) return false;
  c1 /= static_cast<float>(below);
  c2 /= static_cast<float>(D.size() - below);
  n1 = 0;
  for (int it = 0; it < 10; ++it) {
    Eigen::Vector3f s1 = Eigen::Vector3f::Zero(), s2 = Eigen::Vector3f::Zero();
    n1 = 0;
    for (const auto& v : D) {
      if ((v - c1).squaredNorm() <= (v - c2).squaredNorm()) {
        s1 += v;
        ++n1;
      } else {
        s2 += v;
      }
    }
    if (n1 == 0 || n1 == D.size()) break;
    c1 = s1 / static_cast<float>(n1);
    c2 = s2 / static_cast<float>(D.size() - n1);
  }
  const std::size_t smaller = std::min(n1, D.size() - n1);
  return (c1 - c2).norm() > kColourStep && smaller >= std::max<std::size_t>(kMinSamples, D.size() / 50);
}


// The pixels at an object's edge mix its colour with the table's: a paler
// copy of it, as far from it as another object's colour may be (a brown
// box beside an orange ellipse). Only where they lie tells them apart: a
// colour found only along the blob's edge is the edge of the other.
bool ColourSplit::only_at_the_rim(const std::vector<Eigen::Vector3f>& D, const std::vector<cv::Point>& at, const Eigen::Vector3f& c1,
                                  const Eigen::Vector3f& c2) {
  if (table_dist.empty()) cv::distanceTransform(blob, table_dist, cv::DIST_L2, 3);
  const bool first_paler = c1.norm() < c2.norm();
  std::vector<float> paler;
  for (std::size_t i = 0; i < D.size(); ++i)
    if (((D[i] - c1).squaredNorm() <= (D[i] - c2).squaredNorm()) == first_paler) paler.push_back(table_dist.at<float>(at[i]));
  if (paler.empty()) return false;
  const auto mid = paler.begin() + static_cast<std::ptrdiff_t>(paler.size() / 2);
  std::nth_element(paler.begin(), mid, paler.end());
  return *mid <= kRimWidth;
}

void ColourSplit::split(const cv::Mat& mask, int depth) {
  if (depth >= kMaxDepth) return keep_whole(mask, depth);
  // Colours d of every third pixel in each direction.
  std::vector<Eigen::Vector3f> D;
  std::vector<cv::Point> at;  // where each sample lies
  for (int y = 1; y < mask.rows; y += 3)
    for (int x = 1; x < mask.cols; x += 3) {
      if (!mask.at<std::uint8_t>(y, x)) continue;
      D.push_back(dir_at(x, y));
      at.emplace_back(x, y);
    }
  if (D.size() < 40) return keep_whole(mask, depth);
  Eigen::Vector3f c1, c2;
  std::size_t n1 = 0;
  if (!two_means(D, c1, c2, n1) || only_at_the_rim(D, at, c1, c2)) return keep_whole(mask, depth);
  cv::Mat m1 = cv::Mat::zeros(mask.size(), CV_8U), m2 = m1.clone();
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x) {
      if (!mask.at<std::uint8_t>(y, x)) continue;
      const Eigen::Vector3f v = dir_at(x, y);
      ((v - c1).squaredNorm() <= (v - c2).squaredNorm() ? m1 : m2).at<std::uint8_t>(y, x) = 255;
    }
  // Pixels on the seam between two objects mix both colours: open them away,
  // then treat every sizeable component of each side on its own (one colour
  // may be two objects that the other one separates).
  const cv::Mat k3 = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  std::vector<cv::Mat> pieces;
  for (cv::Mat* m : {&m1, &m2}) {
    cv::morphologyEx(*m, *m, cv::MORPH_OPEN, k3);
    cv::Mat lab, st, cen;
    const int k = cv::connectedComponentsWithStats(*m, lab, st, cen, 8, CV_32S);
    for (int i = 1; i < k; ++i)
      if (st.at<int>(i, cv::CC_STAT_AREA) >= 80) pieces.push_back(lab == i);
  }
  if (pieces.size() < 2) return keep_whole(mask, depth);
  join_shaded_sides(mask, pieces);
  if (pieces.size() < 2) return keep_whole(mask, depth);
  for (const cv::Mat& piece : pieces) split(piece, depth + 1);
}

// A side face split off by colour goes back to its object (side_faces.hpp).
void ColourSplit::join_shaded_sides(const cv::Mat& mask, std::vector<cv::Mat>& pieces) const {
  std::vector<PieceLook> looks;
  for (const cv::Mat& piece : pieces)
    looks.push_back(look_of(piece, [this](int x, int y) { return Eigen::Vector3f(dir_at(x, y) + Eigen::Vector3f::Ones()); }));
  join_side_faces(pieces, looks, mask);
  pieces.erase(std::remove_if(pieces.begin(), pieces.end(), [](const cv::Mat& m) { return m.empty(); }), pieces.end());
}

void split_by_colour(const cv::Mat& bgr, const TableModel& table, int f, const Thresholds& tf, const cv::Rect& roi,
                     const cv::Mat& mask, const cv::Mat& blob, cv::Mat& table_dist, int depth, double min_area,
                     std::vector<Part>& out) {
  ColourSplit{bgr, table, f, tf, roi, blob, table_dist, min_area, out}.split(mask, depth);
}

}  // namespace

Box min_area_box(const std::vector<cv::Point2f>& points) { return to_box(cv::minAreaRect(points), 0); }

namespace {

/// Stage 1: every f-th pixel (no averaging: the noise stays that of the full
/// image, so one set of thresholds serves both stages).
cv::Mat coarse_samples(const cv::Mat& bgr, int f) {
  cv::Mat coarse(bgr.rows / f, bgr.cols / f, CV_8UC3);
  for (int y = 0; y < coarse.rows; ++y) {
    const auto* src = bgr.ptr<std::uint8_t>(y * f + f / 2);
    auto* dst = coarse.ptr<std::uint8_t>(y);
    for (int x = 0; x < coarse.cols; ++x)
      for (int c = 0; c < 3; ++c) dst[3 * x + c] = src[3 * (x * f + f / 2) + c];
  }
  return coarse;
}

/// Stage 2's result: the coarse pixels unlike the table, in 8-connected blobs.
struct Blobs {
  cv::Mat score, labels, stats;
  int count = 0;  ///< labels 1..count-1 are blobs
};

Blobs detect_blobs(const cv::Mat& coarse, const TableModel& table, const Thresholds& t, const cv::Mat& region_cells) {
  Blobs b;
  cv::Mat mask(coarse.rows, coarse.cols, CV_8U);
  b.score.create(coarse.rows, coarse.cols, CV_32F);
  for (int y = 0; y < coarse.rows; ++y) {
    const auto* px = coarse.ptr<std::uint8_t>(y);
    auto* out = mask.ptr<std::uint8_t>(y);
    auto* sc = b.score.ptr<float>(y);
    for (int x = 0; x < coarse.cols; ++x) {
      sc[x] = score2(px + 3 * x, table.at(x, y), t);
      out[x] = sc[x] >= 1.f && (region_cells.empty() || region_cells.at<std::uint8_t>(y, x)) ? 255 : 0;
    }
  }
  cv::Mat centroids;
  b.count = cv::connectedComponentsWithStats(mask, b.labels, b.stats, centroids, 8, CV_32S);
  return b;
}

/// The faint-object stage's parameters: above the colour test's bright
/// threshold `tb` a region is the colour test's.
detail::DimObjectParams faint_params(const ModellerParams& p, double tb) {
  detail::DimObjectParams d{p.dark_threshold, p.min_area_px};
  d.faint_ceiling = tb;
  return d;
}

/// Whether the colour test found a blob an object's size.
bool any_sizeable(const Blobs& blobs, int f, double min_area_px) {
  for (int c = 1; c < blobs.count; ++c)
    if (blobs.stats.at<int>(c, cv::CC_STAT_AREA) * f * f >= min_area_px) return true;
  return false;
}

/// The coarse cells the colour test found, or a dim object covers.
cv::Mat found_cells(const Blobs& blobs, const std::vector<detail::DimObject>& dims, int f) {
  cv::Mat found = blobs.labels > 0;
  for (const detail::DimObject& d : dims)
    for (int y = d.roi.y / f; y * f < d.roi.y + d.roi.height && y < found.rows; ++y)
      for (int x = d.roi.x / f; x * f < d.roi.x + d.roi.width && x < found.cols; ++x) {
        const cv::Rect cell = cv::Rect(x * f, y * f, f, f) & d.roi;
        if (cv::countNonZero(d.mask(cell - d.roi.tl())) > 0) found.at<std::uint8_t>(y, x) = 255;
      }
  return found;
}

/// Stage 3: blob `c`'s outline at full resolution, inside `roi` (the blob's
/// cells and one around). Only where it matters: cells on the blob's
/// boundary are scored pixel by pixel, cells wholly inside or outside are
/// filled. The outline is cut at half the object's contrast (scores are
/// squared: a quarter).
cv::Mat blob_mask(const cv::Mat& bgr, const TableModel& table, const Thresholds& tf, const Blobs& blobs, int c, int f,
                  double min_area, cv::Rect& roi, float& full) {
  const int cols = blobs.labels.cols, rows = blobs.labels.rows;
  const int left = blobs.stats.at<int>(c, cv::CC_STAT_LEFT), top = blobs.stats.at<int>(c, cv::CC_STAT_TOP);
  const int cx0 = std::max(0, left - 1), cy0 = std::max(0, top - 1);
  const int cx1 = std::min(cols - 1, left + blobs.stats.at<int>(c, cv::CC_STAT_WIDTH));
  const int cy1 = std::min(rows - 1, top + blobs.stats.at<int>(c, cv::CC_STAT_HEIGHT));
  const auto own = [&](int x, int y) { return x >= 0 && y >= 0 && x < cols && y < rows && blobs.labels.at<int>(y, x) == c; };
  std::vector<float> scores;
  for (int y = cy0; y <= cy1; ++y)
    for (int x = cx0; x <= cx1; ++x)
      if (own(x, y)) scores.push_back(blobs.score.at<float>(y, x));
  const auto mid = scores.begin() + static_cast<std::ptrdiff_t>(scores.size() * 3 / 5);
  std::nth_element(scores.begin(), mid, scores.end());
  const float cut = std::max(1.f, *mid * 0.25f);
  full = *mid;
  roi = cv::Rect(cx0 * f, cy0 * f, (cx1 - cx0 + 1) * f, (cy1 - cy0 + 1) * f) & cv::Rect(0, 0, bgr.cols, bgr.rows);
  cv::Mat mask = cv::Mat::zeros(roi.size(), CV_8U);
  // Pixels unlike the table but under the cut: the blob's soft rim, or an
  // object of low contrast (a black shaker beside a bright box) lying in a
  // pile whose cut the bright one set.
  cv::Mat weak = cv::Mat::zeros(roi.size(), CV_8U);
  const auto score_at = [&](int xx, int yy, const float* inv) {  // roi coordinates
    return score2(bgr.ptr<std::uint8_t>(roi.y + yy) + 3 * (roi.x + xx), inv, tf);
  };
  for (int y = cy0; y <= cy1; ++y)
    for (int x = cx0; x <= cx1; ++x) {
      const bool o = own(x, y);
      bool boundary = false;
      for (int dy = -1; dy <= 1 && !boundary; ++dy)
        for (int dx = -1; dx <= 1 && !boundary; ++dx) boundary = own(x + dx, y + dy) != o;
      const cv::Rect block = cv::Rect(x * f - roi.x, y * f - roi.y, f, f) & cv::Rect(0, 0, roi.width, roi.height);
      const float* inv = table.at(x, y);
      if (!boundary && o) {
        // A gap narrower than a cell (two objects side by side) can hide
        // between the coarse samples: probe the cell's rim before filling it.
        // With the cell's centre (the coarse sample) the corners catch any
        // gap wider than half a cell.
        const int e = f - 1;
        const int probe[4][2] = {{0, 0}, {e, 0}, {0, e}, {e, e}};
        for (const auto& q : probe)
          if (score_at(block.x + std::min(q[0], block.width - 1), block.y + std::min(q[1], block.height - 1), inv) < cut) {
            boundary = true;
            break;
          }
      }
      if (!boundary) {
        if (o)
          for (int yy = block.y; yy < block.y + block.height; ++yy)
            std::memset(mask.ptr<std::uint8_t>(yy) + block.x, 255, static_cast<std::size_t>(block.width));
        continue;
      }
      for (int yy = block.y; yy < block.y + block.height; ++yy) {
        auto* out = mask.ptr<std::uint8_t>(yy);
        auto* low = weak.ptr<std::uint8_t>(yy);
        for (int xx = block.x; xx < block.x + block.width; ++xx) {
          const float sc = score_at(xx, yy, inv);
          out[xx] = sc >= cut ? 255 : 0;
          low[xx] = sc >= 1.f && sc < cut ? 255 : 0;
        }
      }
    }
  if (cut > 1.f) {
    // The rim is a few pixels wide and opens away; what stays and is the size
    // of an object is one, cut at the detection threshold (where its own
    // half-contrast cut would be too).
    // (The opening's erosion alone: a lone object's rim leaves nothing, and
    // the labelling is skipped.)
    const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5));
    cv::erode(weak, weak, disc);
    if (cv::countNonZero(weak) > 0) {
      cv::dilate(weak, weak, disc);
      cv::Mat lab, st, cen;
      const int k = cv::connectedComponentsWithStats(weak, lab, st, cen, 8, CV_32S);
      for (int i = 1; i < k; ++i)
        if (st.at<int>(i, cv::CC_STAT_AREA) >= min_area) mask.setTo(255, lab == i);
    }
  }
  return mask;
}

/// Stage 5: of several objects in one blob, the one on top. For each pair of
/// neighbouring parts the evidence that j lies on i adds up from:
///  * the gap: i's colour shows in several pieces and j lies across the gap
///    (it borders i and another part of i's colour, also a piece too small
///    to be an object: table seed 6, a crescent of a rattle's disc between
///    two shakers) -- an object cut in two;
///    pieces of one colour that nothing lies between, or with the table
///    showing in most of what lies between them, are separate objects;
///  * the seam's ends: i turns away where their seam ends, j runs on
///    (T-junctions; radians);
///  * the seam's bulge: j's outline is convex along the seam (px / 2).
/// Each cue counts for one order of the pair and against the other, so the
/// evidence that j lies on i is minus that i lies on j: a sliver of i wedged
/// between j and a second object often bulges like a top object, and the gap
/// that j bridges outweighs it (table seed 29 of the tidy-up: an ellipse
/// under a brown box taken for the top).
/// The top part is the one with the least evidence that anything lies on it;
/// ties go to the more solid part.
std::size_t uppermost_part(const std::vector<Part>& parts, const cv::Rect& roi, bool seam_rule) {
  const std::size_t n = parts.size();
  if (n < 2) return 0;
  std::vector<cv::Mat> near(n);
  const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5));
  for (std::size_t i = 0; i < n; ++i) {
    near[i] = cv::Mat::zeros(roi.size(), CV_8U);
    cv::drawContours(near[i], std::vector<std::vector<cv::Point>>{parts[i].contour}, 0, cv::Scalar(255), cv::FILLED,
                     cv::LINE_8, cv::noArray(), INT_MAX, -roi.tl());
    cv::dilate(near[i], near[i], disc);
  }
  std::vector<std::vector<bool>> touch(n, std::vector<bool>(n, false));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) touch[i][j] = touch[j][i] = cv::countNonZero(near[i] & near[j]) >= 12;
  const auto same_colour = [&](std::size_t a, std::size_t b) {
    return parts[a].coloured && parts[b].coloured && (parts[a].colour - parts[b].colour).norm() <= kColourStep;
  };
  // Two pieces of one colour are one object cut in two only where what
  // lies between them is covered: the table shows in at most half of their
  // convex hull beyond the pieces themselves (two brown boxes either side of
  // a rattle's disc, table seed 34 of the tidy-up, leave 68 % table there; a
  // box cut by a shaker lying across it, none).
  std::vector<cv::Mat> filled;  // each part's pixels, drawn when first asked
  cv::Mat blob;
  std::vector<std::vector<int>> cut_in_two(n, std::vector<int>(n, -1));  // -1: not yet asked
  const auto one_object = [&](std::size_t a, std::size_t b) {
    int& known = cut_in_two[std::min(a, b)][std::max(a, b)];
    if (known < 0) {
      if (filled.empty()) {
        filled.resize(n);
        blob = cv::Mat::zeros(roi.size(), CV_8U);
        for (std::size_t i = 0; i < n; ++i) {
          filled[i] = cv::Mat::zeros(roi.size(), CV_8U);
          cv::drawContours(filled[i], std::vector<std::vector<cv::Point>>{parts[i].contour}, 0, cv::Scalar(255),
                           cv::FILLED, cv::LINE_8, cv::noArray(), INT_MAX, -roi.tl());
          blob |= filled[i];
        }
      }
      std::vector<cv::Point> both = parts[a].contour, hull;
      both.insert(both.end(), parts[b].contour.begin(), parts[b].contour.end());
      cv::convexHull(both, hull);
      cv::Mat between = cv::Mat::zeros(roi.size(), CV_8U);
      for (cv::Point& q : hull) q -= roi.tl();
      cv::fillConvexPoly(between, hull, cv::Scalar(255));
      between &= ~(filled[a] | filled[b]);
      const int all = cv::countNonZero(between);
      const int table = cv::countNonZero(between & ~blob);
      known = all == 0 || 2 * table <= all;
    }
    return known == 1;
  };
  std::vector<double> under(n, 0.0);  // the strongest evidence that something lies on i
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j || !touch[i][j] || same_colour(i, j)) continue;  // one colour: a break, not a seam
      if (parts[i].evidence_only || parts[j].evidence_only) continue;
      double e = 0;
      for (std::size_t k = 0; k < n; ++k) {
        if (k == i || k == j) continue;
        if (same_colour(i, k) && touch[j][k] && one_object(i, k)) e += 3;
        if (same_colour(j, k) && touch[i][k] && one_object(j, k)) e -= 3;
      }
      if (seam_rule) {
        const Seam sij = seam_of(parts[i].contour, near[j], roi.tl()), sji = seam_of(parts[j].contour, near[i], roi.tl());
        e += seam_end_turn(parts[i].contour, sij) - seam_end_turn(parts[j].contour, sji);
        e += 0.25 * std::clamp(seam_bulge(parts[j].contour, sji) - seam_bulge(parts[i].contour, sij), -5.0, 5.0);
      }
      under[i] = std::max(under[i], e);
    }
  std::size_t uppermost = n;
  const auto rank = [&](std::size_t i) { return -under[i] + 0.1 * solidity(parts[i].contour); };
  for (std::size_t i = 0; i < n; ++i)
    if (!parts[i].evidence_only && (uppermost == n || rank(i) > rank(uppermost))) uppermost = i;
  return uppermost;
}

/// The coarse cells whose sample pixel lies in the table region (empty
/// without one). Throws on a region that does not match the image.
/// A small blob whose cells lie mostly on a larger dim object is part of
/// it: a steel object's highlight, bright enough for the colour test.
bool inside_dim_object(const Blobs& blobs, int c, int f, const std::vector<detail::DimObject>& dims) {
  double largest = 0;
  for (const detail::DimObject& d : dims) largest = std::max(largest, static_cast<double>(cv::countNonZero(d.mask)));
  if (blobs.stats.at<int>(c, cv::CC_STAT_AREA) * f * f * 4 > largest) return false;
  int on = 0, all = 0;
  const int x0 = blobs.stats.at<int>(c, cv::CC_STAT_LEFT), y0 = blobs.stats.at<int>(c, cv::CC_STAT_TOP);
  for (int y = y0; y < y0 + blobs.stats.at<int>(c, cv::CC_STAT_HEIGHT); ++y)
    for (int x = x0; x < x0 + blobs.stats.at<int>(c, cv::CC_STAT_WIDTH); ++x) {
      if (blobs.labels.at<int>(y, x) != c) continue;
      ++all;
      const cv::Point px(x * f + f / 2, y * f + f / 2);
      for (const detail::DimObject& d : dims) {
        if (!d.roi.contains(px)) continue;
        // Near the object: its mask grown by a cell (the highlight's own pixels are bright, not dim).
        const cv::Rect around = cv::Rect(px.x - d.roi.x - f, px.y - d.roi.y - f, 2 * f + 1, 2 * f + 1) &
                                cv::Rect(0, 0, d.roi.width, d.roi.height);
        if (cv::countNonZero(d.mask(around)) > 0) {
          ++on;
          break;
        }
      }
    }
  return 2 * on > all;
}

/// A dim region that touches an object is part of it -- the grey side face
/// of a white box (a steel object lying against a coloured one is split from
/// it again by colour, Stage 4) -- unless the object holds most of the
/// region's surroundings: then it is table, shaded, between the object's
/// parts (a comb's teeth), or the object is darker than it (then it is the
/// shadow a black object casts, partly edged by the object's own step).
/// Either way it is no object of its own. `mask` and `roi` grow to hold what
/// joins.
void absorb_dim_neighbours(const std::vector<detail::DimObject>& dims, std::vector<bool>& absorbed, cv::Mat& mask, cv::Rect& roi,
                           const cv::Mat& bgr, const TableModel& table, int f) {
  float own = NAN;  // the object's brightness, measured when a dim region first touches it
  const cv::Mat k5 = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5));
  for (std::size_t i = 0; i < dims.size(); ++i) {
    const detail::DimObject& d = dims[i];
    const cv::Rect common = d.roi & roi;
    if (absorbed[i] || common.empty()) continue;
    cv::Mat reach;
    cv::dilate(d.mask(common - d.roi.tl()), reach, k5);
    const cv::Mat touching = reach & mask(common - roi.tl());
    if (cv::countNonZero(touching) == 0) continue;
    absorbed[i] = true;
    if (std::isnan(own)) own = detail::mean_brightness(bgr, table, f, roi, mask);
    if (own < d.brightness) continue;
    cv::Mat ring;
    cv::dilate(d.mask, ring, k5);
    ring &= ~d.mask;
    if (2 * cv::countNonZero(touching & ring(common - d.roi.tl())) > cv::countNonZero(ring)) continue;
    const cv::Rect both = roi | d.roi;
    cv::Mat grown = cv::Mat::zeros(both.size(), CV_8U);
    mask.copyTo(grown(roi - both.tl()));
    grown(d.roi - both.tl()) |= d.mask;
    mask = grown;
    roi = both;
  }
}

/// The colour relative to the table at a pixel of a frame whose corner is `origin`.
auto relative_colour(const cv::Mat& bgr, const TableModel& table, int f, cv::Point origin) {
  return [&bgr, &table, f, origin](int x, int y) {
    const std::uint8_t* px = bgr.ptr<std::uint8_t>(origin.y + y) + 3 * (origin.x + x);
    const float* inv = table.at((origin.x + x) / f, (origin.y + y) / f);
    return Eigen::Vector3f(px[0] * inv[0], px[1] * inv[1], px[2] * inv[2]);
  };
}

/// A side face found as a blob of its own (its coarse cells apart from its
/// top's) goes back to its object, as one split off by colour does.
void join_side_models(std::vector<ObjectModel>& models, const cv::Mat& bgr, const TableModel& table, int f, const Camera& cam,
                      const cv::Mat& region) {
  // Only a strip can be a side face: twice its area over its perimeter is its width.
  const auto thin = [](const ObjectModel& m) {
    return 2 * m.area_px / std::max(1.0, cv::arcLength(m.contour, true)) <= 2 * detail::kSideWidth + 2;
  };
  if (models.size() < 2 || std::none_of(models.begin(), models.end(), thin)) return;
  cv::Rect frame;
  for (const ObjectModel& m : models) frame |= cv::boundingRect(m.contour);
  frame = cv::Rect(frame.x - 3, frame.y - 3, frame.width + 6, frame.height + 6) & cv::Rect(0, 0, bgr.cols, bgr.rows);
  std::vector<cv::Mat> pieces;
  std::vector<PieceLook> looks;
  for (const ObjectModel& m : models) {
    pieces.push_back(cv::Mat::zeros(frame.size(), CV_8U));
    cv::drawContours(pieces.back(), std::vector<std::vector<cv::Point>>{m.contour}, 0, cv::Scalar(255), cv::FILLED, cv::LINE_8,
                     cv::noArray(), INT_MAX, -frame.tl());
    looks.push_back(look_of(pieces.back(), relative_colour(bgr, table, f, frame.tl())));
  }
  if (!join_side_faces(pieces, looks, {})) return;
  std::vector<ObjectModel> kept;
  for (std::size_t i = 0; i < models.size(); ++i) {
    if (pieces[i].empty()) continue;
    auto contours = sizeable_contours(pieces[i], frame.tl(), 0);
    if (contours.empty()) continue;
    const bool occluded = models[i].occluded;
    kept.push_back(make_model(std::move(contours.front()), cam, bgr.cols, bgr.rows, region));
    kept.back().occluded = occluded;
  }
  models = std::move(kept);
}

/// A raised top is seen at its height; its side faces, the walls above its
/// footprint's edge, are no objects of their own (raised_tops.hpp).
void raise_tops(std::vector<ObjectModel>& models, const cv::Mat& bgr, const TableModel& table, int f, const Camera& cam,
                const cv::Mat& region, double max_height_mm) {
  std::vector<detail::RaisedTop> raised =
      detail::find_raised_tops(models, {relative_colour(bgr, table, f, {0, 0}), static_cast<float>(table.sigma_m_coarse)}, bgr, cam,
                               max_height_mm);
  if (raised.empty()) return;
  std::vector<bool> gone(models.size(), false);
  for (detail::RaisedTop& r : raised) {
    if (!r.top_outline.empty()) models[r.top].contour = std::move(r.top_outline);
    // (make_model leaves it unoccluded: a raised top lies under nothing but its own side faces.)
    models[r.top] = make_model(std::move(models[r.top].contour), cam.for_plane(r.height_mm), bgr.cols, bgr.rows, region);
    models[r.top].height_mm = r.height_mm;
    for (const std::size_t s : r.sides) gone[s] = true;
  }
  std::vector<ObjectModel> kept;
  for (std::size_t i = 0; i < models.size(); ++i)
    if (!gone[i]) kept.push_back(std::move(models[i]));
  models = std::move(kept);
}

cv::Mat table_cells(const cv::Mat& region, cv::Size image, int f, cv::Size cells) {
  if (region.empty()) return {};
  if (region.size() != image || region.type() != CV_8U)
    throw std::invalid_argument(fmt::format("the table region is {} x {} px, the image {} x {}", region.cols, region.rows, image.width,
                                            image.height));
  cv::Mat c(cells, CV_8U);
  for (int y = 0; y < cells.height; ++y)
    for (int x = 0; x < cells.width; ++x) c.at<std::uint8_t>(y, x) = region.at<std::uint8_t>(y * f + f / 2, x * f + f / 2) ? 255 : 0;
  if (cv::countNonZero(c) < kMinTableCells)
    throw std::invalid_argument(fmt::format("the table region holds {} detection cells of {} px; the table's colour needs at least {}",
                                            cv::countNonZero(c), f, kMinTableCells));
  return c;
}

}  // namespace

std::vector<ObjectModel> model_objects(const cv::Mat& image, const Camera& cam, const ModellerParams& p) {
  if (image.type() != CV_8UC3) throw std::invalid_argument("image: the modeller takes 8-bit BGR images (3 channels)");
  check_image_size(image.cols, image.rows, "the image");
  const int W = image.cols, H = image.rows, f = std::max(1, p.coarse_factor);
  if (W / f < 4 || H / f < 4)  // the table's field is fitted to the border ring of the detection cells
    throw std::invalid_argument(fmt::format("the image is {} x {} px, too small for detection cells of {} px", W, H, f));
  cv::Mat smoothed;
  const cv::Mat& bgr = p.smooth_noise ? detail::smooth_if_noisy(image, f, p.table_region, smoothed) : image;
  const cv::Mat coarse = coarse_samples(bgr, f);
  const cv::Mat region_cells = table_cells(p.table_region, bgr.size(), f, coarse.size());
  const TableModel table = fit_table(coarse, f, W, H, region_cells);
  const double te = std::max(p.chroma_threshold, 6 * table.sigma_e_coarse),
               tb = std::max(p.bright_threshold, 6 * table.sigma_m_coarse);
  const Thresholds t{static_cast<float>(1 / (te * te)), static_cast<float>(1 / (p.dark_threshold * p.dark_threshold)),
                     static_cast<float>(1 / (tb * tb))};
  const Blobs blobs = detect_blobs(coarse, table, t, region_cells);
  std::vector<detail::DimObject> dims;
  if (p.find_dim_objects)
    dims = detail::find_dim_objects(bgr, coarse, table, f, blobs.labels > 0, region_cells, {p.dark_threshold, p.min_area_px});
  using Faint = ModellerParams::FaintObjects;
  const bool nothing_found = dims.empty() && !any_sizeable(blobs, f, p.min_area_px);
  if (p.faint_objects == Faint::always || (p.faint_objects == Faint::when_nothing_found && nothing_found)) {
    std::vector<detail::DimObject> faint =
        detail::find_faint_objects(bgr, coarse, table, f, found_cells(blobs, dims, f), region_cells, faint_params(p, tb));
    std::move(faint.begin(), faint.end(), std::back_inserter(dims));
  }
  std::vector<ObjectModel> models;
  // Larger blobs first: a blob a thin part joins to a larger one is modelled with it.
  std::vector<int> order;
  for (int c = 1; c < blobs.count; ++c)
    if (blobs.stats.at<int>(c, cv::CC_STAT_AREA) * f * f >= p.min_area_px) order.push_back(c);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return blobs.stats.at<int>(a, cv::CC_STAT_AREA) > blobs.stats.at<int>(b, cv::CC_STAT_AREA);
  });
  std::vector<bool> joined(static_cast<std::size_t>(blobs.count), false), absorbed(dims.size(), false);
  for (const int c : order) {
    if (joined[static_cast<std::size_t>(c)] || inside_dim_object(blobs, c, f, dims)) continue;
    cv::Rect roi;
    float full = 0;  // the object's score at full coverage
    cv::Mat mask = blob_mask(bgr, table, t, blobs, c, f, p.min_area_px, roi, full);
    if (p.follow_thin_parts) {
      std::vector<bool> foreign(static_cast<std::size_t>(blobs.count), false), now(foreign.size(), false);
      for (const int o : order) foreign[static_cast<std::size_t>(o)] = o != c;
      detail::follow_thin_parts(bgr, table, t, f, blobs.labels, blobs.stats, foreign, full, mask, roi, now);
      for (std::size_t o = 0; o < now.size(); ++o) joined[o] = joined[o] || now[o];
    }
    absorb_dim_neighbours(dims, absorbed, mask, roi, bgr, table, f);
    if (!p.table_region.empty()) mask &= p.table_region(roi);
    // Stage 4: one blob may be several objects of different colours.
    std::vector<Part> parts;
    if (p.split_overlaps) {
      cv::Mat table_dist;  // filled when first needed
      split_by_colour(bgr, table, f, t, roi, mask, mask, table_dist, 0, p.min_area_px, parts);
    } else {
      for (auto& contour : sizeable_contours(mask, roi.tl(), p.min_area_px)) parts.push_back({std::move(contour), Eigen::Vector3f::Zero(), false});
    }
    const std::size_t uppermost = uppermost_part(parts, roi, p.seam_rule);
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (parts[i].evidence_only) continue;
      models.push_back(make_model(std::move(parts[i].contour), cam, W, H, p.table_region));
      models.back().occluded = i != uppermost;
    }
  }
  for (std::size_t i = 0; i < dims.size(); ++i) {
    detail::DimObject& d = dims[i];
    if (absorbed[i]) continue;
    if (!p.table_region.empty()) d.mask &= p.table_region(d.roi);
    for (auto& contour : sizeable_contours(d.mask, d.roi.tl(), p.min_area_px))
      models.push_back(make_model(std::move(contour), cam, W, H, p.table_region));
  }
  join_side_models(models, bgr, table, f, cam, p.table_region);
  if (p.estimate_heights) raise_tops(models, bgr, table, f, cam, p.table_region, p.max_height_mm);
  for (ObjectModel& m : models) m.confidence = detail::outline_confidence(m.contour, bgr, table, f);
  std::stable_sort(models.begin(), models.end(), [](const ObjectModel& a, const ObjectModel& b) {
    if (a.occluded != b.occluded) return !a.occluded;
    return a.area_px > b.area_px;
  });
  return models;
}

}  // namespace graspack::vision
