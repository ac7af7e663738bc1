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
// Stage 2c, faint objects: a white shaker on a light grey board differs
// from it by two or three per cent, below every threshold of the colour
// test and of the dim stage, which sample single pixels against a field
// fitted to the whole table. Here each detection cell's mean is taken (the
// sensor noise drops eight times) and compared with the table around it:
// the fitted field corrected by the median of its residuals over a window
// of cells, since the field misses a light's hot spot by a few per cent,
// more than such an object's contrast. The candidates' outlines are found
// by the dim stage's step-edge test, with three changes for contrasts this
// low: an edge must stand three times above the region's median gradient
// (the noise's grain is sharp, and passes the two-scale ratio); an
// enclosed region must be brighter or darker than the ring of table around
// it by the candidates' threshold (noise is both, and averages out); and by
// less than the colour test's bright threshold (brighter, it is part of an
// object that test found, reached past its cells).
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
  /// Faint objects: a cell is a candidate when its mean brightness differs
  /// from the cells around it by more than faint_sigmas times the table's
  /// own variation between cells, and by at least faint_floor (about two
  /// grey levels on a light table).
  float faint_floor = 0.008f;
  double faint_sigmas = 6;
  /// The window of cells whose median is the table around a cell: objects
  /// up to about half its area (120 px wide at 8 px cells) are found.
  int faint_window_cells = 15;
  /// A region this much brighter or darker than the table around it is no
  /// faint object but part of one the colour test found (its bright threshold).
  double faint_ceiling = 0.25;
};

/// The dim objects of an image: `coarse` holds its detection samples (every
/// f-th pixel), `detected` (CV_8U, the coarse grid's size) the cells the
/// colour test found, `region_cells` the table's cells (empty: all).
std::vector<DimObject> find_dim_objects(const cv::Mat& bgr, const cv::Mat& coarse, const TableModel& table, int f,
                                        const cv::Mat& detected, const cv::Mat& region_cells, const DimObjectParams& p);

/// The faint objects of an image (stage 2c above), outside the cells of
/// `detected` (CV_8U, the coarse grid's size: what earlier stages found).
/// Their brightness is relative to `table`, as the other stages measure it.
std::vector<DimObject> find_faint_objects(const cv::Mat& bgr, const cv::Mat& coarse, const TableModel& table, int f,
                                          const cv::Mat& detected, const cv::Mat& region_cells, const DimObjectParams& p);

}  // namespace graspack::vision::detail
