#pragma once
// Stage 2b of the modeller (modeller.hpp): objects a shade darker than the
// table and of its hue -- a steel instrument on a grey board, a grey box --
// which the colour test takes for shadows (it calls a neutral region an
// object only when it is darker than the dark threshold, so that shadows
// are not objects).
//
// They are told apart by their edges. An area light's shadow fades out over
// its penumbra, several pixels wide; an object's outline is a step that the
// optics blur by about a pixel. The gradient of the brightness at two
// scales tells them apart whatever the contrast: across a step the gradient
// at sigma 1 peaks about 2.5 times higher than at sigma 3, across a
// penumbra about as high. A dim region whose boundary is such a step almost
// all round is an object; a shadow is a step only where it meets the object
// that casts it.
//
// Beyond the usual shadow tests (chromaticity alone, Cucchiara et al. 2003;
// or a shadow's softness, as in Salvador et al. 2004), nothing here needs the
// light's direction: only the two-scale edge test.
#include <opencv2/core/mat.hpp>

#include <vector>

#include "table_model.hpp"

namespace graspack::vision::detail {

struct DimObject {
  cv::Rect roi;  ///< in the image
  cv::Mat mask;  ///< CV_8U, roi's size: the object's pixels at half its contrast
  float brightness = 0;  ///< its mean brightness relative to the table (pixel / table - 1)
};

/// The brightness gradient's magnitude of a CV_32F image smoothed at `sigma` px.
cv::Mat gradient_at(const cv::Mat& m, double sigma);

/// Mean brightness relative to the table of the pixels of `mask` (region `roi` of the image).
float mean_brightness(const cv::Mat& bgr, const TableModel& table, int f, const cv::Rect& roi, const cv::Mat& mask);

struct DimObjectParams {
  double dark_threshold = 0.45;  ///< darker than this the colour test finds the object itself
  double min_area_px = 120;
  double sharp_ratio = 1.6;      ///< gradient at sigma 1 over sigma 3 at an edge pixel: a step, not a penumbra
  double sharp_share = 0.75;     ///< share of a region's boundary that must be a step
};

/// The dim objects of an image: `coarse` holds its detection samples (every
/// f-th pixel), `detected` (CV_8U, the coarse grid's size) the cells the
/// colour test found, `region_cells` the table's cells (empty: all).
std::vector<DimObject> find_dim_objects(const cv::Mat& bgr, const cv::Mat& coarse, const TableModel& table, int f,
                                        const cv::Mat& detected, const cv::Mat& region_cells, const DimObjectParams& p);

}  // namespace graspack::vision::detail
