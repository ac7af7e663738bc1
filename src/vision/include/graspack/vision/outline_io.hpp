#pragma once
// Objects of the user's own: footprints read from polygon files or traced
// from silhouette images, as ShapeSpecs (name "polygon") a scene can place.
//
//  - Polygon CSV: one vertex per line, `x_mm,y_mm` (a header line of words
//    is skipped); a blank line starts a hole (every polygon after the first
//    is a hole of the first).
//  - Polygon JSON: {"points_mm": [[x, y], ...], "holes_mm": [[[x, y], ...], ...]}
//    or a bare array of points.
//  - Silhouette image (PNG, JPEG, BMP, TIFF): with an alpha channel the
//    opaque pixels are the object; otherwise the pixels that differ from the
//    image border's brightness (dark on white or bright on black). The
//    largest blob is traced with its holes (OpenCV findContours, simplified
//    to half a pixel) and scaled so the longer side of its minimum-area box
//    is `length_mm`.
// Every outline is checked (polygon_problem); errors are io::InputError
// naming the file and, for CSV, the line.
#include <string>
#include <vector>

#include "graspack/vision/shapes.hpp"

namespace graspack::vision {

/// Reads a polygon file (.csv or .json).
ShapeSpec polygon_from_file(const std::string& path);
/// Traces a silhouette image.
ShapeSpec polygon_from_mask(const std::string& path, double length_mm);
/// By the file's extension: .csv and .json polygons, images traced at `mask_length_mm`.
ShapeSpec shape_from_file(const std::string& path, double mask_length_mm);
/// Checks the outline and holes of a "polygon" spec; `source` and `what`
/// name them in the error (io::InputError).
void check_outline(const ShapeSpec& spec, const std::string& source, const std::string& what);
/// Object files in a folder (.csv, .json and images), sorted by name.
std::vector<std::string> object_files(const std::string& dir);

}  // namespace graspack::vision
