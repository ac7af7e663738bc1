#include "fitted_outline.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace graspack::grasp::detail {
namespace {

/// A line fitted to a stretch of the contour: through c along unit d; the
/// farthest any of its pixels lies from it, and which pixel (offset into
/// the stretch) lies farthest from the stretch's chord.
struct Fit {
  cv::Point2d c, d;
  double worst = 0;
  std::size_t split = 0;
};

Fit fit_stretch(const std::vector<cv::Point>& contour, std::size_t first, std::size_t count) {
  const std::size_t m = contour.size();
  const auto at = [&](std::size_t k) { return cv::Point2d(contour[(first + k) % m]); };
  const cv::Point2d a = at(0), b = at(count - 1);
  Fit f{(a + b) * 0.5, b - a};
  const double len = std::hypot(f.d.x, f.d.y);
  f.d = len > 0 ? f.d / len : cv::Point2d(1, 0);
  const cv::Point2d chord = f.d;
  if (count >= 4) {
    cv::Point2d mean(0, 0);
    for (std::size_t k = 0; k < count; ++k) mean += at(k);
    mean /= static_cast<double>(count);
    double xx = 0, xy = 0, yy = 0;
    for (std::size_t k = 0; k < count; ++k) {
      const cv::Point2d q = at(k) - mean;
      xx += q.x * q.x, xy += q.x * q.y, yy += q.y * q.y;
    }
    const double phi = 0.5 * std::atan2(2 * xy, xx - yy);
    cv::Point2d fd(std::cos(phi), std::sin(phi));
    if (fd.dot(f.d) < 0) fd = -fd;
    if (fd.dot(f.d) > std::cos(20 * CV_PI / 180)) f = {mean, fd};  // a fit that turns far from the chord: keep the chord
  }
  double farthest = -1;
  for (std::size_t k = 1; k + 1 < count; ++k) {
    const cv::Point2d q = at(k);
    f.worst = std::max(f.worst, std::fabs((q - f.c).cross(f.d)));
    const double off = std::fabs((q - a).cross(chord));
    if (off > farthest) farthest = off, f.split = k;
  }
  return f;
}

/// The stretches' first pixels (contour indices, in order): Douglas-Peucker's
/// vertices, each stretch split at its farthest pixel while its line strays
/// more than fit_px from its pixels.
std::vector<std::size_t> stretch_starts(const std::vector<cv::Point>& contour, const OutlineFit& o) {
  std::vector<cv::Point> dp;
  cv::approxPolyDP(contour, dp, o.eps_px, true);
  const std::size_t m = contour.size();
  std::vector<std::size_t> starts;
  std::size_t j = 0;
  for (const cv::Point& v : dp) {  // the simplified vertices are contour points, in the contour's order
    std::size_t tries = 0;
    while (contour[j % m] != v && tries++ < m) ++j;
    starts.push_back(j % m);
  }
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    std::vector<std::pair<std::size_t, std::size_t>> todo = {{starts[i], (starts[(i + 1) % starts.size()] + m - starts[i]) % m + 1}};
    std::vector<std::size_t> found;
    while (!todo.empty()) {
      const auto [first, count] = todo.back();
      todo.pop_back();
      const Fit f = count >= 6 ? fit_stretch(contour, first, count) : Fit{};
      if (count >= 6 && f.worst > o.fit_px && f.split >= 2 && f.split + 3 <= count) {
        todo.emplace_back((first + f.split) % m, count - f.split);
        todo.emplace_back(first, f.split + 1);
      } else {
        found.push_back(first);
      }
    }
    out.insert(out.end(), found.begin(), found.end());
  }
  return out;
}

}  // namespace

std::vector<cv::Point2d> fitted_outline(const std::vector<cv::Point>& contour, const OutlineFit& o) {
  const std::vector<std::size_t> starts = stretch_starts(contour, o);
  const std::size_t n = starts.size(), m = contour.size();
  if (n < 3) return {};
  double area2 = 0;
  for (std::size_t i = 0; i < n; ++i) area2 += cv::Point2d(contour[starts[i]]).cross(cv::Point2d(contour[starts[(i + 1) % n]]));
  const double out = area2 > 0 ? 1 : -1;
  struct Line {
    cv::Point2d c, d, nrm;
  };
  std::vector<Line> lines(n);
  const double r = o.push_px;
  for (std::size_t i = 0; i < n; ++i) {
    const Fit f = fit_stretch(contour, starts[i], (starts[(i + 1) % n] + m - starts[i]) % m + 1);
    const cv::Point2d nrm(out * f.d.y, -out * f.d.x);
    lines[i] = {f.c + nrm * r, f.d, nrm};
  }
  // Consecutive lines intersected: a mitred offset. A straight edge moves by
  // r, a corner of angle a by r / sin(a / 2), at most mitre_limit x r from
  // where the contour put it.
  std::vector<cv::Point2d> res(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Line& p = lines[(i + n - 1) % n];
    const Line& q = lines[i];
    const cv::Point2d v(contour[starts[i]]);
    const cv::Point2d bis = p.nrm + q.nrm;
    cv::Point2d x = v + bis * (r / std::max(1e-9, std::hypot(bis.x, bis.y)));
    const double det = p.d.cross(q.d);
    if (std::fabs(det) > 0.05) x = p.c + p.d * ((q.c - p.c).cross(q.d) / det);  // lines at more than ~3 degrees: intersect them
    const cv::Point2d shift = x - v;
    const double len = std::hypot(shift.x, shift.y);
    res[i] = len > o.mitre_limit * r ? v + shift * (o.mitre_limit * r / len) : x;
  }
  return res;
}

}  // namespace graspack::grasp::detail
