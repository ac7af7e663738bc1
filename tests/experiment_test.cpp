// The experiment library as a second program uses it: plan cells, run them
// journalled, read the CSV. A cell that throws is a row, not the end of the run.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "graspack/runner/cells.hpp"
#include "graspack/experiment/definition.hpp"
#include "graspack/runner/schema.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/error.hpp"
#include "graspack/io/text.hpp"

namespace {
using namespace graspack;
namespace fs = std::filesystem;

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("graspack_experiment_test_" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
  [[nodiscard]] std::string file(const std::string& name) const { return (dir / name).string(); }
};

runner::CellPlan squares(const std::string& out, std::size_t throwing_cell) {
  runner::CellPlan plan;
  plan.experiment = "squares";
  plan.identity = "squares-v1";
  plan.outputs = {{"rows", out, "n,square", true}};
  plan.cells = 6;
  plan.run = [throwing_cell](std::size_t i) {
    if (i == throwing_cell) throw std::runtime_error("the sensor \"fell off\", twice");
    return io::CellLines{{std::to_string(i) + "," + std::to_string(i * i)}};
  };
  plan.failed = [header = plan.outputs.front().header](std::size_t i) {
    return io::CellLines{{runner::failed_row(header, {std::to_string(i)})}};
  };
  return plan;
}

TEST(CellRunner, ACellThatThrowsBecomesAFailedRowAndTheRunGoesOn) {
  Scratch s;
  const std::string out = s.file("squares.csv");
  runner::RunControl control;
  control.jobs = 2;
  const runner::CellRun run = runner::run_cells(squares(out, 3), control);
  EXPECT_EQ(run.failed, 1u);
  EXPECT_NE(run.first_error.find("cell 3"), std::string::npos) << run.first_error;
  const io::CsvTable t = io::CsvTable::read(out, {"n", "square", "cell_status", "error_message"});
  ASSERT_EQ(t.size(), 6u);
  for (std::size_t r = 0; r < t.size(); ++r) {
    EXPECT_EQ(t.integer(r, "n", 0, 10), static_cast<std::int64_t>(r));
    EXPECT_EQ(io::failed_cell(t, r), r == 3);
    if (r == 3) {
      EXPECT_EQ(t.text(r, "square"), "");
      EXPECT_EQ(t.text(r, "error_message"), "the sensor \"fell off\", twice");  // quoted, read back whole
    } else {
      EXPECT_EQ(t.integer(r, "square", 0, 100), static_cast<std::int64_t>(r * r));
      EXPECT_EQ(t.text(r, "cell_status"), "ok");
    }
  }
}

TEST(CellRunner, WithoutAFailureRuleACellThatThrowsStopsTheRunAndWritesNothing) {
  Scratch s;
  const std::string out = s.file("squares.csv");
  runner::CellPlan plan = squares(out, 2);
  plan.failed = nullptr;
  EXPECT_THROW(runner::run_cells(plan, {}), std::runtime_error);
  EXPECT_FALSE(fs::exists(out));
}

struct Trial {
  std::string name;
  double value = 0;
  int hidden = 0;
};

TEST(Schema, HeaderRowsAndTheRowsReadBackComeFromOneListOfColumns) {
  const runner::Schema<Trial> schema({
      {"name", [](const Trial& t) { return t.name; }, [](Trial& t, std::string_view v) { t.name = v; }},
      {"value", [](const Trial& t) { return io::CsvWriter::cell(t.value); },
       [](Trial& t, std::string_view v) { t.value = runner::read_number(v); }},
      {"hidden", [](const Trial& t) { return io::CsvWriter::cell(t.hidden); }},  // written, not needed back
  });
  EXPECT_EQ(schema.header("exp"), "experiment,name,value,hidden");
  EXPECT_EQ(schema.header(""), "name,value,hidden");
  const std::string text = schema.header("exp") + ",cell_status,error_message\n" +
                           schema.line({"a, \"quoted\" one", 0.1 + 0.2, 7}, "exp") + ",ok,\n" +
                           schema.line({"lost", 0, 0}, "exp") + ",failed,it threw\n";
  const std::vector<Trial> rows = schema.read(text, "t.csv");
  ASSERT_EQ(rows.size(), 1u);  // the failed cell is left out
  EXPECT_EQ(rows[0].name, "a, \"quoted\" one");
  EXPECT_EQ(rows[0].value, 0.1 + 0.2);  // shortest round-trip text reads back to the same double
  EXPECT_EQ(rows[0].hidden, 0);
}

TEST(ExperimentDefinition, AFileParsesIntoItsTypedSweep) {
  const experiment::Experiment x = experiment::parse_experiment(
      "name = \"g\"\nkind = \"grasp\"\noutput = \"g.csv\"\n[grasp]\nobjects = \"box\"\ntrials = 3\nplanner = \"hough_unrefined\"\n",
      "g.toml");
  const auto* g = std::get_if<experiment::GraspOptions>(&x.sweep);
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->trials, 3);
  EXPECT_EQ(g->planner, "hough_unrefined");
  EXPECT_THROW(experiment::parse_experiment("name = \"g\"\nkind = \"grasp\"\noutput = \"g.csv\"\n[grasp]\nplanner = \"nope\"\n",
                                            "g.toml"),
               io::InputError);
}

TEST(ExperimentKinds, AModelExperimentFileRunsItsTrialsAsCells) {
  Scratch s;
  const experiment::Experiment x = experiment::parse_experiment(
      "name = \"m\"\nkind = \"model\"\noutput = \"m.csv\"\n[model]\ntrials = 4\nnoise = [1, 2]\nobjects = \"box\"\n"
      "timing = false\n",
      "m.toml");
  ASSERT_TRUE(std::holds_alternative<experiment::ModelSweep>(x.sweep));
  runner::RunControl control;
  control.jobs = 1;
  const std::string out = s.file("m.csv");
  const runner::ExperimentRun run = experiment::run_experiment(x, out, control, "m-test");
  EXPECT_TRUE(run.ok);
  const io::CsvTable t = io::CsvTable::read(out, {"experiment", "trial", "object", "noise", "detected", "centre_err_mm"});
  ASSERT_EQ(t.size(), 4u);
  for (std::size_t r = 0; r < t.size(); ++r) {
    EXPECT_EQ(t.text(r, "experiment"), "m");
    EXPECT_EQ(t.text(r, "object"), "box");
    EXPECT_EQ(t.number(r, "noise", 0, 50), r % 2 ? 2.0 : 1.0);  // noise levels cycle per object
    EXPECT_EQ(t.text(r, "detected"), "1");
    EXPECT_LT(t.number(r, "centre_err_mm", 0, 100), 2.0);  // a box is modelled to within a couple of pixels
  }
  EXPECT_THROW(experiment::parse_experiment("name = \"m\"\nkind = \"model\"\noutput = \"m.csv\"\n[model]\nobjects = \"unicorn\"\n",
                                            "m.toml"),
               io::InputError);
}

}  // namespace

// --- your own objects and photos --------------------------------------------

#include <opencv2/imgcodecs.hpp>

#include "graspack/experiment/grasp_sweep.hpp"
#include "graspack/experiment/grasp_photo.hpp"
#include "graspack/grasp/evaluate.hpp"
#include "graspack/vision/outline_io.hpp"
#include "graspack/vision/scene.hpp"

TEST(Photo, APngGraspackRenderedIsPlannedAndTheGraspHoldsOnItsTruth) {
  const Scratch s;
  const vision::Scene scene = vision::parse_scene(
      R"({"seed": 9, "objects": [{"shape": "fork", "seed": 4, "x_mm": -50, "theta": 0.4},
                                 {"shape": "star", "seed": 2, "x_mm": 60, "y_mm": 20}]})");
  ASSERT_TRUE(cv::imwrite(s.file("photo.png"), vision::render(scene)));  // a plain PNG from here on
  io::write_file_atomically(s.file("camera.json"), vision::scene_truth_json(scene), io::Overwrite::refuse);
  experiment::PhotoOptions o;
  o.image = s.file("photo.png");
  o.camera = s.file("camera.json");
  o.out = s.file("grasps.csv");
  o.draw = s.file("grasps.png");
  const experiment::PhotoResult r = experiment::plan_photo(o, io::Overwrite::refuse);
  EXPECT_EQ(r.objects, 2);
  EXPECT_EQ(r.planned, 2);
  EXPECT_TRUE(fs::is_regular_file(o.draw));
  // Each object's best grasp, read back from the CSV, holds on the truth.
  const auto truth = vision::ground_truth(scene);
  const io::TextFile csv = io::TextFile::read(o.out);
  int judged = 0;
  for (const io::Line& l : csv.csv_lines()) {
    if (l.number == 1 || l.fields[6] != "1") continue;  // the best grasp of each object
    EXPECT_GT(std::stod(std::string(l.fields[4])), 0.9) << "confidence, line " << l.number;
    grasp::Grasp g;
    g.x_mm = std::stod(std::string(l.fields[8]));
    g.y_mm = std::stod(std::string(l.fields[9]));
    g.yaw = std::stod(std::string(l.fields[10])) * CV_PI / 180;
    g.opening_mm = std::stod(std::string(l.fields[12]));
    const auto near = [&](const vision::TruthObject& t) { return std::hypot(t.x_mm - g.x_mm, t.y_mm - g.y_mm) < 40; };
    const int target = near(truth[0]) ? 0 : 1;
    EXPECT_EQ(grasp::evaluate_grasp(g, truth, target).outcome, grasp::Outcome::success) << l.number;
    ++judged;
  }
  EXPECT_EQ(judged, 2);
  // Outputs are checked before any work: a second run refuses to overwrite.
  EXPECT_THROW(experiment::plan_photo(o, io::Overwrite::refuse), io::InputError);
}

TEST(OwnObjects, PolygonFilesAndSilhouettesBecomeFootprints) {
  const Scratch s;
  io::write_file_atomically(s.file("plate.csv"), "x_mm,y_mm\n0,0\n60,0\n60,40\n0,40\n\n20,10\n40,10\n40,30\n20,30\n",
                            io::Overwrite::refuse);
  const vision::ShapeSpec plate = vision::polygon_from_file(s.file("plate.csv"));
  EXPECT_EQ(plate.label, "plate");
  ASSERT_EQ(plate.outline.size(), 1u);
  EXPECT_EQ(plate.outline_holes.size(), 1u);
  // A silhouette of a 200 x 100 px rectangle, traced at 80 mm: 80 x 40 mm.
  cv::Mat mask(200, 300, CV_8U, cv::Scalar(255));
  mask(cv::Rect(50, 50, 200, 100)).setTo(0);
  ASSERT_TRUE(cv::imwrite(s.file("bar.png"), mask));
  const vision::Shape bar = vision::make_shape(vision::polygon_from_mask(s.file("bar.png"), 80));
  double area = 0;
  const auto& p = bar.parts.front();
  for (std::size_t i = 0; i < p.size(); ++i) area += p[i].x() * p[(i + 1) % p.size()].y() - p[(i + 1) % p.size()].x() * p[i].y();
  EXPECT_NEAR(std::fabs(area) / 2, 80 * 40, 80 * 40 * 0.03);
  // Bad outlines name the file and the problem.
  io::write_file_atomically(s.file("bow.json"), R"({"points_mm": [[0, 0], [10, 10], [10, 0], [0, 4]]})", io::Overwrite::refuse);
  try {
    (void)vision::polygon_from_file(s.file("bow.json"));
    FAIL() << "a self-intersecting outline was accepted";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bow.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cross"), std::string::npos);
  }
  io::write_file_atomically(s.file("two.csv"), "0,0\n1,x\n", io::Overwrite::refuse);
  try {
    (void)vision::polygon_from_file(s.file("two.csv"));
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.line(), 2);
  }
  // A folder of them is a grasp experiment with one object per file.
  fs::create_directories(s.dir / "objects");
  fs::copy_file(s.file("plate.csv"), s.dir / "objects" / "plate.csv");
  fs::copy_file(s.file("bar.png"), s.dir / "objects" / "bar.png");
  experiment::GraspOptions g;
  g.objects_dir = (s.dir / "objects").string();
  g.planner = "antipodal";
  g.trials = 3;
  g.timing = false;
  const auto run = experiment::run_sweep(g, runner::RunTarget{"", s.file("own.csv"), "", {}});
  EXPECT_TRUE(run.ok);
  EXPECT_NE(run.summary.find("plate"), std::string::npos);
  EXPECT_NE(run.summary.find("bar"), std::string::npos);
}

// Every experiment file the checkout ships parses (and its cell count passes
// the limits), including those too long to run in the suite (ties.toml).
#include <fstream>
#include <sstream>

TEST(ExperimentFiles, EveryShippedDefinitionParses) {
  int files = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::filesystem::path(GRASPACK_SOURCE_DIR) / "experiments")) {
    if (e.path().extension() != ".toml") continue;
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NO_THROW((void)graspack::experiment::parse_experiment(text.str(), e.path().string(), false)) << e.path();
    ++files;
  }
  EXPECT_GE(files, 16);
}
