#include "graspack/experiment/grasp_photo.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "graspack/runner/metadata.hpp"
#include "graspack/runner/options.hpp"
#include "graspack/vision/image_io.hpp"
#include "graspack/grasp/draw.hpp"
#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/grasp/target.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/error.hpp"
#include "graspack/vision/image_io.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/scene.hpp"
#include "graspack/vision/table_region.hpp"

namespace graspack::experiment {
using namespace graspack::runner;  // the kinds run on the runner

PhotoResult plan_photo(const PhotoOptions& o, io::Overwrite overwrite) {
  io::check_outputs({{"--out", o.out}, {"--out's sidecar", sidecar_for(o.out)}, {"--draw", o.draw}}, overwrite);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<std::string> planners = parse_name_list(o.planner);
  std::vector<std::unique_ptr<grasp::GraspPlanner>> made;
  for (const auto& p : planners) made.push_back(grasp::make_grasp_planner(p));
  if (!std::filesystem::exists(o.image)) throw io::InputError(o.image, 0, "no such image file");
  const cv::Mat img = vision::read_image(o.image, vision::ImageMode::colour);
  const vision::Camera cam = o.camera.empty() ? vision::Camera::looking_down(500, 0, 0, 0, [&] {
    vision::Intrinsics k;
    k.width = img.cols;
    k.height = img.rows;
    k.cx = (img.cols - 1) / 2.0;
    k.cy = (img.rows - 1) / 2.0;
    return k;
  }())
                                              : vision::parse_camera(o.camera, img.cols, img.rows);
  if (cam.intrinsics().width != img.cols || cam.intrinsics().height != img.rows)
    throw io::InputError(o.camera.front() == '{' ? "--camera" : o.camera, 0,
                         fmt::format("the camera is {} x {} pixels, the image {} x {}", cam.intrinsics().width,
                                     cam.intrinsics().height, img.cols, img.rows));
  vision::ModellerParams modeller;
  if (!o.table_roi.empty()) modeller.table_region = vision::parse_table_region(o.table_roi, img, "--table-roi");
  const auto models = vision::model_objects(img, cam, modeller);
  std::ostringstream csv;
  io::CsvWriter w(csv, {"image", "planner", "object", "top", "confidence", "height_mm", "rank", "status", "x_mm", "y_mm", "yaw_deg", "width_mm", "opening_mm",
                        "contact_mm", "score", "robustness", "x_px", "y_px", "region1_x0_px", "region1_y0_px", "region1_x1_px",
                        "region1_y1_px", "region2_x0_px", "region2_y0_px", "region2_x1_px", "region2_y1_px"});
  const std::string name = std::filesystem::path(o.image).filename().string();
  cv::Mat drawing = img.clone();
  PhotoResult res;
  res.objects = static_cast<int>(models.size());
  const auto top = grasp::choose_target(models, grasp::TargetRule{true});
  const auto num = [](double v) { return fmt::format("{:.3f}", v); };
  for (std::size_t p = 0; p < made.size(); ++p)
    for (std::size_t m = 0; m < models.size(); ++m) {
      if (models[m].occluded || models[m].touches_border) continue;
      const bool is_top = top && top->model == m;
      const grasp::PlanResult plan = made[p]->plan(models[m], grasp::obstacles_for(models, m), vision::camera_for(models[m], cam), o.gripper);
      if (p == 0) {
        grasp::draw_box(drawing, models[m].box_px);
        if (!plan.grasps.empty()) {
          grasp::draw_grasp(drawing, plan.grasps.front());
          ++res.planned;
        }
      }
      if (plan.grasps.empty()) {
        w.row_cells({name, planners[p], std::to_string(m), is_top ? "1" : "0", num(models[m].confidence), num(models[m].height_mm), "",
                     std::string(grasp::name(plan.status)), "", "", "",
                     "", "", "", "", "", "", "", "", "", "", "", "", "", "", ""});
        continue;
      }
      for (std::size_t r = 0; r < plan.grasps.size(); ++r) {
        const grasp::Grasp& g = plan.grasps[r];
        const Eigen::Vector2d px = vision::camera_for(models[m], cam).table_to_pixel({g.x_mm, g.y_mm});
        const auto& a = g.regions_px[0];
        const auto& b = g.regions_px[1];
        w.row_cells({name, planners[p], std::to_string(m), is_top ? "1" : "0", num(models[m].confidence), num(models[m].height_mm),
                     std::to_string(r + 1), "ok", num(g.x_mm), num(g.y_mm),
                     num(g.yaw * 180 / CV_PI), num(g.width_mm), num(g.opening_mm), num(g.contact_mm), num(g.score),
                     g.robustness < 0 ? std::string() : num(g.robustness), num(px.x()), num(px.y()), num(a.x0), num(a.y0), num(a.x1),
                     num(a.y1), num(b.x0), num(b.y0), num(b.x1), num(b.y1)});
      }
    }
  io::OutputSet outputs(overwrite);
  outputs.add(o.out, csv.str());
  if (!o.draw.empty()) outputs.add(o.draw, vision::encode_png(drawing));
  add_sidecar(outputs, o.out, "grasp --image", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  outputs.commit();
  res.summary = fmt::format("{}: {} objects modelled, {} with a grasp ({}) -> {}{}\n", o.image, res.objects, res.planned, planners.front(),
                            o.out, o.draw.empty() ? "" : ", " + o.draw);
  return res;
}

}  // namespace graspack::experiment
