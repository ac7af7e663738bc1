#include "graspack/vision/calibration.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <Eigen/Core>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include "graspack/io/error.hpp"
#include "graspack/vision/image_io.hpp"

namespace graspack::vision {
namespace {

/// The board's inner corners in `grey`, in the canonical order (see the
/// header); empty when the board is not found.
std::vector<cv::Point2f> board_corners(const cv::Mat& grey, const BoardSpec& b) {
  std::vector<cv::Point2f> c;
  const cv::Size pattern(b.cols, b.rows);
  if (!cv::findChessboardCorners(grey, pattern, c, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) return {};
  cv::cornerSubPix(grey, c, cv::Size(5, 5), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 60, 1e-4));
  // The square beyond the first corner, diagonally away from the board:
  // black in the canonical order, white when the order runs from the far corner.
  const auto beyond = [&](const cv::Point2f& corner, const cv::Point2f& diagonal) {
    const cv::Point2f p = corner + 0.5f * (corner - diagonal);
    return grey.at<std::uint8_t>(std::clamp(static_cast<int>(std::lround(p.y)), 0, grey.rows - 1),
                                 std::clamp(static_cast<int>(std::lround(p.x)), 0, grey.cols - 1));
  };
  const std::size_t step = static_cast<std::size_t>(b.cols) + 1;
  if (beyond(c.front(), c[step]) > beyond(c.back(), c[c.size() - 1 - step])) std::reverse(c.begin(), c.end());
  return c;
}

std::vector<cv::Point3f> board_points(const BoardSpec& b) {
  std::vector<cv::Point3f> p;
  for (int r = 0; r < b.rows; ++r)
    for (int k = 0; k < b.cols; ++k)
      p.emplace_back(static_cast<float>(k * b.square_mm), static_cast<float>(r * b.square_mm), 0.f);
  return p;
}

cv::Mat grey_of(const std::string& path, cv::Size& size) {
  const cv::Mat bgr = read_image(path, ImageMode::colour);
  if (size.area() == 0) size = bgr.size();
  if (bgr.size() != size)
    throw io::InputError(path, 0, fmt::format("the photo is {} x {} px, the others {} x {}", bgr.cols, bgr.rows, size.width, size.height));
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

/// The camera's pose from the table board. A board's corners may come in
/// either handedness: when the camera would be under the board, its rows are
/// taken in the other order (from the other black corner), so the table's
/// frame has z up.
Camera posed(const Intrinsics& k, const cv::Mat& K, const cv::Mat& dist, std::vector<cv::Point2f> seen, const BoardSpec& b,
             const std::string& photo) {
  const std::vector<cv::Point3f> pts = board_points(b);
  for (int mirror = 0; mirror < 2; ++mirror) {
    cv::Mat rvec, tvec;
    if (!cv::solvePnP(pts, seen, K, dist, rvec, tvec)) break;
    cv::Mat Rm;
    cv::Rodrigues(rvec, Rm);
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
    cv::cv2eigen(Rm, R);
    cv::cv2eigen(tvec, t);
    const Eigen::Vector3d C = -R.transpose() * t;
    if (C.z() > 0) {
      // Looking along the table (its normal more than 80 deg from the optical axis) is no pose to plan from.
      if (!(-R.row(2).z() > std::cos(80 * M_PI / 180)))
        throw io::InputError(photo, 0, "singular pose: the camera looks along the table, not at it");
      return Camera(k, R, C);
    }
    std::vector<cv::Point2f> other(seen.size());
    for (int r = 0; r < b.rows; ++r)
      for (int c = 0; c < b.cols; ++c)
        other[static_cast<std::size_t>(r * b.cols + c)] = seen[static_cast<std::size_t>((b.rows - 1 - r) * b.cols + c)];
    seen = std::move(other);
  }
  throw io::InputError(photo, 0, "singular pose: no camera pose above the table fits the board's corners");
}

}  // namespace

Calibration calibrate(const std::vector<std::string>& board_photos, const std::string& table_photo, const BoardSpec& b) {
  cv::Size size;
  std::vector<std::vector<cv::Point2f>> seen;
  for (const std::string& photo : board_photos) {
    std::vector<cv::Point2f> c = board_corners(grey_of(photo, size), b);
    if (!c.empty()) seen.push_back(std::move(c));
  }
  if (static_cast<int>(seen.size()) < kMinBoards)
    throw io::InputError("--boards", 0, fmt::format("too few boards: a {} x {} board found in {} of {} photos, at least {} needed",
                                                    b.cols, b.rows, seen.size(), board_photos.size(), kMinBoards));
  const std::vector<cv::Point2f> on_table = board_corners(grey_of(table_photo, size), b);
  if (on_table.empty()) throw io::InputError(table_photo, 0, fmt::format("no {} x {} board found on the table", b.cols, b.rows));
  std::vector<std::vector<cv::Point3f>> objects(seen.size(), board_points(b));
  cv::Mat K, dist;
  std::vector<cv::Mat> rvecs, tvecs;
  Calibration out;
  out.rms_px = cv::calibrateCamera(objects, seen, size, K, dist, rvecs, tvecs,
                                   cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_FIX_K3);
  out.boards = static_cast<int>(seen.size());
  Intrinsics k;
  k.width = size.width;
  k.height = size.height;
  k.fx = K.at<double>(0, 0);
  k.fy = K.at<double>(1, 1);
  k.cx = K.at<double>(0, 2);
  k.cy = K.at<double>(1, 2);
  k.k1 = dist.at<double>(0);
  k.k2 = dist.at<double>(1);
  out.camera = posed(k, K, dist, on_table, b, table_photo);
  return out;
}

std::string calibration_json(const Calibration& c) {
  const Intrinsics& k = c.camera.intrinsics();
  const Eigen::Matrix3d& R = c.camera.rotation();
  nlohmann::ordered_json j;
  j["width"] = k.width;
  j["height"] = k.height;
  j["fx"] = k.fx;
  j["fy"] = k.fy;
  j["cx"] = k.cx;
  j["cy"] = k.cy;
  j["k1"] = k.k1;
  j["k2"] = k.k2;
  j["rotation"] = {{R(0, 0), R(0, 1), R(0, 2)}, {R(1, 0), R(1, 1), R(1, 2)}, {R(2, 0), R(2, 1), R(2, 2)}};
  j["centre_mm"] = {c.camera.centre().x(), c.camera.centre().y(), c.camera.centre().z()};
  j["rms_px"] = c.rms_px;
  j["boards"] = c.boards;
  return j.dump(1) + "\n";
}

}  // namespace graspack::vision
