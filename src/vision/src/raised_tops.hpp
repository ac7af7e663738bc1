#pragma once
// A late stage of the modeller (modeller.hpp): how high a thick object
// stands, told from the side face the camera sees beside its top.
//
// A camera off an object's axis sees its top, at height h, displaced from
// its footprint away from the nadir (the image of the vertical through the
// camera centre), and between them the side faces turned towards the
// camera. The top, mapped to the table plane, is then the footprint grown
// and shifted (6 mm for a 20 mm object 150 mm off a camera 500 mm high,
// about 9 mm when that camera is tilted 25 degrees): jaws placed around it
// come down on the object. A side face in the key light's shadow is often
// too dark to join its top by colour (side_faces.hpp), and is modelled as
// a thin object of its own beside it.
//
// An upright prism explains what the camera sees: for a height h, the top's
// outline mapped to the plane z = h (Camera::for_plane) is the footprint,
// and the prism's image is the top, that footprint seen at z = 0, and the
// side walls between the two outlines. Each unoccluded model is tried as a
// top, by three cues in turn:
//  1. the thin models touching it, of its hue (a shadow beside a coloured
//     top is grey), are its side faces when, for some h, the
//     prism's image overlaps (IoU) the top with them at least 0.8 and
//     explains a fifth of what the flat top (h = 0) leaves out;
//  2. else, a side face already joined to it (by colour, side_faces.hpp, or
//     as a dim neighbour): its brighter part (Otsu's threshold within it;
//     then the darker, for a lit wall) is the top and the rest the strips;
//  3. else, a side face not found at all: the h whose base outline, where
//     it leaves the top, runs along the strongest step edge of the image
//     (looked for only where something but the table lies just beside the
//     top on the side its foot would show).
// In 1 and 2 the foot must be a step edge too: a strip of shadow beside a
// wall fits a taller prism, whose foot then lies in the penumbra (the
// gradient at sigma 1 over sigma 3 is about 1 there, 2-4 at a step). The
// side faces found are no objects of their own, and the model's outline is
// its top's, seen at h: mapped with camera.for_plane(h) it is the footprint.
// A flat object shows no side face; its model keeps h = 0 (graspack's
// rendered scenes are flat: their models are unchanged).
//
// Beyond the single-view height cue of a vertical edge's length (Criminisi
// et al., "Single view metrology", IJCV 2000): the whole side face is fitted,
// not one edge, and nothing but the calibrated camera is needed. Walls are
// taken vertical: a top that overhangs or tapers is seen at a mean height.
#include <opencv2/core/mat.hpp>

#include <cstddef>
#include <functional>
#include <vector>

#include "graspack/vision/camera.hpp"
#include "graspack/vision/modeller.hpp"
#include "side_faces.hpp"

namespace graspack::vision::detail {

struct RaisedTop {
  std::size_t top = 0;             ///< index of the top's model
  std::vector<std::size_t> sides;  ///< indices of the side faces' models
  double height_mm = 0;
  std::vector<cv::Point> top_outline;  ///< the top's outline when it is part of its model (empty: the whole model's)
};

/// The raised tops among `models` (each model is a top or a side face of at
/// most one), larger models tried first. Models that touch the image border
/// are left flat; an occluded model is a top only when a side face it was
/// judged to lie under explains it (its top is then unoccluded).
/// A pixel's colour relative to the table (pixel / table per channel).
using ColourAt = std::function<Eigen::Vector3f(int x, int y)>;

/// The table as the modeller learned it.
struct TableLook {
  ColourAt colour_at;  ///< tells a side face (the top's hue) from a shadow (grey) and from the table
  float sigma = 0;     ///< the table's own relative brightness variation
};

std::vector<RaisedTop> find_raised_tops(const std::vector<ObjectModel>& models, const TableLook& table, const cv::Mat& bgr,
                                        const Camera& cam, double max_height_mm);

}  // namespace graspack::vision::detail
