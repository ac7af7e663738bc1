#include "raised_tops.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <opencv2/imgproc.hpp>

#include "dim_objects.hpp"

namespace graspack::vision::detail {
namespace {

using Contour = std::vector<cv::Point>;

/// Twice the area over the perimeter: a strip's width, in pixels.
double width_of(const Contour& c) { return 2 * cv::contourArea(c) / std::max(1.0, cv::arcLength(c, true)); }

cv::Rect frame_of(const Contour& points, int margin) {
  const cv::Rect r = cv::boundingRect(points);
  return {r.x - margin, r.y - margin, r.width + 2 * margin, r.height + 2 * margin};
}

void fill(cv::Mat& mask, const Contour& polygon, cv::Point origin) {
  cv::fillPoly(mask, std::vector<Contour>{polygon}, cv::Scalar(255), cv::LINE_8, 0, -origin);
}

Contour simplified(const Contour& c) {
  Contour out;
  cv::approxPolyDP(c, out, 1.0, true);
  return out;
}

/// The mean colour relative to the table inside an outline (of_the_tops_hue reads only that).
PieceLook look_of_outline(const Contour& c, const ColourAt& colour_at) {
  const cv::Rect frame = cv::boundingRect(c);
  cv::Mat piece = cv::Mat::zeros(frame.size(), CV_8U);
  cv::drawContours(piece, std::vector<Contour>{c}, 0, cv::Scalar(255), cv::FILLED, cv::LINE_8, cv::noArray(), INT_MAX, -frame.tl());
  PieceLook look;
  look.q = mean_colour(piece, [&](int x, int y) { return colour_at(frame.x + x, frame.y + y); });
  return look;
}

/// Whether strip `s` runs along `top`: a tenth of its outline within 3 px of the top.
bool touches(const Contour& top, const Contour& s) {
  const cv::Rect frame = frame_of(top, 4);
  if ((frame & cv::boundingRect(s)).empty()) return false;
  cv::Mat near = cv::Mat::zeros(frame.size(), CV_8U);
  cv::drawContours(near, std::vector<Contour>{top}, 0, cv::Scalar(255), 7, cv::LINE_8, cv::noArray(), INT_MAX, -frame.tl());
  std::size_t n = 0;
  for (const cv::Point& p : s) {
    const cv::Point q = p - frame.tl();
    n += q.x >= 0 && q.y >= 0 && q.x < near.cols && q.y < near.rows && near.at<std::uint8_t>(q) != 0;
  }
  return 10 * n >= s.size();
}

/// The base outline of the prism a top makes at height h: the top's outline
/// mapped to z = h, seen at z = 0.
std::vector<cv::Point2d> base_outline(const Contour& outline, const Camera& cam, double h) {
  const Camera raised = cam.for_plane(h);
  std::vector<cv::Point2d> base;
  base.reserve(outline.size());
  for (const cv::Point& v : outline) {
    const Eigen::Vector2d px = cam.table_to_pixel(raised.pixel_to_table({v.x, v.y}));
    base.emplace_back(px.x(), px.y());
  }
  return base;
}

/// The image of that prism, filled, over `frame` (grown to hold it).
cv::Mat prism_image(const Contour& outline, const Camera& cam, double h, cv::Rect& frame) {
  Contour base;
  for (const cv::Point2d& p : base_outline(outline, cam, h))
    base.emplace_back(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
  frame |= frame_of(base, 1);
  cv::Mat mask = cv::Mat::zeros(frame.size(), CV_8U);
  fill(mask, outline, frame.tl());
  fill(mask, base, frame.tl());
  for (std::size_t i = 0, n = outline.size(); i < n; ++i) {  // the side walls
    const std::size_t j = (i + 1) % n;
    fill(mask, {outline[i], outline[j], base[j], base[i]}, frame.tl());
  }
  return mask;
}

/// |a and b| / |a or b| of two masks over their frames.
double iou(const cv::Mat& a, cv::Rect ra, const cv::Mat& b, cv::Rect rb) {
  const cv::Rect both = ra | rb;
  cv::Mat A = cv::Mat::zeros(both.size(), CV_8U), B = A.clone();
  a.copyTo(A(ra - both.tl()));
  b.copyTo(B(rb - both.tl()));
  const int uni = cv::countNonZero(A | B);
  return uni ? static_cast<double>(cv::countNonZero(A & B)) / uni : 0.0;
}

double prism_fit(const Contour& outline, const cv::Mat& observed, cv::Rect frame, const Camera& cam, double h) {
  cv::Rect pf = frame;
  const cv::Mat predicted = prism_image(outline, cam, h, pf);
  return iou(predicted, pf, observed, frame);
}

/// The tallest height worth trying: where the outline moves `reach_px`.
double height_cap(const Contour& outline, const Camera& cam, double reach_px, double max_height_mm) {
  const Camera raised = cam.for_plane(1.0);
  double moved = 0;  // per millimetre of height
  for (const cv::Point& v : outline)
    moved = std::max(moved, (cam.table_to_pixel(raised.pixel_to_table({v.x, v.y})) - Eigen::Vector2d(v.x, v.y)).norm());
  const double cap = std::min(max_height_mm, 0.8 * cam.centre().z());
  return std::clamp(moved > 0 ? reach_px / moved : cap, std::min(2.0, cap), cap);
}

struct Fit {
  double h = 0, iou = 0;
};

/// The height in (0, cap] whose prism best overlaps `observed`: a grid, then
/// a golden-section search about its best point.
Fit best_height(const Contour& outline, const cv::Mat& observed, cv::Rect frame, const Camera& cam, double cap) {
  constexpr int kGrid = 24;
  Fit best;
  const double step = cap / kGrid;
  for (int k = 1; k <= kGrid; ++k) {
    const double h = k * step, f = prism_fit(outline, observed, frame, cam, h);
    if (f > best.iou) best = {h, f};
  }
  const double g = (std::sqrt(5.0) - 1) / 2;
  double lo = std::max(0.0, best.h - step), hi = std::min(cap, best.h + step);
  for (int it = 0; it < 10; ++it) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    const double fa = prism_fit(outline, observed, frame, cam, a), fb = prism_fit(outline, observed, frame, cam, b);
    if (fa > best.iou) best = {a, fa};
    if (fb > best.iou) best = {b, fb};
    if (fa >= fb) hi = b; else lo = a;
  }
  return best;
}

/// The foot of a top's side faces: where, for a height h, the prism's base
/// outline leaves the top, and how sharp an edge the image has there. The
/// foot of a wall is a step edge; a shadow's edge is a penumbra (sharpness
/// about 1, dim_objects.hpp), and the table's texture is weak and lies
/// everywhere.
class Foot {
 public:
  Foot(const Contour& top, const cv::Mat& bgr, const Camera& cam, double cap) : outline_(simplified(top)), cam_(cam) {
    roi_ = frame_of(top, 4);
    for (const cv::Point2d& p : base_outline(outline_, cam, cap))
      roi_ |= cv::Rect(static_cast<int>(p.x) - 4, static_cast<int>(p.y) - 4, 9, 9);
    roi_ &= cv::Rect(0, 0, bgr.cols, bgr.rows);
    cv::cvtColor(bgr(roi_), grey_, cv::COLOR_BGR2GRAY);
    grey_.convertTo(grey_, CV_32F);
    fine_ = gradient_at(grey_, 1.0);
    // Off the top: 4 px from it, past its own edge's blur.
    near_ = cv::Mat::zeros(roi_.size(), CV_8U);
    cv::drawContours(near_, std::vector<Contour>{top}, 0, cv::Scalar(255), cv::FILLED, cv::LINE_8, cv::noArray(), INT_MAX, -roi_.tl());
    cv::dilate(near_, near_, cv::getStructuringElement(cv::MORPH_ELLIPSE, {9, 9}));
    for (const cv::Point& p : top) own_ += fine_.at<float>(p - roi_.tl());
    own_ /= static_cast<double>(top.size());
  }

  struct Edge {
    int off = 0;           ///< samples of the base outline off the top (one per pixel)
    bool off_top = false;  ///< a quarter of the base outline lies off the top
    double strength = 0;   ///< mean gradient (sigma 1) there, over the top's own outline's
  };

  [[nodiscard]] Edge at(double h) const {
    Edge e;
    int samples = 0;
    double fine = 0;
    for_each_off_top(h, samples, [&](cv::Point q) { ++e.off, fine += fine_.at<float>(q); });
    e.off_top = 4 * e.off >= samples;
    e.strength = e.off && own_ > 0 ? fine / e.off / own_ : 0;
    return e;
  }

  /// The gradient at sigma 1 over sigma 3 where the base outline at h leaves the top.
  [[nodiscard]] double sharpness(double h) {
    if (wide_.empty()) wide_ = gradient_at(grey_, 3.0);  // only for the few heights a profile picks
    int samples = 0;
    double fine = 0, wide = 0;
    for_each_off_top(h, samples, [&](cv::Point q) { fine += fine_.at<float>(q), wide += wide_.at<float>(q); });
    return wide > 0 ? fine / wide : 0;
  }

 private:
  template <class Visit>
  void for_each_off_top(double h, int& samples, Visit visit) const {
    const std::vector<cv::Point2d> base = base_outline(outline_, cam_, h);
    for (std::size_t i = 0, n = base.size(); i < n; ++i) {
      const cv::Point2d a = base[i], b = base[(i + 1) % n];
      const int steps = std::max(1, static_cast<int>(std::ceil(cv::norm(b - a))));
      for (int k = 0; k < steps; ++k, ++samples) {
        const cv::Point2d p = a + (b - a) * (static_cast<double>(k) / steps);
        const cv::Point q(cvRound(p.x) - roi_.x, cvRound(p.y) - roi_.y);
        if (q.x >= 0 && q.y >= 0 && q.x < near_.cols && q.y < near_.rows && !near_.at<std::uint8_t>(q)) visit(q);
      }
    }
  }

  Contour outline_;
  Camera cam_;
  cv::Rect roi_;
  cv::Mat grey_, fine_, wide_, near_;
  double own_ = 0;
};

/// A foot is a step edge: sharpness at least this.
constexpr double kStepRatio = 1.5;
/// A foot found alone must be this sharp (shadows' edges measure 1.0-1.3, feet 1.5-5).
constexpr double kLoneStepRatio = 1.75;
/// Two faces of one object in different light differ in brightness by at least this share.
constexpr double kFaceStep = 0.15;
/// Fewer samples off the top than this cannot tell a foot's sharpness.
constexpr int kFewSamples = 10;

/// The height of a top whose side faces were not found, from their foot
/// alone: the strongest sharp edge the base outline meets off the top
/// (0: none clearly above the table's level).
/// Whether anything but the table lies just beside the top where its side
/// faces would show (3 px from it towards its foot): on a fifth of the
/// outline that moves at all, a colour 4 sigma of the table's own
/// variation (and 4 %) off the table's.
bool beside_the_top_is_not_table(const Contour& outline, const std::vector<cv::Point2d>& base, const TableLook& table,
                                 cv::Size image) {
  const float off = std::max(0.04f, 4 * table.sigma);
  int moved = 0, other = 0;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const cv::Point2d d = base[i] - cv::Point2d(outline[i]);
    const double len = cv::norm(d);
    if (len < 4) continue;
    const cv::Point q(cvRound(outline[i].x + 3 * d.x / len), cvRound(outline[i].y + 3 * d.y / len));
    if (q.x < 0 || q.y < 0 || q.x >= image.width || q.y >= image.height) continue;
    if (cv::pointPolygonTest(outline, cv::Point2f(q), false) >= 0) continue;  // the far side: the foot lies under the top
    ++moved;
    const Eigen::Vector3f c = table.colour_at(q.x, q.y);
    other += (c - Eigen::Vector3f::Ones()).cwiseAbs().maxCoeff() > off;
  }
  return moved > 0 && 5 * other >= moved;
}

double height_from_foot(const Contour& top, const TableLook& table, const cv::Mat& bgr, const Camera& cam, double max_height_mm) {
  const Contour outline = simplified(top);
  const double cap = height_cap(outline, cam, width_of(top), max_height_mm);  // side faces up to the top's width
  Contour dense;  // every 4th outline pixel: vertices sit at corners, where the edge's blur reaches furthest
  for (std::size_t i = 0; i < top.size(); i += 4) dense.push_back(top[i]);
  if (!beside_the_top_is_not_table(dense, base_outline(dense, cam, cap), table, bgr.size())) return 0;
  Foot foot(top, bgr, cam, cap);
  // A coarse profile, then a finer one about its best step.
  constexpr int kCoarse = 24, kFine = 8;
  const double step = cap / kCoarse;
  Foot::Edge best, last;
  double best_h = 0;
  const auto visit = [&](double h, bool keep_last) {
    const Foot::Edge e = foot.at(h);
    if (!e.off_top) return;  // too little of the outline moved off the top to tell
    if (e.strength > best.strength) best = e, best_h = h;
    if (keep_last) last = e;
  };
  for (int k = 1; k <= kCoarse; ++k) visit(k * step, true);
  if (best_h <= 0) return 0;
  const double centre = best_h;
  for (int k = -kFine / 2; k <= kFine / 2; ++k) visit(centre + k * step / (kFine / 2), false);
  // With nothing else to go on, the foot must be a clear step: a quarter of
  // the top's own edge, twice the table's texture where the prism is tallest,
  // and sharper than kStepRatio asks of a foot that only confirms a fit.
  if (best.strength < 0.25 || best.strength < 2 * last.strength) return 0;
  return foot.sharpness(best_h) >= kLoneStepRatio ? best_h : 0;
}

/// The foot's height near h: the strongest edge within 30 % of h, when it
/// is a sharp peak inside that range (not at its ends).
std::optional<double> foot_near(Foot& foot, double h) {
  constexpr int kSteps = 24;
  const double lo = 0.7 * h, step = 0.6 * h / kSteps;
  int best = -1;
  Foot::Edge top;
  for (int k = 0; k <= kSteps; ++k) {
    const Foot::Edge e = foot.at(lo + k * step);
    if (e.off >= kFewSamples && e.strength > top.strength) top = e, best = k;
  }
  if (best <= 0 || best >= kSteps || foot.sharpness(lo + best * step) < kStepRatio) return std::nullopt;
  return lo + best * step;
}

struct StripFit {
  double height_mm = 0;       ///< 0: no prism explains the strips
  std::vector<bool> covered;  ///< the strips the prism's walls cover: its side faces
};

/// The prism a top makes with the strips beside it, when one explains them
/// (it covers at least a fifth of what the flat top leaves out, and 80 % of
/// all) and its foot, where it can be told, is a step edge in the image.
StripFit fit_strips(const Contour& top, const std::vector<const Contour*>& strips, const cv::Mat& bgr, const Camera& cam,
                    double max_height_mm) {
  cv::Rect frame = frame_of(top, 2);
  double strip_px = 0;
  for (const Contour* c : strips) frame |= frame_of(*c, 2), strip_px = std::max(strip_px, width_of(*c));
  cv::Mat observed = cv::Mat::zeros(frame.size(), CV_8U);
  fill(observed, top, frame.tl());
  for (const Contour* c : strips) fill(observed, *c, frame.tl());
  const Contour outline = simplified(top);
  const double flat = prism_fit(outline, observed, frame, cam, 0.0);
  const double cap = height_cap(outline, cam, 4 * strip_px, max_height_mm);
  const Fit fit = best_height(outline, observed, frame, cam, cap);
  StripFit r;
  if (fit.iou < 0.8 || fit.iou - flat < 0.2 * (1 - flat)) return r;
  // The foot, where it can be told from the top's own edge (4 px off it),
  // sets the height: the strips' outlines sit at half their contrast, the
  // foot's edge where it is. A strip of shadow beside the wall fits a taller
  // prism, whose foot then lies in the penumbra and shows no peak.
  double h = fit.h;
  if (Foot foot(top, bgr, cam, std::min(cap * 1.5, max_height_mm)); foot.at(h).off >= kFewSamples) {
    const std::optional<double> at_foot = foot_near(foot, h);
    if (!at_foot) return r;
    h = *at_foot;
  }
  cv::Rect pf = frame;
  const cv::Mat prism = prism_image(outline, cam, h, pf);
  for (const Contour* c : strips) {
    cv::Mat m = cv::Mat::zeros(pf.size(), CV_8U);
    fill(m, *c, pf.tl());
    const int area = cv::countNonZero(m);
    r.covered.push_back(area > 0 && 2 * cv::countNonZero(m & prism) >= area);
  }
  if (std::find(r.covered.begin(), r.covered.end(), true) != r.covered.end()) r.height_mm = h;
  return r;
}

/// The thin models beside model i that may be its side faces.
std::vector<std::size_t> strips_beside(const std::vector<ObjectModel>& models, const ColourAt& colour_at, std::size_t i,
                                       const std::vector<bool>& used) {
  const ObjectModel& top = models[i];
  std::vector<std::size_t> strips;
  std::optional<PieceLook> top_look;
  for (std::size_t j = 0; j < models.size(); ++j) {
    const ObjectModel& s = models[j];
    if (j == i || used[j] || s.touches_border || s.area_px >= top.area_px || width_of(s.contour) > 0.5 * width_of(top.contour))
      continue;
    if (!touches(top.contour, s.contour)) continue;
    if (!top_look) top_look = look_of_outline(top.contour, colour_at);
    if (of_the_tops_hue(look_of_outline(s.contour, colour_at), *top_look)) strips.push_back(j);
  }
  return strips;
}

/// Model i raised by the strips beside it, when a prism explains them.
RaisedTop raised_by_strips(const std::vector<ObjectModel>& models, std::size_t i, const std::vector<std::size_t>& strips,
                           const cv::Mat& bgr, const Camera& cam, double max_height_mm) {
  std::vector<const Contour*> cs;
  for (const std::size_t j : strips) cs.push_back(&models[j].contour);
  const StripFit f = fit_strips(models[i].contour, cs, bgr, cam, max_height_mm);
  RaisedTop r{i, {}, f.height_mm, {}};
  for (std::size_t k = 0; k < f.covered.size(); ++k)
    if (f.covered[k]) r.sides.push_back(strips[k]);
  return r;
}

struct GreySplit {
  int threshold = 128;
  double dark = 0, bright = 0;  ///< the two classes' mean grey levels
};

/// Otsu's split of the grey levels under `mask`.
GreySplit otsu_under(const cv::Mat& grey, const cv::Mat& mask) {
  std::array<double, 256> hist{};
  double n = 0, total = 0;
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x)
      if (mask.at<std::uint8_t>(y, x)) ++hist[grey.at<std::uint8_t>(y, x)], ++n, total += grey.at<std::uint8_t>(y, x);
  double below = 0, below_sum = 0, best = -1;
  GreySplit split;
  for (int k = 0; k < 255; ++k) {
    below += hist[static_cast<std::size_t>(k)], below_sum += k * hist[static_cast<std::size_t>(k)];
    if (below == 0 || below == n) continue;
    const double m0 = below_sum / below, m1 = (total - below_sum) / (n - below);
    const double between = below * (n - below) * (m0 - m1) * (m0 - m1);
    if (between > best) best = between, split = {k, m0, m1};
  }
  return split;
}

/// One part of a model whose side faces joined it, as the top (`dark_top`:
/// the part under Otsu's threshold) and the rest as strips, raised when a
/// prism explains them.
RaisedTop raised_by_part(const ObjectModel& m, std::size_t i, const ColourAt& colour_at, const cv::Mat& bgr, const Camera& cam,
                         double max_height_mm, const cv::Mat& grey, cv::Mat mask, cv::Rect roi, int threshold, bool dark_top) {
  RaisedTop r{i, {}, 0, {}};
  cv::Mat top_px;
  cv::threshold(grey, top_px, threshold, 255, dark_top ? cv::THRESH_BINARY_INV : cv::THRESH_BINARY);
  top_px &= mask;
  const cv::Mat open = cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3});
  cv::morphologyEx(top_px, top_px, cv::MORPH_OPEN, open);
  std::vector<Contour> tops, walls;
  cv::findContours(top_px, tops, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, roi.tl());
  const auto larger = [](const Contour& a, const Contour& b) { return cv::contourArea(a) < cv::contourArea(b); };
  if (tops.empty()) return r;
  Contour& top = *std::max_element(tops.begin(), tops.end(), larger);
  if (top.size() < 8 || 2 * cv::contourArea(top) < m.area_px) return r;
  cv::drawContours(mask, std::vector<Contour>{top}, 0, cv::Scalar(0), cv::FILLED, cv::LINE_8, cv::noArray(), INT_MAX, -roi.tl());
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, open);
  cv::findContours(mask, walls, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, roi.tl());
  std::vector<const Contour*> cs;
  double wall_area = 0;
  const PieceLook top_look = look_of_outline(top, colour_at);
  for (const Contour& c : walls)  // a side face lies between the top and the table: along the model's outline
    if (cv::contourArea(c) >= 20 && touches(m.contour, c) && of_the_tops_hue(look_of_outline(c, colour_at), top_look))
      cs.push_back(&c), wall_area += cv::contourArea(c);
  if (cs.empty() || wall_area < 0.05 * m.area_px) return r;
  r.height_mm = fit_strips(top, cs, bgr, cam, max_height_mm).height_mm;
  if (r.height_mm > 0) r.top_outline = std::move(top);
  return r;
}

/// A model whose side faces joined it (by colour, or as a dim neighbour):
/// its brighter part as the top and the rest as strips, then the darker part
/// (a lit wall), when its grey levels show two faces at all.
RaisedTop raised_by_own_faces(const ObjectModel& m, std::size_t i, const ColourAt& colour_at, const cv::Mat& bgr,
                              const Camera& cam, double max_height_mm) {
  const cv::Rect roi = frame_of(m.contour, 2) & cv::Rect(0, 0, bgr.cols, bgr.rows);
  cv::Mat mask = cv::Mat::zeros(roi.size(), CV_8U), grey;
  fill(mask, m.contour, roi.tl());
  cv::cvtColor(bgr(roi), grey, cv::COLOR_BGR2GRAY);
  const GreySplit split = otsu_under(grey, mask);
  // A face in another light differs by a step; one colour and its noise split anyway.
  if (split.bright - split.dark < kFaceStep * split.bright) return {i, {}, 0, {}};
  RaisedTop r = raised_by_part(m, i, colour_at, bgr, cam, max_height_mm, grey, mask.clone(), roi, split.threshold, false);
  return r.height_mm > 0 ? r : raised_by_part(m, i, colour_at, bgr, cam, max_height_mm, grey, mask, roi, split.threshold, true);
}

}  // namespace

std::vector<RaisedTop> find_raised_tops(const std::vector<ObjectModel>& models, const TableLook& table, const cv::Mat& bgr,
                                        const Camera& cam, double max_height_mm) {
  const ColourAt& colour_at = table.colour_at;
  std::vector<RaisedTop> found;
  std::vector<bool> used(models.size(), false);
  std::vector<std::size_t> larger_first(models.size());
  for (std::size_t i = 0; i < models.size(); ++i) larger_first[i] = i;
  std::stable_sort(larger_first.begin(), larger_first.end(),
                   [&](std::size_t a, std::size_t b) { return models[a].area_px > models[b].area_px; });
  for (const std::size_t i : larger_first) {
    const ObjectModel& top = models[i];
    if (used[i] || top.touches_border || top.contour.size() < 8) continue;
    const std::vector<std::size_t> strips = strips_beside(models, colour_at, i, used);
    RaisedTop r = strips.empty() ? RaisedTop{i, {}, 0, {}} : raised_by_strips(models, i, strips, bgr, cam, max_height_mm);
    // A top judged to lie under its own side face (the split by colour sees
    // two parts) lies under nothing.
    const bool under_its_side = std::any_of(r.sides.begin(), r.sides.end(), [&](std::size_t j) { return !models[j].occluded; });
    if (top.occluded && !under_its_side) continue;
    // No strip beside it explained: its side faces may be part of it, or not found at all.
    if (r.height_mm <= 0) r = raised_by_own_faces(top, i, colour_at, bgr, cam, max_height_mm);
    if (r.height_mm <= 0) r.height_mm = height_from_foot(top.contour, table, bgr, cam, max_height_mm);
    if (r.height_mm <= 0) continue;
    used[i] = true;
    for (const std::size_t j : r.sides) used[j] = true;
    found.push_back(std::move(r));
  }
  return found;
}

}  // namespace graspack::vision::detail
