// graspack from Python (pybind11): the library's entry points on numpy arrays.
// The module is `graspack._graspack`; python/graspack/__init__.py re-exports
// it and adds the pandas helper. Units as everywhere in graspack: millimetres
// and radians outside, integer micrometres inside the packer. Every call that
// runs long (packing a stream, validation, rendering, planning, experiments)
// releases the GIL; errors carry the CLI's one-line messages.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "extensions.hpp"
#include "graspack/core/gripper.hpp"
#include "graspack/runner/cells.hpp"
#include "graspack/experiment/definition.hpp"
#include "graspack/runner/buildinfo.hpp"
#include "graspack/runner/options.hpp"
#include "graspack/grasp/evaluate.hpp"
#include "graspack/grasp/oracle.hpp"
#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/grasp/target.hpp"
#include "graspack/instances/br_generator.hpp"
#include "graspack/instances/problem.hpp"
#include "graspack/instances/stream.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/io/error.hpp"
#include "graspack/packing/exact_layout.hpp"
#include "graspack/packing/knapsack_bound.hpp"
#include "graspack/packing/layout_io.hpp"
#include "graspack/packing/lookahead.hpp"
#include "graspack/packing/online_packer.hpp"
#include "graspack/validation/packing_adapter.hpp"
#include "graspack/validation/validator.hpp"
#include "graspack/vision/image_io.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/photoreal/photoreal.hpp"
#include "graspack/vision/scene.hpp"

namespace py = pybind11;
using namespace graspack;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
using packing::Length;

double um_to_mm(Length v) { return static_cast<double>(v) / 1000.0; }

/// A length in millimetres as micrometres; NaN, infinite, negative or absurd
/// values are the caller's error, named.
Length mm_to_um(double mm, const char* what) {
  if (!std::isfinite(mm) || mm <= 0 || mm > 1e6)
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(mm) + " mm is not a length in (0, 1e6]");
  return packing::from_mm(mm);
}

std::pair<Length, Length> tray_of(const std::pair<double, double>& tray) {
  return {mm_to_um(tray.first, "tray length"), mm_to_um(tray.second, "tray width")};
}

/// Items as an (N, 2) array of length, width in mm (any N x >= 2 array: the
/// first two columns; a generate() result's length_mm/width_mm also works
/// through the Python wrapper).
std::vector<packing::ItemBox> items_of(const Array& a) {
  if (a.ndim() != 2 || a.shape(1) != 2) throw std::invalid_argument("items: want an (N, 2) array of length, width in mm");
  if (a.shape(0) > instances::Limits::kMaxItems)  // the CLI's limit per stream
    throw std::invalid_argument("items: stream has more than " + std::to_string(instances::Limits::kMaxItems) + " items");
  std::vector<packing::ItemBox> out;
  out.reserve(static_cast<std::size_t>(a.shape(0)));
  const auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    const std::string what = "items row " + std::to_string(i);
    out.push_back({mm_to_um(r(i, 0), what.c_str()), mm_to_um(r(i, 1), what.c_str())});
  }
  return out;
}

/// Margins: None (none), "none", "gripper", "J/C/S" (mm), or a dict with
/// jaw_mm, clearance_mm, safety_mm, jaw_length_mm, max_opening_mm.
packing::Margins margins_of(const py::object& m, const std::string& policy, bool free_jaw_axis) {
  packing::Margins out;
  if (m.is_none()) {
    out = packing::Margins::none();
  } else if (py::isinstance<py::str>(m)) {
    const auto list = runner::parse_margins(m.cast<std::string>());
    if (list.size() != 1) throw std::invalid_argument("margins: one setting, not a list");
    out = list.front();
  } else if (py::isinstance<py::dict>(m)) {
    const py::dict d = m.cast<py::dict>();
    for (const auto& [k, v] : d) {
      const std::string key = k.cast<std::string>();
      const double x = v.cast<double>();
      if (key == "jaw_mm") out.jaw_mm = x;
      else if (key == "clearance_mm") out.clearance_mm = x;
      else if (key == "safety_mm") out.safety_mm = x;
      else if (key == "jaw_length_mm") out.jaw_length_mm = x;
      else if (key == "max_opening_mm") out.max_opening_mm = x;
      else throw std::invalid_argument("margins: unknown key '" + key +
                                       "' (jaw_mm, clearance_mm, safety_mm, jaw_length_mm, max_opening_mm)");
    }
    const packing::Margins checked = runner::parse_margin_values(out.jaw_mm, out.clearance_mm, out.safety_mm);
    out.jaw_mm = checked.jaw_mm;
    out.clearance_mm = checked.clearance_mm;
    out.safety_mm = checked.safety_mm;
  } else {
    throw std::invalid_argument("margins: None, 'none', 'gripper', 'J/C/S' (mm) or a dict");
  }
  const auto p = packing::parse_policy(policy);
  if (!p) throw std::invalid_argument("policy: unknown margin policy '" + policy + "' (" + packing::policy_names() + ")");
  out.policy = *p;
  out.free_jaw_axis = free_jaw_axis;
  return out;
}

packing::PackParameters params_of(const std::string& algorithm, const py::object& margins, const std::string& policy,
                                  bool free_jaw_axis, const std::string& split, std::uint64_t tie_seed,
                                  const py::object& objective) {
  packing::PackParameters p;
  if (!objective.is_none()) {
    if (!PyCallable_Check(objective.ptr())) throw py::type_error("objective: a function of a Candidate, or None");
    p.objective_name = py::hasattr(objective, "__name__") ? py::str(objective.attr("__name__")).cast<std::string>() : "objective";
    p.objective = python_objective(objective.cast<py::function>(), p.objective_name);
  }
  const auto algs = runner::parse_algorithms(algorithm);
  if (algs.size() != 1) throw std::invalid_argument("algorithm: one name, not a list");
  p.algorithm = algs.front();
  const auto splits = runner::parse_splits(split);
  if (splits.size() != 1) throw std::invalid_argument("split: one rule, not a list");
  p.split = splits.front();
  p.margins = margins_of(margins, policy, free_jaw_axis);
  p.tie_seed = tie_seed;
  if (p.objective && !p.algorithm.info().takes_policies)
    throw std::invalid_argument("objective: a function replaces the objective of the paper's planner; algorithm must be "
                                "firstfit, bestfitVol or bestfitDist (its split rule and margin policy apply), not " +
                                algorithm);
  return p;
}

/// Rectangles as an (N, 4) array x, y, w, h in mm.
py::array_t<double> rects(const std::vector<packing::Rect>& r) {
  py::array_t<double> a({static_cast<py::ssize_t>(r.size()), py::ssize_t{4}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < r.size(); ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    m(k, 0) = um_to_mm(r[i].x);
    m(k, 1) = um_to_mm(r[i].y);
    m(k, 2) = um_to_mm(r[i].w);
    m(k, 3) = um_to_mm(r[i].h);
  }
  return a;
}

/// One row per offered item: placed (0/1), x, y, w, h (mm), rotated (0/1),
/// jaw axis (0: x, 1: y); NaN for the rejected items' geometry.
py::array_t<double> placements(const packing::Layout& l) {
  py::array_t<double> a({static_cast<py::ssize_t>(l.placements.size()), py::ssize_t{7}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < l.placements.size(); ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    const auto& p = l.placements[i];
    const double nan = std::nan("");
    m(k, 0) = p ? 1 : 0;
    m(k, 1) = p ? um_to_mm(p->item.x) : nan;
    m(k, 2) = p ? um_to_mm(p->item.y) : nan;
    m(k, 3) = p ? um_to_mm(p->item.w) : nan;
    m(k, 4) = p ? um_to_mm(p->item.h) : nan;
    m(k, 5) = p ? (p->rotated ? 1 : 0) : nan;
    m(k, 6) = p ? (p->jaw_axis == packing::Axis::y ? 1 : 0) : nan;
  }
  return a;
}

packing::Axis axis_of(const std::string& s) {
  if (s == "x") return packing::Axis::x;
  if (s == "y") return packing::Axis::y;
  throw std::invalid_argument("jaw_axis: 'x' or 'y', not '" + s + "'");
}

/// A rendered scene's ground truth: the scene itself, so evaluate() can check
/// a grasp on the exact footprints.
struct Truth {
  vision::Scene scene;
  std::string json;
};

/// The camera: None (the simulated wrist camera), a Truth from render()
/// (its scene's camera) or a JSON camera spec (graspack render --help).
vision::Camera camera_of(const py::object& camera, int width, int height) {
  const vision::Camera cam = [&] {
    if (camera.is_none()) return vision::Camera::looking_down();
    if (py::isinstance<vision::Camera>(camera)) return camera.cast<const vision::Camera&>();
    if (py::isinstance<Truth>(camera)) return camera.cast<const Truth&>().scene.camera;
    if (py::isinstance<py::str>(camera))
      return vision::parse_camera(camera.cast<std::string>(), width > 0 ? width : 640, height > 0 ? height : 480);
    throw py::type_error("camera: None or a Camera (Camera.load, truth.camera)");
  }();
  const vision::Intrinsics& k = cam.intrinsics();
  if (width > 0 && (k.width != width || k.height != height))  // as graspack grasp --image --camera
    throw std::invalid_argument("camera: the camera is " + std::to_string(k.width) + " x " + std::to_string(k.height) +
                                " pixels, the image " + std::to_string(width) + " x " + std::to_string(height));
  return cam;
}

cv::Mat image_of(const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& a) {
  if (a.ndim() != 3 || a.shape(2) != 3) throw std::invalid_argument("image: want an (H, W, 3) uint8 BGR array");
  vision::check_image_size(static_cast<int>(std::min<py::ssize_t>(a.shape(1), 1 << 30)),
                           static_cast<int>(std::min<py::ssize_t>(a.shape(0), 1 << 30)), "image");
  cv::Mat m(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)), CV_8UC3);
  std::memcpy(m.data, a.data(), static_cast<std::size_t>(a.size()));
  return m;
}

core::Gripper gripper_of(const py::object& g) {
  core::Gripper out;
  if (g.is_none()) return out;
  if (!py::isinstance<py::dict>(g)) throw py::type_error("gripper: None or a dict of the gripper's values");
  for (const auto& [k, v] : g.cast<py::dict>()) {
    const std::string key = k.cast<std::string>();
    const double x = v.cast<double>();
    if (!std::isfinite(x) || x < 0) throw std::invalid_argument("gripper: " + key + " must be a finite number >= 0");
    // The CLI's names (--jaw-mm, --clearance-mm); the Python layer turns the
    // deprecated jaw_thickness_mm / jaw_clearance_mm into them.
    if (key == "jaw_mm") out.jaw_thickness_mm = x;
    else if (key == "clearance_mm") out.jaw_clearance_mm = x;
    else if (key == "jaw_length_mm") out.jaw_length_mm = x;
    else if (key == "max_opening_mm") out.max_opening_mm = x;
    else if (key == "friction") out.friction = x;
    else throw std::invalid_argument("gripper: unknown key '" + key +
                                     "' (jaw_mm, clearance_mm, jaw_length_mm, max_opening_mm, friction)");
  }
  runner::check_gripper(out, "gripper: ");  // the CLI's ranges
  return out;
}

}  // namespace

PYBIND11_MODULE(_graspack, m) {
  bind_extensions(m);
  m.doc() = "graspack: grasp and delivery planning for unknown objects (Baumgartl & Henrich), from Python";
  // The version and commit of the build, as `graspack --version` prints them.
  m.attr("__version__") = runner::build_info().version;
  m.attr("__commit__") = runner::build_info().git_commit;
  // Malformed files and values name their source and line, as on the CLI.
  static py::exception<io::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::InputError& e) {
      input_error(e.what());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::out_of_range& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  // The C++ names of every fixed choice, so the tests can hold the Python
  // enums (graspack/_types.py) to them. The status enums count from 0 and
  // their name() answers "?" past the last (scoped enums hold any int).
  m.def("_choices", [] {
    const auto names = [](auto enum_tag) {
      std::vector<std::string> out;
      for (int i = 0; i < 64; ++i) {
        const std::string_view n = name(static_cast<decltype(enum_tag)>(i));
        if (n == "?") break;
        out.emplace_back(n);
      }
      return out;
    };
    py::dict d;
    std::vector<std::string> policies;
    const std::string listed = packing::policy_names(",");
    for (std::size_t a = 0, b; a <= listed.size(); a = b + 1) {
      b = std::min(listed.find(',', a), listed.size());
      policies.push_back(listed.substr(a, b - a));
    }
    d["Policy"] = policies;
    d["Split"] = std::vector<std::string>{std::string(name(packing::SplitRule::maximal)),
                                          std::string(name(packing::SplitRule::guillotine))};
    d["PlanStatus"] = names(grasp::PlanStatus{});
    d["BoundStatus"] = names(packing::BoundStatus{});
    d["Outcome"] = names(grasp::Outcome{});
    return d;
  });
  m.def("_gripper_defaults", [] {
    const core::Gripper g;
    py::dict d;
    d["jaw_mm"] = g.jaw_thickness_mm, d["clearance_mm"] = g.jaw_clearance_mm, d["jaw_length_mm"] = g.jaw_length_mm;
    d["max_opening_mm"] = g.max_opening_mm, d["friction"] = g.friction;
    return d;
  });

  m.def(
      "_generate",
      [](const std::string& cls, const std::vector<int>& problems, bool stream, std::uint64_t seed) {
        const auto classes = runner::parse_classes(cls, "cls");
        if (classes.size() != 1) throw std::invalid_argument("cls: one class, e.g. 'BR3'");
        const int c = classes.front();
        for (int p : problems)
          if (p < 1 || p > 100) throw std::invalid_argument("problem " + std::to_string(p) + " is not in 1..100");
        std::vector<std::vector<double>> cols(6);
        for (int p : problems) {
          const instances::Problem pr = instances::generate_br_problem(c, p);
          if (stream) {
            const auto s = instances::make_stream(pr, instances::BrClass::name(c), instances::StreamOrder::shuffled, seed);
            for (const auto& it : s.items) {
              cols[0].push_back(p);
              cols[1].push_back(it.seq);
              cols[2].push_back(it.type);
              cols[3].push_back(um_to_mm(it.length_um));
              cols[4].push_back(um_to_mm(it.width_um));
              cols[5].push_back(um_to_mm(it.height_um));
            }
          } else {
            for (const auto& t : pr.types()) {
              const auto f = instances::resting_footprint(t);
              cols[0].push_back(p);
              cols[1].push_back(t.id);
              cols[2].push_back(f[0]);
              cols[3].push_back(f[1]);
              cols[4].push_back(f[2]);
              cols[5].push_back(t.count);
            }
          }
        }
        py::dict out;
        const std::vector<const char*> names =
            stream ? std::vector<const char*>{"problem", "seq", "type", "length_mm", "width_mm", "height_mm"}
                   : std::vector<const char*>{"problem", "type", "length_mm", "width_mm", "height_mm", "quantity"};
        for (std::size_t i = 0; i < names.size(); ++i) {
          const std::string n = names[i];
          if (n.size() > 3 && n.compare(n.size() - 3, 3, "_mm") == 0) {
            out[names[i]] = py::array_t<double>(py::cast(cols[i]));
          } else {  // counts and ids
            std::vector<std::int64_t> v(cols[i].begin(), cols[i].end());
            out[names[i]] = py::array_t<std::int64_t>(py::cast(v));
          }
        }
        return out;
      },
      py::arg("cls"), py::arg("problems"), py::arg("stream"), py::arg("seed"));

  py::class_<packing::Layout>(m, "Layout", "One packed tray: what pack() returns and validate() checks")
      .def_property_readonly("tray", [](const packing::Layout& l) { return py::make_tuple(um_to_mm(l.tray_w), um_to_mm(l.tray_h)); })
      .def_property_readonly("placements", &placements,
                             "(N, 7) per offered item: placed, x, y, w, h (mm), rotated, jaw axis (0 x, 1 y); NaN when rejected")
      .def_property_readonly("density", &packing::Layout::density, "footprint area / tray area")
      .def_property_readonly("enlarged_density", &packing::Layout::enlarged_density)
      .def_property_readonly("placed", &packing::Layout::placed)
      .def_property_readonly("offered", [](const packing::Layout& l) { return l.offered; })
      .def_property_readonly("free_regions", [](const packing::Layout& l) { return rects(l.free_regions); },
                             "(K, 4) the final free rectangles x, y, w, h (mm)")
      .def_property_readonly("algorithm", [](const packing::Layout& l) { return std::string(packing::name(l.params.algorithm)); })
      .def_property_readonly("order", [](const packing::Layout& l) {
        if (!l.order.empty()) return l.order;
        std::vector<std::size_t> in_order;  // placed in stream order
        for (std::size_t i = 0; i < l.placements.size(); ++i)
          if (l.placements[i]) in_order.push_back(i);
        return in_order;
      }, "the placed items' stream positions, in the order placed");

  m.def(
      "pack",
      [](const Array& items, std::pair<double, double> tray, const std::string& algorithm, const py::object& margins,
         const std::string& policy, bool free_jaw_axis, const std::string& split, std::uint64_t tie_seed,
         const py::object& objective, std::int64_t lookahead, const std::string& lookahead_rule) {
        const auto [tw, th] = tray_of(tray);
        const auto boxes = items_of(items);
        const packing::PackParameters p = params_of(algorithm, margins, policy, free_jaw_axis, split, tie_seed, objective);
        for (std::size_t i = 0; i < boxes.size(); ++i) {
          const auto& b = boxes[i];
          if (!((b.length <= tw && b.width <= th) || (b.width <= tw && b.length <= th)))
            throw std::invalid_argument("items row " + std::to_string(i) + ": " + packing::format_mm(b.length) + " x " +
                                        packing::format_mm(b.width) + " mm does not fit the tray in either orientation");
        }
        if (lookahead < 1 || lookahead > static_cast<std::int64_t>(packing::Lookahead::kMaxWindow))
          throw std::invalid_argument("lookahead: a window of 1.." + std::to_string(packing::Lookahead::kMaxWindow) +
                                      " items, not " + std::to_string(lookahead));
        if (lookahead_rule != "greedy" && lookahead_rule != "rollout")
          throw std::invalid_argument("lookahead_rule: greedy or rollout, not '" + lookahead_rule + "'");
        const packing::Lookahead la{static_cast<std::size_t>(lookahead),
                                    lookahead_rule == "greedy" ? packing::LookaheadRule::greedy : packing::LookaheadRule::rollout};
        py::gil_scoped_release release;
        return la.window == 1 ? packing::pack_stream(tw, th, boxes, p, false) : packing::pack_lookahead(tw, th, boxes, p, la);
      },
      py::arg("items"), py::arg("tray") = std::pair<double, double>{587, 233}, py::arg("algorithm") = "bestfitDist",
      py::arg("margins") = py::none(), py::arg("policy") = "paper", py::arg("free_jaw_axis") = false,
      py::arg("split") = "maximal", py::arg("tie_seed") = 0, py::arg("objective") = py::none(), py::arg("lookahead") = 1,
      py::arg("lookahead_rule") = "greedy",
      "Packs items ((N, 2) length, width in mm) in order into the tray; returns a Layout");

  py::class_<packing::OnlinePacker>(m, "Packer", "The online delivery planner, one item at a time")
      .def(py::init([](std::pair<double, double> tray, const std::string& algorithm, const py::object& margins,
                       const std::string& policy, bool free_jaw_axis, const std::string& split, std::uint64_t tie_seed,
                       const py::object& objective) {
             const auto [tw, th] = tray_of(tray);
             return packing::OnlinePacker(tw, th, params_of(algorithm, margins, policy, free_jaw_axis, split, tie_seed, objective));
           }),
           py::arg("tray") = std::pair<double, double>{587, 233}, py::arg("algorithm") = "bestfitDist",
           py::arg("margins") = py::none(), py::arg("policy") = "paper", py::arg("free_jaw_axis") = false,
           py::arg("split") = "maximal", py::arg("tie_seed") = 0, py::arg("objective") = py::none())
      .def(
          "place",
          [](packing::OnlinePacker& p, double length, double width) -> py::object {
            const auto r = p.place(mm_to_um(length, "length"), mm_to_um(width, "width"));
            if (!r) return py::none();
            return py::make_tuple(um_to_mm(r->item.x), um_to_mm(r->item.y), um_to_mm(r->item.w), um_to_mm(r->item.h),
                                  r->rotated, r->jaw_axis == packing::Axis::y ? "y" : "x");
          },
          py::arg("length"), py::arg("width"),
          "Places one item (mm); (x, y, w, h, rotated, jaw_axis) or None when it fits nowhere")
      .def(
          "occupy",
          [](packing::OnlinePacker& p, double x, double y, double w, double h, const std::string& jaw_axis) {
            if (!std::isfinite(x) || !std::isfinite(y) || x < 0 || y < 0)
              throw std::invalid_argument("occupy: x and y must be finite and >= 0 mm");
            p.occupy({{packing::from_mm(x), packing::from_mm(y), mm_to_um(w, "w"), mm_to_um(h, "h")}, axis_of(jaw_axis)});
          },
          py::arg("x"), py::arg("y"), py::arg("w"), py::arg("h"), py::arg("jaw_axis") = "y",
          "Marks an object already in the tray (its footprint in mm and jaw axis)")
      .def(
          "move",
          [](packing::OnlinePacker& p, std::size_t index, double x, double y, double w, double h, const std::string& jaw_axis) {
            if (index >= p.tray_items().size())
              throw std::invalid_argument("move: no tray item " + std::to_string(index) + " (the tray holds " +
                                          std::to_string(p.tray_items().size()) + ")");
            if (!std::isfinite(x) || !std::isfinite(y) || x < 0 || y < 0)
              throw std::invalid_argument("move: x and y must be finite and >= 0 mm");
            p.move(index, {{packing::from_mm(x), packing::from_mm(y), mm_to_um(w, "w"), mm_to_um(h, "h")}, axis_of(jaw_axis)});
          },
          py::arg("index"), py::arg("x"), py::arg("y"), py::arg("w"), py::arg("h"), py::arg("jaw_axis") = "y",
          "Tells the planner where tray item `index` (occupied and placed, in order) really is, e.g. where the robot put it")
      .def("free_regions", [](const packing::OnlinePacker& p) { return rects(p.free_regions()); })
      .def_property_readonly("tray_items", [](const packing::OnlinePacker& p) {
        std::vector<packing::Rect> r;
        for (const auto& t : p.tray_items()) r.push_back(t.item);
        return rects(r);
      });

  m.def(
      "_validate",
      [](const packing::Layout& l) {
        validation::Report r;
        {
          py::gil_scoped_release release;
          r = validation::validate(validation::from_layout(l));
        }
        py::dict out;
        out["valid"] = r.valid();
        out["density"] = r.density;
        out["density_exact"] = r.density_exact;
        py::list v;
        for (const auto& x : r.violations) v.append(x.message);
        out["violations"] = v;
        return out;
      },
      py::arg("layout"), "The exact (CGAL) check of a layout: valid, density, density_exact (p/q), violations");

  m.def(
      "_knapsack_bound",
      [](const Array& items, std::pair<double, double> tray, const py::object& margins) {
        const auto [tw, th] = tray_of(tray);
        const auto boxes = items_of(items);
        const packing::Margins mm = margins_of(margins, "paper", false);
        packing::KnapsackBound b;
        {
          py::gil_scoped_release release;
          b = packing::knapsack_bound(tw, th, boxes, mm);
        }
        py::dict out;
        out["density"] = b.density;
        out["lp_density"] = b.lp_density;
        out["layout_density"] = b.layout_density;
        out["status"] = std::string(packing::name(b.status));
        out["nodes"] = b.nodes;
        return out;
      },
      py::arg("items"), py::arg("tray") = std::pair<double, double>{587, 233}, py::arg("margins") = py::none(),
      "Upper bound on any layout's density (GLPK; see graspack pack --knapsack-bound)");

  m.def(
      "_exact_layout",
      [](const Array& items, std::pair<double, double> tray, const py::object& margins, const std::string& policy,
         bool free_jaw_axis, std::uint64_t node_limit) {
        const auto [tw, th] = tray_of(tray);
        const auto boxes = items_of(items);
        const packing::Margins mm = margins_of(margins, policy, free_jaw_axis);
        packing::ExactLayout e;
        {
          py::gil_scoped_release release;
          e = packing::solve_exact_layout(tw, th, boxes, mm, {node_limit, 3600.0});
        }
        py::dict out;
        out["layout"] = std::move(e.layout);
        out["optimal"] = e.optimal;
        out["bound"] = e.bound;
        out["nodes"] = e.nodes;
        return out;
      },
      py::arg("items"), py::arg("tray"), py::arg("margins"), py::arg("policy"), py::arg("free_jaw_axis"),
      py::arg("node_limit"), "The densest layout of a small stream, solved exactly (see graspack pack --reference)");

  py::class_<Truth>(m, "Truth", "A rendered scene's ground truth (exact footprints, poses, camera)")
      .def_property_readonly("json", [](const Truth& t) { return t.json; })
      .def_property_readonly("objects", [](const Truth& t) { return t.scene.objects.size(); })
      .def_property_readonly("camera", [](const Truth& t) { return t.scene.camera; }, "the camera the scene was rendered with");

  m.def(
      "_render",
      [](const std::string& spec, std::uint64_t seed, std::optional<double> noise, const std::string& render_cache) {
        vision::Scene scene = vision::parse_scene(spec, seed);
        if (noise) {
          if (!std::isfinite(*noise) || *noise < 0 || *noise > 50) throw std::invalid_argument("noise: want 0..50 grey levels");
          scene.render.noise = *noise;
        }
        vision::check_scene_in_view(scene, spec);
        // Under the povray engine, from the render cache (rendered into it when missing).
        const photoreal::RenderCache cache{render_cache.empty() ? photoreal::default_cache_dir() : render_cache, true};
        photoreal::check_render(scene, cache);
        cv::Mat img;
        {
          py::gil_scoped_release release;
          img = photoreal::render(scene, cache);
        }
        py::array_t<std::uint8_t> a({static_cast<py::ssize_t>(img.rows), static_cast<py::ssize_t>(img.cols), py::ssize_t{3}});
        std::memcpy(a.mutable_data(), img.data, static_cast<std::size_t>(img.total() * img.elemSize()));
        return py::make_tuple(a, Truth{scene, vision::scene_truth_json(scene)});
      },
      py::arg("scene"), py::arg("seed"), py::arg("noise"), py::arg("render_cache"));

  py::class_<grasp::Grasp>(m, "Grasp", "A parallel-jaw grasp on the table plane (mm, rad)")
      .def_readonly("x_mm", &grasp::Grasp::x_mm)
      .def_readonly("y_mm", &grasp::Grasp::y_mm)
      .def_readonly("yaw", &grasp::Grasp::yaw)
      .def_readonly("width_mm", &grasp::Grasp::width_mm)
      .def_readonly("opening_mm", &grasp::Grasp::opening_mm)
      .def_readonly("contact_mm", &grasp::Grasp::contact_mm)
      .def_readonly("score", &grasp::Grasp::score)
      .def_readonly("refined", &grasp::Grasp::refined)
      .def("__repr__", [](const grasp::Grasp& g) {
        return "Grasp(x_mm=" + std::to_string(g.x_mm) + ", y_mm=" + std::to_string(g.y_mm) + ", yaw=" + std::to_string(g.yaw) +
               ", width_mm=" + std::to_string(g.width_mm) + ")";
      });

  py::class_<vision::ObjectModel>(m, "ObjectModel", "One object as the modeller sees it: outline pixels and minimum box")
      .def_property_readonly("box_mm", [](const vision::ObjectModel& o) {
        return py::make_tuple(o.box_mm.cx, o.box_mm.cy, o.box_mm.w, o.box_mm.h, o.box_mm.angle);
      }, "(cx, cy, w, h, angle) on the table, mm and rad, w >= h")
      .def_property_readonly("box_px", [](const vision::ObjectModel& o) {
        return py::make_tuple(o.box_px.cx, o.box_px.cy, o.box_px.w, o.box_px.h, o.box_px.angle);
      })
      .def_property_readonly("contour", [](const vision::ObjectModel& o) {
        py::array_t<int> a({static_cast<py::ssize_t>(o.contour.size()), py::ssize_t{2}});
        auto r = a.mutable_unchecked<2>();
        for (std::size_t i = 0; i < o.contour.size(); ++i) {
          r(static_cast<py::ssize_t>(i), 0) = o.contour[i].x;
          r(static_cast<py::ssize_t>(i), 1) = o.contour[i].y;
        }
        return a;
      }, "(N, 2) outline pixels x, y")
      .def_readonly("occluded", &vision::ObjectModel::occluded)
      .def_readonly("touches_border", &vision::ObjectModel::touches_border)
      .def_readonly("height_mm", &vision::ObjectModel::height_mm)
      .def_readonly("confidence", &vision::ObjectModel::confidence);

  m.def(
      "_model",
      [](const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& image, const py::object& camera) {
        const cv::Mat img = image_of(image);
        const vision::Camera cam = camera_of(camera, img.cols, img.rows);
        py::gil_scoped_release release;
        return vision::model_objects(img, cam);
      },
      py::arg("image"), py::arg("camera") = py::none(),
      "The object modeller: every object in the image, unoccluded ones first, larger first");

  m.def(
      "_plan_grasp",
      [](const py::object& object, const py::object& camera, const py::object& gripper, const std::string& planner) {
        const core::Gripper g = gripper_of(gripper);
        const auto p = grasp::make_grasp_planner(planner);
        grasp::PlanResult r;
        if (py::isinstance<vision::ObjectModel>(object)) {
          const vision::ObjectModel& model = object.cast<const vision::ObjectModel&>();
          const vision::Camera cam = camera_of(camera, 0, 0);
          py::gil_scoped_release release;
          r = p->plan(model, {}, vision::camera_for(model, cam), g);
        } else {
          const cv::Mat img = image_of(object.cast<py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>>());
          const vision::Camera cam = camera_of(camera, img.cols, img.rows);
          py::gil_scoped_release release;
          const auto models = vision::model_objects(img, cam);
          if (const auto t = grasp::choose_target(models)) r = p->plan(models[t->model], t->obstacles, vision::camera_for(models[t->model], cam), g);
        }
        py::dict out;
        out["status"] = std::string(grasp::name(r.status));
        out["grasps"] = r.grasps;
        return out;
      },
      py::arg("object"), py::arg("camera") = py::none(), py::arg("gripper") = py::none(), py::arg("planner") = "hough",
      "Plans grasps for an image's top object (its neighbours as obstacles) or for one ObjectModel from model() "
      "(no obstacles): {'status', 'grasps' (best first)}");

  m.def(
      "_evaluate",
      [](const grasp::Grasp& g, const Truth& truth, int target, const py::object& gripper) {
        const auto objects = vision::ground_truth(truth.scene);
        const int n = static_cast<int>(objects.size());
        if (target < -n || target >= n) throw std::invalid_argument("target: no object " + std::to_string(target));
        const grasp::Evaluation e = grasp::evaluate_grasp(g, objects, target < 0 ? n + target : target, gripper_of(gripper));
        py::dict out;
        out["outcome"] = std::string(grasp::name(e.outcome));
        out["success"] = e.outcome == grasp::Outcome::success;
        out["final_width_mm"] = e.final_width_mm;
        out["centre_offset_mm"] = e.centre_offset_mm;
        out["collided_with"] = e.collided_with;
        return out;
      },
      py::arg("grasp"), py::arg("truth"), py::arg("target") = -1, py::arg("gripper") = py::none(),
      "Checks a grasp on the exact footprints (target: the object's index, -1 the top one)");

  m.def(
      "_bound_grasp",
      [](const Truth& truth, int target, const py::object& gripper) -> py::object {
        const auto objects = vision::ground_truth(truth.scene);
        const int n = static_cast<int>(objects.size());
        if (target < -n || target >= n) throw std::invalid_argument("target: no object " + std::to_string(target));
        const grasp::OracleResult r = grasp::exhaustive_grasp(objects, target < 0 ? n + target : target, gripper_of(gripper));
        if (!r.grasp) return py::none();
        return py::cast(*r.grasp);
      },
      py::arg("truth"), py::arg("target") = -1, py::arg("gripper") = py::none(),
      "The bound: a grasp the judge accepts, searched exhaustively on the exact footprints, or None where none exists "
      "(what graspack grasp --bound counts as graspable)");

  m.def(
      "_run",
      [](const std::string& file, const std::string& out, int jobs, const std::string& shard, bool force, bool resume) {
        if (jobs < 0 || jobs > 1024) throw std::invalid_argument("jobs: " + std::to_string(jobs) + " is outside 0..1024");
        runner::RunControl c;
        c.jobs = jobs;
        c.resume = resume;
        c.shard = runner::parse_shard(shard);
        c.overwrite = io::overwrite_if(force);
        std::string path;
        runner::ExperimentRun run;
        {
          py::gil_scoped_release release;
          run = experiment::run_experiment_file(file, out, c, &path);
        }
        return py::make_tuple(path, run.ok, run.summary);
      },
      py::arg("file"), py::arg("out"), py::arg("jobs"), py::arg("shard"), py::arg("force"), py::arg("resume"));
}
