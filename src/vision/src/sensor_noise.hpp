#pragma once
// Sensor noise, and smoothing it down before the modeller looks (modeller.hpp,
// stage 0; graspack's own: the paper's camera images are clean).
//
// The noise is measured where the table's own pattern cannot pass for it:
// from the differences of horizontally adjacent pixels at every detection
// cell inside the table region. Their median absolute value over
// 0.6745 * sqrt(2) is the noise's standard deviation (the median absolute
// deviation on first differences; the objects' edges are a few per cent of
// the cells and move a median little), taken relative to the cells' median
// brightness, as every threshold of the modeller is.
//
// Every stage's thresholds are set by the table's variation, so noise raises
// them; past a point an object of moderate contrast is below them in every
// pixel (a green neck on the green table at 8 grey levels). A Gaussian blur
// of standard deviation s divides white noise by about 2 sqrt(pi) s and
// leaves a straight edge's 50 % line where it was, so an image noisier than
// kNoisyAbove (about 5 grey levels on a mid-grey table) is blurred to bring
// its noise to kNoiseTarget (about 2, the renderer's default). Thin parts
// and sharp corners pay for it: a blur takes contrast from a leg a pixel or
// two wide and rounds a cut tip.
#include <opencv2/core/mat.hpp>

namespace graspack::vision::detail {

/// Relative noise (standard deviation / brightness) above which the image is smoothed.
inline constexpr double kNoisyAbove = 0.045;
/// The relative noise the smoothing aims at.
inline constexpr double kNoiseTarget = 0.02;
/// The widest blur (standard deviation, px), reached from about 23 grey
/// levels on a mid-grey table: a wider one would join objects a few pixels
/// apart and erase every part narrower than itself.
inline constexpr double kMaxBlurPx = 3;

/// The image's relative sensor noise, measured at every `f`-th pixel in each
/// direction where `region` (CV_8U, the image's size; empty: everywhere) is set.
double relative_noise(const cv::Mat& bgr, int f, const cv::Mat& region);

/// `bgr` itself when its noise is at most kNoisyAbove; else a blurred copy in
/// `storage`, its noise brought to about kNoiseTarget.
const cv::Mat& smooth_if_noisy(const cv::Mat& bgr, int f, const cv::Mat& region, cv::Mat& storage);

}  // namespace graspack::vision::detail
