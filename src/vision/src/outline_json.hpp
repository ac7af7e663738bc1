#pragma once
// The JSON form of a polygon, shared by polygon files and inline scene
// objects (private: nlohmann stays out of vision's public headers).
#include <nlohmann/json.hpp>
#include <string>

#include "graspack/vision/shapes.hpp"

namespace graspack::vision {

/// {"points_mm": [[x, y], ...], "holes_mm": [...]} or an array of points;
/// `path` and `what` name it in errors (io::InputError).
ShapeSpec polygon_from_json(const nlohmann::json& j, const std::string& path, const std::string& what);

}  // namespace graspack::vision
