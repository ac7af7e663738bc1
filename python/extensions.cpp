// Algorithms written in Python: objectives of the free-region planner and
// grasp planners, called from graspack's C++ planners. Each call takes the
// GIL (the long-running calls release it), so a Python callback runs one at
// a time however many threads an experiment uses.
#include "extensions.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "graspack/core/gripper.hpp"
#include "graspack/analysis/compare.hpp"
#include "graspack/experiment/listing.hpp"
#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/packing/algorithm.hpp"
#include "graspack/packing/objective.hpp"
#include "graspack/vision/camera.hpp"
#include "graspack/vision/scene.hpp"
#include "graspack/vision/modeller.hpp"

namespace py = pybind11;
using namespace graspack;

namespace {

double mm(packing::Length v) { return static_cast<double>(v) / 1000.0; }
py::tuple rect_mm(const packing::Rect& r) { return py::make_tuple(mm(r.x), mm(r.y), mm(r.w), mm(r.h)); }
py::array_t<double> rects_mm(const std::vector<packing::Rect>& rs) {
  py::array_t<double> a({static_cast<py::ssize_t>(rs.size()), py::ssize_t{4}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rs.size(); ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    m(k, 0) = mm(rs[i].x), m(k, 1) = mm(rs[i].y), m(k, 2) = mm(rs[i].w), m(k, 3) = mm(rs[i].h);
  }
  return a;
}

// What a Python objective is handed: the candidate, valid during the call
// only (the tray it points into changes after it).
struct Candidate {
  packing::PlacementCandidate c;
  std::shared_ptr<bool> alive;
  [[nodiscard]] const packing::PlacementCandidate& get() const {
    if (!*alive) throw std::runtime_error("a Candidate is valid only during the objective's call; copy what you keep");
    return c;
  }
};

const char* corner_name(packing::Corner c) {
  switch (c) {
    case packing::Corner::bottom_left: return "bottom_left";
    case packing::Corner::bottom_right: return "bottom_right";
    case packing::Corner::top_left: return "top_left";
    case packing::Corner::top_right: return "top_right";
  }
  return "bottom_left";
}

// The Python function's result as a score: a number or a tuple of 1-4.
packing::Score to_score(const py::object& r, const std::string& name, const packing::PlacementCandidate& c) {
  const auto bad = [&](const std::string& what) {
    return std::invalid_argument("objective '" + name + "' returned " + what + " for " + packing::describe(c) +
                                 ": expected a finite number or a tuple of 1 to 4 of them");
  };
  const auto number = [&](const py::handle& h) {
    if (!(py::isinstance<py::float_>(h) || py::isinstance<py::int_>(h) || py::hasattr(h, "__float__")) ||
        py::isinstance<py::str>(h))
      throw bad("a " + std::string(py::str(py::type::of(h).attr("__name__"))));
    return h.cast<double>();
  };
  packing::Score s;
  if (py::isinstance<py::tuple>(r) || py::isinstance<py::list>(r)) {
    const py::sequence seq = r.cast<py::sequence>();
    if (seq.size() < 1 || seq.size() > packing::Score::kMaxKeys) throw bad("a tuple of " + std::to_string(seq.size()));
    s.size = seq.size();
    for (std::size_t k = 0; k < seq.size(); ++k) s.keys[k] = number(seq[k]);
  } else {
    s = number(r);
  }
  return s;
}

class PyObjective final : public packing::ObjectiveFunction {
 public:
  PyObjective(py::function fn, std::string name) : fn_(fn.release().ptr()), name_(std::move(name)) {}  // owns the reference
  PyObjective(const PyObjective&) = delete;
  PyObjective& operator=(const PyObjective&) = delete;
  ~PyObjective() override {
    // A registered objective outlives the interpreter: its reference is left.
    if (Py_IsInitialized()) {
      py::gil_scoped_acquire gil;
      Py_DECREF(fn_);
    }
  }
  [[nodiscard]] packing::Score score(const packing::PlacementCandidate& c) const override {
    py::gil_scoped_acquire gil;
    const auto alive = std::make_shared<bool>(true);
    py::object result;
    try {
      result = py::reinterpret_borrow<py::function>(fn_)(Candidate{c, alive});
    } catch (py::error_already_set& e) {
      *alive = false;
      throw std::invalid_argument("objective '" + name_ + "' raised " + std::string(py::str(e.type().attr("__name__"))) + ": " +
                                  std::string(py::str(e.value())) + " for " + packing::describe(c));
    }
    *alive = false;
    const packing::Score s = to_score(result, name_, c);
    std::size_t expected = 0;
    keys_.compare_exchange_strong(expected, s.size);  // the first score sets how many numbers it gives
    return s;
  }
  [[nodiscard]] std::size_t keys() const override {
    const std::size_t k = keys_.load();
    return k ? k : 1;
  }

 private:
  PyObject* fn_;
  std::string name_;
  mutable std::atomic<std::size_t> keys_{0};
};

grasp::Grasp grasp_of(const py::handle& h, const std::string& name) {
  if (py::isinstance<grasp::Grasp>(h)) return h.cast<grasp::Grasp>();
  if (!py::isinstance<py::dict>(h))
    throw std::invalid_argument("planner '" + name + "' returned a " + std::string(py::str(py::type::of(h).attr("__name__"))) +
                                " as a grasp: expected a Grasp or a dict with x_mm, y_mm, yaw, width_mm");
  const py::dict d = h.cast<py::dict>();
  grasp::Grasp g;
  const auto get = [&](const char* key, double fallback, bool required) {
    if (!d.contains(key)) {
      if (required) throw std::invalid_argument("planner '" + name + "' returned a grasp without '" + key + "'");
      return fallback;
    }
    const double v = d[key].cast<double>();
    if (!std::isfinite(v)) throw std::invalid_argument("planner '" + name + "' returned a grasp with " + key + " not finite");
    return v;
  };
  g.x_mm = get("x_mm", 0, true), g.y_mm = get("y_mm", 0, true), g.yaw = get("yaw", 0, true);
  g.width_mm = get("width_mm", 0, true);
  g.opening_mm = get("opening_mm", g.width_mm, false);
  g.contact_mm = get("contact_mm", 0, false);
  g.score = get("score", 0, false);
  return g;
}

class PyPlanner final : public grasp::GraspPlanner {
 public:
  PyPlanner(PyObject* fn, std::string name) : fn_(fn), name_(std::move(name)) {}
  [[nodiscard]] grasp::PlanResult plan(const vision::ObjectModel& object, const grasp::Outlines& obstacles,
                                       const vision::Camera& camera, const core::Gripper& gripper) const override {
    py::gil_scoped_acquire gil;
    py::list obs;
    for (const auto& o : obstacles) {
      py::array_t<int> a({static_cast<py::ssize_t>(o.size()), py::ssize_t{2}});
      auto r = a.mutable_unchecked<2>();
      for (std::size_t i = 0; i < o.size(); ++i) r(static_cast<py::ssize_t>(i), 0) = o[i].x, r(static_cast<py::ssize_t>(i), 1) = o[i].y;
      obs.append(a);
    }
    py::dict g;
    g["jaw_mm"] = gripper.jaw_thickness_mm, g["clearance_mm"] = gripper.jaw_clearance_mm;
    g["jaw_length_mm"] = gripper.jaw_length_mm, g["max_opening_mm"] = gripper.max_opening_mm, g["friction"] = gripper.friction;
    py::object result;
    try {
      result = py::reinterpret_borrow<py::function>(fn_)(object, obs, camera, g);
    } catch (py::error_already_set& e) {
      throw std::invalid_argument("planner '" + name_ + "' raised " + std::string(py::str(e.type().attr("__name__"))) + ": " +
                                  std::string(py::str(e.value())));
    }
    grasp::PlanResult out;
    if (!py::isinstance<py::list>(result) && !py::isinstance<py::tuple>(result))
      throw std::invalid_argument("planner '" + name_ + "' returned a " + std::string(py::str(py::type::of(result).attr("__name__"))) +
                                  ": expected a list of grasps, best first");
    for (const auto& h : result.cast<py::sequence>()) out.grasps.push_back(grasp_of(h, name_));
    out.status = out.grasps.empty() ? grasp::PlanStatus::no_parallel_pair : grasp::PlanStatus::ok;
    return out;
  }

 private:
  PyObject* fn_;  // kept for the process: a registered planner outlives the interpreter
  std::string name_;
};

}  // namespace

packing::ObjectivePtr python_objective(py::function fn, const std::string& name) {
  return std::make_shared<PyObjective>(std::move(fn), name);
}

void bind_extensions(py::module_& m) {
  py::class_<Candidate>(m, "Candidate",
                        "One place the planner may put an item, as an objective sees it (mm); valid during the call only")
      .def_property_readonly("region", [](const Candidate& c) { return rect_mm(c.get().region); }, "the free region (x, y, w, h)")
      .def_property_readonly("box", [](const Candidate& c) { return rect_mm(c.get().box); }, "the item with its margins (x, y, w, h)")
      .def_property_readonly("footprint", [](const Candidate& c) { return rect_mm(c.get().footprint); }, "the item (x, y, w, h)")
      .def_property_readonly("rotated", [](const Candidate& c) { return c.get().rotated; })
      .def_property_readonly("jaw_axis", [](const Candidate& c) { return c.get().jaw_axis == packing::Axis::y ? "y" : "x"; })
      .def_property_readonly("corner", [](const Candidate& c) { return corner_name(c.get().corner); })
      .def_property_readonly("corner_distance_mm",
                             [](const Candidate& c) { return std::sqrt(static_cast<double>(c.get().corner_dist2)) / 1000.0; })
      .def_property_readonly("tray", [](const Candidate& c) { return py::make_tuple(mm(c.get().tray->width), mm(c.get().tray->height)); },
                             "(length, width) mm")
      .def_property_readonly("items", [](const Candidate& c) {
        std::vector<packing::Rect> r;
        for (const auto& t : c.get().tray->items) r.push_back(t.item);
        return rects_mm(r);
      }, "(N, 4) what the tray holds: x, y, w, h")
      .def_property_readonly("boxes", [](const Candidate& c) {
        const auto& t = *c.get().tray;
        std::vector<packing::Rect> r;
        for (const auto& it : t.items) r.push_back(t.margins ? packing::enlarge(it.item, it.jaw_axis, *t.margins) : it.item);
        return rects_mm(r);
      }, "(N, 4) the tray items with their margins (under the paper's policy what may not overlap): x, y, w, h")
      .def_property_readonly("free_regions", [](const Candidate& c) {
        const auto& f = c.get().tray->free_regions;
        return rects_mm({f.begin(), f.end()});
      }, "(K, 4) the planner's free regions")
      .def("zones", [](const Candidate& c, std::size_t k) { return rects_mm(c.get().tray->zones(k)); }, py::arg("item"),
           "(n, 4) tray item k's jaw zones under the margin policy");
  py::class_<vision::Camera>(m, "Camera", "The camera a planner sees through: pixels <-> table millimetres")
      .def_static("looking_down", [] { return vision::Camera::looking_down(); },
                  "The simulated wrist camera: 500 mm straight above the table, 640 x 480")
      .def_static("load", [](const std::string& spec, int width, int height) {
        if (width < 1 || height < 1 || width > 8192 || height > 8192)
          throw std::invalid_argument("camera: width and height must be 1..8192 pixels");
        return vision::parse_camera(spec, width, height);
      }, py::arg("spec"), py::arg("width") = 640, py::arg("height") = 480,
         "A camera from JSON text or a file, as --camera reads it (graspack calibrate writes one; a scene or a "
         "ground truth gives its camera); width and height where the JSON has none")
      .def("pixel_to_table", [](const vision::Camera& c, double x, double y) {
        const auto p = c.pixel_to_table({x, y});
        return py::make_tuple(p.x(), p.y());
      }, py::arg("x_px"), py::arg("y_px"))
      .def("table_to_pixel", [](const vision::Camera& c, double x, double y) {
        const auto p = c.table_to_pixel({x, y});
        return py::make_tuple(p.x(), p.y());
      }, py::arg("x_mm"), py::arg("y_mm"))
      .def_property_readonly("mm_per_pixel", &vision::Camera::mm_per_pixel)
      .def_property_readonly("size_px", [](const vision::Camera& c) { return py::make_tuple(c.intrinsics().width, c.intrinsics().height); });
  m.def(
      "_compare",
      [](const std::string& path, const std::string& factor, const std::string& metric, const std::string& baseline,
         const std::vector<std::string>& by, const std::vector<std::string>& keys, const std::vector<std::string>& average) {
        analysis::CompareOptions o;
        o.factor = factor, o.metric = metric, o.baseline = baseline, o.by = by, o.keys = keys, o.average = average;
        analysis::CompareResult r;
        {
          py::gil_scoped_release release;
          r = analysis::compare_csv(path, o);
        }
        if (r.rows.empty()) throw std::invalid_argument(path + ": fewer than two levels of " + factor + " to compare");
        return py::make_tuple(analysis::comparison_table(o, r), analysis::comparison_csv(o, r));
      },
      py::arg("path"), py::arg("factor"), py::arg("metric"), py::arg("baseline"), py::arg("by"), py::arg("keys"),
      py::arg("average"));
  m.def(
      "_registered",
      [](const std::string& what) {
        const experiment::Listing l = experiment::list_registered(what);
        return py::make_tuple(l.header, l.rows);
      },
      py::arg("what"));
  m.def(
      "_register_objective",
      [](const std::string& name, const py::function& fn, const std::string& summary, const std::string& version) {
        const packing::Algorithm a = packing::register_objective(name, python_objective(fn, name), summary, version);
        packing::set_origin(a, "python");
      },
      py::arg("name"), py::arg("fn"), py::arg("summary"), py::arg("version"));
  m.def(
      "_register_planner",
      [](const std::string& name, const py::function& fn, const std::string& summary, const std::string& version) {
        PyObject* f = fn.ptr();
        Py_INCREF(f);  // kept for the process, as the registry is
        grasp::register_planner(name, [f, name] { return std::make_unique<PyPlanner>(f, name); }, summary, version, "python");
      },
      py::arg("name"), py::arg("fn"), py::arg("summary"), py::arg("version"));
}
