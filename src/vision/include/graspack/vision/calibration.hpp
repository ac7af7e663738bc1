#pragma once
// The camera from photos of a chessboard (OpenCV's calib3d): the intrinsics
// and radial distortion from several views of a board in different poses
// (Zhang 2000), then the table's pose from one photo of a board lying on
// the table (solvePnP). graspack calibrate writes the result as the camera
// JSON that --camera reads.
//
// The table's frame is the table board's: the origin at its first inner
// corner, the one beside a black corner square (a board of n x m inner
// corners with n odd and m even, or the other way, has black squares at
// two corners and white at the others, so the 180-degree ambiguity of the
// corner order is resolved by colour), x along the corner rows, z up.
#include <string>
#include <vector>

#include "graspack/vision/camera.hpp"

namespace graspack::vision {

struct BoardSpec {
  int cols = 9, rows = 6;   ///< inner corners along a row and a column
  double square_mm = 20;    ///< side of a square
};

struct Calibration {
  Camera camera = Camera::looking_down();
  double rms_px = 0;        ///< reprojection error over the boards used
  int boards = 0;           ///< photos in which the board was found
};

/// The fewest board photos a calibration takes.
inline constexpr int kMinBoards = 3;

/// Calibrates from `board_photos` (the board in several poses; photos where
/// it is not found are left out) and `table_photo` (the board lying on the
/// table, seen by the camera in its working pose). Throws io::InputError
/// naming the photo or the flag: too few boards found, the table board not
/// found, photos of different sizes, or a pose that puts the camera under
/// the table or looks along it (a singular pose).
Calibration calibrate(const std::vector<std::string>& board_photos, const std::string& table_photo, const BoardSpec& board);

/// The camera JSON of a calibration (graspack calibrate's output).
std::string calibration_json(const Calibration& c);

}  // namespace graspack::vision
