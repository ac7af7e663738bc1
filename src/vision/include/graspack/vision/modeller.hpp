#pragma once
// The single-image object modeller (Baumgartl & Henrich, section 3: "The
// model of a object consists of its contour pixels (Figure 2a) and its
// minimum bounding box (Figure 2b)").
//
// Segmentation (graspack's own; the paper does not say how it segments): an
// image noisier than about 5 grey levels is first blurred until its noise is
// about 2 (sensor_noise.hpp). The table's colour is modelled as a smooth
// field, fitted robustly to the image border (a quadratic per channel, so
// uneven illumination and vignetting are absorbed). Each pixel's relative
// difference from the field, d = I / F - 1 per channel, splits into a
// brightness part m = mean(d) and a chromatic part e = d - m. A shadow only
// darkens (e ~ 0, m > -0.45), so a pixel belongs to an object when |e|, -m or
// m is larger than the table's own variation allows. Detection runs on every
// 8th pixel (coarse_factor); each object is then cut out at full resolution in
// its region of interest with the threshold at half the object's contrast, so
// the outline sits at 50 % coverage. In a pile the brightest colours set that
// threshold; an object of low contrast in it (a black shaker on a bright box)
// is kept where it is an object's size and cut at the detection threshold, as
// it would be alone. Objects the colour test cannot see -- a shade darker
// than the table, or only a few per cent off it -- are found by their step
// edges instead (dim_objects.hpp).
//
// Overlapping objects of different colours form one blob. It is split by
// the colour d (2-means started from the halves along the colours' main
// axis, recursively, up to eight colours); a paler colour found only along
// the blob's edge is the other colour mixed with the table there (a thin
// fork's tines), not an object. Which part lies on top is judged
// per pair of neighbouring parts (beyond the paper, which shows one overlap,
// Figure 5c; measured on random piles of 3-6 objects by experiments/piles.toml):
// j lies on i when j lies across the gap between two pieces of i's colour;
// when i's outline turns away where their seam ends while j's runs on (the
// seam is the top object's own edge: a T-junction); and when j's outline
// bulges into i along the seam (objects are mostly convex there). The top
// object is the part with the least evidence that anything lies on it, then
// the most solid (area over convex hull area). The others are marked
// `occluded` and keep only their visible outline (paper, Figure 5c).
#include <opencv2/core/mat.hpp>
#include <vector>

#include "graspack/vision/camera.hpp"

namespace graspack::vision {

/// A rotated rectangle: centre, sides (w >= h) and the angle of the w side (rad, [0, pi)).
struct Box {
  double cx = 0, cy = 0, w = 0, h = 0, angle = 0;
};

struct ObjectModel {
  std::vector<cv::Point> contour;  ///< outline pixels, full resolution, OpenCV order
  Box box_px;                      ///< minimum-area box in pixels
  Box box_mm;                      ///< minimum-area box on the table, millimetres
  double area_px = 0;
  bool occluded = false;           ///< partly under another object: outline is the visible part only
  bool touches_border = false;     ///< cut by the image border or the table region's edge: box is not the whole object
  /// How high the object's top stands (mm; 0: flat, or no side face to tell).
  /// Its outline is seen at that height, and box_mm is taken there: map the
  /// contour with camera.for_plane(height_mm) (raised_tops.hpp).
  double height_mm = 0;
  /// The share of its outline the image shows as an edge, 0..1: near 1 for
  /// an object clear of the table all round, lower where its outline runs
  /// through a shadow's penumbra, along a neighbour or through noise.
  double confidence = 1;
};

struct ModellerParams {
  int coarse_factor = 8;          ///< detection runs on every this-many-th pixel in each direction
  double min_area_px = 120;       ///< smaller blobs are noise
  double chroma_threshold = 0.08; ///< minimum chromatic difference |e| (raised to 6 sigma of the table's)
  double dark_threshold = 0.45;   ///< darker than -this is an object, not a shadow
  double bright_threshold = 0.25; ///< brighter than +this is an object (raised to 6 sigma)
  bool follow_thin_parts = true;  ///< follow legs, antennae and wires past the coarse detection (thin_parts.hpp)
  /// Find objects a shade darker than the table and of its hue (steel on a
  /// grey board), which the colour test takes for shadows, by their step
  /// edges (a shadow fades over its penumbra; dim_objects.hpp).
  bool find_dim_objects = true;
  /// Tell a thick object's height from the side face beside its top, and see
  /// its outline at that height (raised_tops.hpp).
  bool estimate_heights = true;
  double max_height_mm = 150;     ///< tallest object looked for
  bool split_overlaps = true;     ///< split blobs of several colours (Figure 5c)
  bool seam_rule = true;          ///< judge the top part by its seams' ends and bulge (else the gap and solidity only)
  /// A photo's table (CV_8U, the image's size, non-zero: table; empty: the
  /// whole image, its border showing table only). The table's colour is
  /// learned along this region's edge, objects are looked for inside it, and
  /// an object its edge cuts is flagged `touches_border` (not planned).
  /// vision::parse_table_region reads one (table_region.hpp).
  cv::Mat table_region{};
  /// Blur an image whose sensor noise would drown objects of moderate
  /// contrast, before any stage looks at it (sensor_noise.hpp).
  bool smooth_noise = true;
  /// Objects only a few per cent off the table in brightness and hue (a
  /// white shaker on a light grey board) are below every colour threshold;
  /// they are found by cell means against the table around them and their
  /// step edges (dim_objects.hpp). The stage adds about a third to the
  /// modeller's time, so by default it runs only on an image in which the
  /// other stages find nothing; `always` also finds them beside objects
  /// found, and joins what it finds to those it touches.
  enum class FaintObjects { off, when_nothing_found, always };
  FaintObjects faint_objects = FaintObjects::when_nothing_found;
};

/// The camera that maps model m's outline to the table: `cam` itself, or
/// `cam` for the plane of m's top when m is raised.
inline Camera camera_for(const ObjectModel& m, const Camera& cam) { return m.height_mm > 0 ? cam.for_plane(m.height_mm) : cam; }

/// The fewest detection cells a table region must hold to fit the table's colour.
inline constexpr int kMinTableCells = 64;

/// All objects in the image: unoccluded ones first, larger first.
std::vector<ObjectModel> model_objects(const cv::Mat& bgr, const Camera& camera, const ModellerParams& params = {});

/// The minimum-area box of points (w >= h, angle in [0, pi)).
Box min_area_box(const std::vector<cv::Point2f>& points);

}  // namespace graspack::vision
