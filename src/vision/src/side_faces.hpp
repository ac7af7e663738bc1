#pragma once
// A thick object seen from off its axis shows a side face: a strip along
// its outline, lit differently from its top, so of another brightness and a
// paler copy of its hue (a face in the key light's shadow takes more of the
// grey fill and the table's bounce, and mixes with the shadow on the
// table). Split off, or found as a blob of its own, it would leave the top
// alone as the object, shifted from the footprint by the strip's width, and
// the strip as a neighbour to avoid. A strip at most kSideWidth px thick,
// 1/4 to 2 times as bright as an adjacent piece, whose chromaticity departs
// from grey in the same direction (within 18 deg) by 0.3 to 1.3 times as
// much (or both are grey), joins it. Two objects of one chromaticity, a
// black shaker on a white one, are told apart by brightness as before unless
// one is a strip: kSideWidth is about a 20 mm object's side at the image's
// edge.
#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <vector>

namespace graspack::vision::detail {

inline constexpr float kSideWidth = 6.f;

struct PieceLook {
  Eigen::Vector3f q = Eigen::Vector3f::Zero();  ///< mean colour relative to the table (pixel / table per channel)
  float width = 0;                              ///< largest distance inside it to its edge, px
};

/// `q_at(x, y)`: the colour relative to the table at a pixel of the pieces' frame.
template <class ColourAt>
PieceLook look_of(const cv::Mat& piece, ColourAt q_at);

/// True when `side` may be the shaded side face of `top`.
bool is_side_face(const PieceLook& side, const PieceLook& top);

/// True when `strip` may be a side face of `top` at all, however dark: of
/// the top's hue, or both grey. A shadow is the table darkened, grey
/// relative to it: beside a coloured top it is no side face.
bool of_the_tops_hue(const PieceLook& strip, const PieceLook& top);

/// Joins every side-face piece to the adjacent piece it belongs to (all
/// pieces CV_8U in one frame), closing the seam between them; `limit`
/// (empty: none) bounds the result. A joined piece becomes empty. Returns
/// whether any was joined.
bool join_side_faces(std::vector<cv::Mat>& pieces, const std::vector<PieceLook>& looks, const cv::Mat& limit);

float widest_inside(const cv::Mat& piece);

/// The mean colour relative to the table over a piece (every second pixel each way).
template <class ColourAt>
Eigen::Vector3f mean_colour(const cv::Mat& piece, ColourAt q_at) {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  int n = 0;
  for (int y = 0; y < piece.rows; y += 2)
    for (int x = 0; x < piece.cols; x += 2)
      if (piece.template at<std::uint8_t>(y, x)) sum += q_at(x, y), ++n;
  return n ? Eigen::Vector3f(sum / static_cast<float>(n)) : sum;
}

template <class ColourAt>
PieceLook look_of(const cv::Mat& piece, ColourAt q_at) {
  return {mean_colour(piece, q_at), widest_inside(piece)};
}

}  // namespace graspack::vision::detail
