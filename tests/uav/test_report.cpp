// Run figure (SVG), trajectory CSV, metrics JSON and index page on hand-built results.
#include <uav/report.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace {

using uav::Mode;
using uav::Vec2;

constexpr double k_pi = std::numbers::pi;
constexpr double k_inf = std::numeric_limits<double>::infinity();
constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

// ---- the hand-built run ------------------------------------------------------------------

// A line from (0, 0) to (1000, 0), a static circle and a moving triangle.
uav::ScenarioSpec demo_spec() {
  uav::ScenarioSpec spec;
  spec.name = "demo";
  spec.description = "A line path, a static circle and a triangle moving north.";
  spec.model = uav::VehicleModel::unicycle;
  spec.path.kind = uav::PathKind::line;
  spec.path.points = {Vec2(0, 0), Vec2(1000, 0)};
  spec.path.speed = 20.0;
  spec.safety_radius = 10.0;
  spec.sensor.range = 150.0;
  spec.sensor.field_of_view = k_pi;
  spec.seed = 42;
  uav::ObstacleSpec circle;
  circle.shape = uav::CircleShape{30.0};
  circle.position = {300.0, 20.0};
  uav::ObstacleSpec triangle;
  triangle.shape = uav::PolygonShape{{Vec2(0, 0), Vec2(40, 0), Vec2(0, 20)}};
  triangle.position = {600.0, -150.0};
  triangle.heading = k_pi / 2;
  triangle.motion = uav::ConstantVelocityMotion{Vec2(0.0, 5.0)};
  spec.obstacles = {circle, triangle};
  return spec;
}

uav::Path demo_path() { return uav::Path::line({0, 0}, {1000, 0}, 20.0); }

constexpr std::size_t k_samples = 101;

double sample_x(std::size_t i) { return 10.0 * static_cast<double>(i) + 1.0 / 3.0; }
double sample_y(std::size_t i) { return 100.0 * std::sin(k_pi * static_cast<double>(i) / 100.0); }
// The triangle moves at (0, 5) ft/s, samples every 0.5 s.
double triangle_y(std::size_t i) { return -150.0 + 2.5 * static_cast<double>(i); }

// Modes: track 0-29, avoid 30-59, rejoin 60-79, track 80-100: four runs.
Mode demo_mode(std::size_t i) {
  if (i < 30) return Mode::track;
  if (i < 60) return Mode::avoid;
  if (i < 80) return Mode::rejoin;
  return Mode::track;
}

uav::Result demo_result() {
  uav::Result r;
  r.name = "demo";
  r.obstacle_poses.resize(2);
  for (std::size_t i = 0; i < k_samples; ++i) {
    uav::Sample s;
    s.t = 0.5 * static_cast<double>(i);
    s.position = {sample_x(i), sample_y(i)};
    s.course = 0.1 * static_cast<double>(i) / 7.0;
    s.speed = 20.0;
    s.mode = demo_mode(i);
    s.cross_track = s.position.y();
    s.nearest = i < 10 ? k_inf : 12.5 + static_cast<double>(i);
    r.samples.push_back(s);
    r.obstacle_poses[0].push_back({Vec2(300.0, 20.0), 0.0});
    r.obstacle_poses[1].push_back({Vec2(600.0, triangle_y(i)), k_pi / 2});
  }
  r.samples[7].course = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits
  r.episodes.push_back({15.0, 30.0, 40.0});
  r.episodes.push_back({45.0, 50.0, std::nullopt});
  r.metrics.collision = false;
  r.metrics.min_clearance = 12.5;
  r.metrics.cross_track_rms = 31.25;
  r.metrics.cross_track_max = 100.0;
  r.metrics.path_length_ratio = 1.125;
  r.metrics.time_to_rejoin = 10.0;
  r.metrics.rejoined = false;
  r.metrics.arrival_time = std::nullopt;
  r.metrics.time_avoiding = 15.0;
  r.metrics.mode_switches = 3;
  r.metrics.avoidances = 2;
  r.metrics.duration = 50.0;
  return r;
}

// ---- a few string tools to read the SVG ---------------------------------------------------

// Every start tag `<tag ...>` (or `<tag .../>`).
std::vector<std::string> elements(const std::string& doc, const std::string& tag) {
  std::vector<std::string> out;
  const std::string open = "<" + tag + " ";
  for (std::size_t pos = doc.find(open); pos != std::string::npos; pos = doc.find(open, pos + 1)) {
    out.push_back(doc.substr(pos, doc.find('>', pos) - pos + 1));
  }
  return out;
}

std::string attr(const std::string& element, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t pos = element.find(key);
  if (pos == std::string::npos) return "";
  const std::size_t begin = pos + key.size();
  return element.substr(begin, element.find('"', begin) - begin);
}

std::vector<std::string> with_class(const std::vector<std::string>& els, const std::string& cls) {
  std::vector<std::string> out;
  std::copy_if(els.begin(), els.end(), std::back_inserter(out),
               [&cls](const std::string& e) { return attr(e, "class") == cls; });
  return out;
}

std::size_t count_class(const std::string& doc, const std::string& cls) {
  std::size_t n = 0;
  const std::string key = "class=\"" + cls + "\"";
  for (std::size_t pos = doc.find(key); pos != std::string::npos; pos = doc.find(key, pos + 1)) ++n;
  return n;
}

std::vector<Vec2> parse_points(const std::string& points) {
  std::vector<Vec2> out;
  std::istringstream in(points);
  std::string pair;
  while (in >> pair) {
    const std::size_t comma = pair.find(',');
    out.emplace_back(std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1)));
  }
  return out;
}

// The text of every <text> inside the first <g class="cls">.
std::vector<std::string> texts_in_group(const std::string& doc, const std::string& cls) {
  std::vector<std::string> out;
  const std::size_t begin = doc.find("<g class=\"" + cls + "\"");
  const std::size_t end = doc.find("</g>", begin);
  for (std::size_t pos = doc.find("<text", begin); pos < end; pos = doc.find("<text", pos + 1)) {
    const std::size_t a = doc.find('>', pos) + 1;
    out.push_back(doc.substr(a, doc.find("</text>", a) - a));
  }
  return out;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Parses `doc` with Python's XML parser (an independent well-formedness check); true if it
// parses and its root element is `root`.
bool parses_as_xml(const std::string& doc, const std::string& root) {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     (std::string("fuzzynav_test_report_") + info->name() + ".xml");
  {
    std::ofstream out(file, std::ios::binary);
    out << doc;
  }
  const std::string cmd =
      "/usr/bin/python3 -c \"import sys, xml.dom.minidom; "
      "d = xml.dom.minidom.parse(sys.argv[1]); "
      "sys.exit(0 if d.documentElement.tagName == sys.argv[2] else 3)\" '" +
      file.string() + "' " + root;
  const int status = std::system(cmd.c_str());
  std::filesystem::remove(file);
  return status == 0;
}

// The page transform X = a + s x, Y = b - s y, read from the start marker (sample 0) and the
// first track polyline (samples 0 to 30).
struct Affine {
  double a = 0, b = 0, s = 1;
  [[nodiscard]] Vec2 map(const Vec2& p) const { return {a + s * p.x(), b - s * p.y()}; }
};

Affine affine_of(const std::string& svg) {
  const auto track = with_class(elements(svg, "polyline"), "track");
  const std::vector<Vec2> pts = parse_points(attr(track.at(0), "points"));
  Affine f;
  f.s = (pts.at(30).x() - pts.at(0).x()) / (sample_x(30) - sample_x(0));
  f.a = pts.at(0).x() - f.s * sample_x(0);
  f.b = pts.at(0).y() + f.s * sample_y(0);
  return f;
}

// ---- SVG --------------------------------------------------------------------------------

TEST(RunSvg, IsWellFormedXmlWithNoNonFiniteNumbers) {
  const std::string svg = uav::render_run_svg(demo_spec(), demo_path(), demo_result());
  EXPECT_TRUE(parses_as_xml(svg, "svg"));
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  const std::string low = lower(svg);
  EXPECT_EQ(low.find("nan"), std::string::npos);
  EXPECT_EQ(low.find("inf"), std::string::npos);
  EXPECT_NE(svg.find(">demo</text>"), std::string::npos);
  EXPECT_NE(svg.find("A line path, a static circle and a triangle moving north."),
            std::string::npos);
  EXPECT_NE(svg.find(">x (ft)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">y (ft)</text>"), std::string::npos);
  // The legend names the pieces.
  for (const char* label : {">planned path<", ">track<", ">avoid<", ">rejoin<", ">obstacle<",
                            ">sensor footprint<", ">obstacle trail<", ">safety radius<"}) {
    EXPECT_NE(svg.find(label), std::string::npos) << label;
  }
}

// Samples every 0.5 s over 50 s: the 1-2-5 step nearest above 50 / 6 is 10 s, so marks at
// 10, 20, 30 and 40 s (samples 20, 40, 60, 80) on the track and on the moving triangle's
// trail (at its vertex mean), none on the static circle.
TEST(RunSvg, TimeMarksOnTheTrackAndTheMoversTrail) {
  const std::string svg = uav::render_run_svg(demo_spec(), demo_path(), demo_result());
  const Affine f = affine_of(svg);
  const auto circles = elements(svg, "circle");
  const auto uav_marks = with_class(circles, "time-tick");
  const auto mover_marks = with_class(circles, "obstacle-time-tick");
  ASSERT_EQ(uav_marks.size(), 4u);
  ASSERT_EQ(mover_marks.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t i = 20 * (k + 1);
    EXPECT_EQ(attr(uav_marks[k], "data-t"), std::to_string(10 * (k + 1)));
    const Vec2 u = f.map({sample_x(i), sample_y(i)});
    EXPECT_NEAR(std::stod(attr(uav_marks[k], "cx")), u.x(), 0.02) << k;
    EXPECT_NEAR(std::stod(attr(uav_marks[k], "cy")), u.y(), 0.02) << k;
    // The triangle (600, y), (600, y + 40), (580, y): vertex mean (593.33, y + 13.33).
    const Vec2 m = f.map({(600.0 + 600.0 + 580.0) / 3.0, triangle_y(i) + 40.0 / 3.0});
    EXPECT_NEAR(std::stod(attr(mover_marks[k], "cx")), m.x(), 0.02) << k;
    EXPECT_NEAR(std::stod(attr(mover_marks[k], "cy")), m.y(), 0.02) << k;
  }
  for (const char* label :
       {">10 s</text>", ">40 s</text>", ">every 10 s<", ">moving obstacle at start<"}) {
    EXPECT_NE(svg.find(label), std::string::npos) << label;
  }
  EXPECT_EQ(svg.find(">50 s</text>"), std::string::npos);  // not at the end
}

TEST(RunSvg, OnePolylinePerModeRunInItsColour) {
  const std::string svg = uav::render_run_svg(demo_spec(), demo_path(), demo_result());
  const auto polylines = elements(svg, "polyline");
  auto with_stroke = [&polylines](const std::string& colour) {
    return std::count_if(polylines.begin(), polylines.end(),
                         [&colour](const std::string& e) { return attr(e, "stroke") == colour; });
  };
  EXPECT_EQ(with_stroke("#1f77b4"), 2);  // track: 0-29 and 80-100
  EXPECT_EQ(with_stroke("#d62728"), 1);  // avoid
  EXPECT_EQ(with_stroke("#2ca02c"), 1);  // rejoin
  const auto track = with_class(polylines, "track");
  ASSERT_EQ(track.size(), 2u);
  for (const auto& e : track) EXPECT_EQ(attr(e, "stroke"), "#1f77b4");
  // Runs join up: samples 0-30, 30-60, 60-80, 80-100.
  EXPECT_EQ(parse_points(attr(track[0], "points")).size(), 31u);
  EXPECT_EQ(parse_points(attr(with_class(polylines, "avoid").at(0), "points")).size(), 31u);
  EXPECT_EQ(parse_points(attr(with_class(polylines, "rejoin").at(0), "points")).size(), 21u);
  EXPECT_EQ(parse_points(attr(track[1], "points")).size(), 21u);
  // The planned path: a dashed grey polyline by its two vertices.
  const auto path = with_class(polylines, "path");
  ASSERT_EQ(path.size(), 1u);
  EXPECT_EQ(attr(path[0], "stroke"), "#7f7f7f");
  EXPECT_FALSE(attr(path[0], "stroke-dasharray").empty());
  EXPECT_EQ(parse_points(attr(path[0], "points")).size(), 2u);
  EXPECT_EQ(count_class(svg, "start"), 1u);
  EXPECT_EQ(count_class(svg, "end"), 1u);
}

TEST(RunSvg, YPointsUpWithEqualScale) {
  const std::string svg = uav::render_run_svg(demo_spec(), demo_path(), demo_result());
  const auto track = with_class(elements(svg, "polyline"), "track");
  const std::vector<Vec2> pts = parse_points(attr(track.at(0), "points"));
  ASSERT_EQ(pts.size(), 31u);
  // Samples 0..30 climb (y = 100 sin(pi i / 100)): the page y must fall, x rise.
  for (std::size_t i = 1; i < pts.size(); ++i) {
    EXPECT_LT(pts[i].y(), pts[i - 1].y()) << i;
    EXPECT_GT(pts[i].x(), pts[i - 1].x()) << i;
  }
  const double sx = (pts[30].x() - pts[0].x()) / (sample_x(30) - sample_x(0));
  const double sy = -(pts[30].y() - pts[0].y()) / (sample_y(30) - sample_y(0));
  EXPECT_GT(sx, 0.0);
  EXPECT_NEAR(sx, sy, 1e-3 * sx);
  // And all other points of the run follow the same transform (to the 0.01 px printed).
  const Affine f = affine_of(svg);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec2 want = f.map({sample_x(i), sample_y(i)});
    EXPECT_NEAR(pts[i].x(), want.x(), 0.02) << i;
    EXPECT_NEAR(pts[i].y(), want.y(), 0.02) << i;
  }
}

TEST(RunSvg, TicksAreRoundNumbersAtTheirPlaces) {
  const std::string svg = uav::render_run_svg(demo_spec(), demo_path(), demo_result());
  const Affine f = affine_of(svg);
  for (const char* group : {"xtick-labels", "ytick-labels"}) {
    const std::vector<std::string> labels = texts_in_group(svg, group);
    ASSERT_GE(labels.size(), 3u) << group;
    std::vector<double> v;
    for (const auto& s : labels) v.push_back(std::stod(s));
    const double step = v[1] - v[0];
    ASSERT_GT(step, 0.0);
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                std::abs(mantissa - 5) < 1e-9)
        << group << " step " << step;
    for (std::size_t i = 1; i < v.size(); ++i) EXPECT_NEAR(v[i] - v[i - 1], step, 1e-9);
    for (const double t : v) EXPECT_NEAR(std::remainder(t, step), 0.0, 1e-9);
  }
  // The x labels sit at X = a + s v.
  const auto texts = elements(svg, "text");
  const std::vector<std::string> xl = texts_in_group(svg, "xtick-labels");
  std::size_t checked = 0;
  for (const auto& t : texts) {
    const std::size_t at = svg.find(t);
    const std::size_t a = at + t.size();
    const std::string body = svg.substr(a, svg.find("</text>", a) - a);
    if (attr(t, "text-anchor") != "middle" || std::find(xl.begin(), xl.end(), body) == xl.end()) {
      continue;
    }
    EXPECT_NEAR(std::stod(attr(t, "x")), f.a + f.s * std::stod(body), 0.02) << body;
    ++checked;
  }
  EXPECT_GE(checked, 3u);
  // The data (x from 0.33 to 1000.33, y from -150 to 100 + safety) is inside the labelled range.
  const auto yl = texts_in_group(svg, "ytick-labels");
  EXPECT_LE(std::stod(xl.front()), 100.0);
  EXPECT_GE(std::stod(xl.back()), 900.0);
  EXPECT_LE(std::stod(yl.front()), -100.0);
  EXPECT_GE(std::stod(yl.back()), 100.0);
}

TEST(RunSvg, ObstaclesRotatedTranslatedWithGhostsAndTrail) {
  const std::string svg = uav::render_run_svg(demo_spec(), demo_path(), demo_result());
  const Affine f = affine_of(svg);
  // The triangle (0,0), (40,0), (0,20) at heading pi/2 about (600, y): x along the heading
  // (north), y to its left (west): (600, y), (600, y + 40), (580, y).
  auto triangle_at = [](double y) {
    return std::vector<Vec2>{{600.0, y}, {600.0, y + 40.0}, {580.0, y}};
  };
  auto expect_polygon = [&f](const std::string& el, const std::vector<Vec2>& want) {
    const std::vector<Vec2> got = parse_points(attr(el, "points"));
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t k = 0; k < want.size(); ++k) {
      const Vec2 w = f.map(want[k]);
      EXPECT_NEAR(got[k].x(), w.x(), 0.05) << k;
      EXPECT_NEAR(got[k].y(), w.y(), 0.05) << k;
    }
  };
  const auto polygons = elements(svg, "polygon");
  // The mover's start pose hollow and dashed (it is not a second obstacle).
  EXPECT_TRUE(with_class(polygons, "obstacle").empty());
  const auto first = with_class(polygons, "obstacle-start");
  ASSERT_EQ(first.size(), 1u);
  expect_polygon(first[0], triangle_at(-150.0));
  EXPECT_EQ(attr(first[0], "fill-opacity"), "0");
  EXPECT_NE(svg.find("<g stroke-dasharray=\"3 2\"><polygon class=\"obstacle-start\""),
            std::string::npos);
  const auto last = with_class(polygons, "obstacle-final");
  ASSERT_EQ(last.size(), 1u);
  expect_polygon(last[0], triangle_at(triangle_y(100)));
  // Three ghosts at samples round(100 k / 4) = 25, 50, 75.
  const auto ghosts = with_class(polygons, "ghost");
  ASSERT_EQ(ghosts.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k)
    expect_polygon(ghosts[k], triangle_at(triangle_y(25 * (k + 1))));
  EXPECT_EQ(count_class(svg, "ghost"), 3u);  // the static circle has none
  EXPECT_EQ(count_class(svg, "obstacle-final"), 1u);
  // The trail: the triangle's positions, dashed.
  const auto trail = with_class(elements(svg, "polyline"), "trail");
  ASSERT_EQ(trail.size(), 1u);
  EXPECT_FALSE(attr(trail[0], "stroke-dasharray").empty());
  const std::vector<Vec2> tp = parse_points(attr(trail[0], "points"));
  ASSERT_EQ(tp.size(), k_samples);
  EXPECT_NEAR(tp.back().y(), f.map({600.0, triangle_y(100)}).y(), 0.02);
  // The static circle: radius 30 at (300, 20), and its safety outline of radius 30 + 10.
  const auto circles = elements(svg, "circle");
  const auto disc = with_class(circles, "obstacle");
  ASSERT_EQ(disc.size(), 1u);
  EXPECT_NEAR(std::stod(attr(disc[0], "cx")), f.map({300, 20}).x(), 0.02);
  EXPECT_NEAR(std::stod(attr(disc[0], "cy")), f.map({300, 20}).y(), 0.02);
  EXPECT_NEAR(std::stod(attr(disc[0], "r")), 30.0 * f.s, 0.02);
  const auto safety = with_class(circles, "safety");
  ASSERT_EQ(safety.size(), 1u);
  EXPECT_NEAR(std::stod(attr(safety[0], "r")), 40.0 * f.s, 0.02);
  EXPECT_FALSE(attr(safety[0], "stroke-dasharray").empty());
  // The triangle's safety outline is a masked group.
  EXPECT_EQ(count_class(svg, "safety"), 2u);
  EXPECT_NE(svg.find("mask=\"url(#safety-mask-1)\""), std::string::npos);
}

TEST(RunSvg, GhostCountFollowsTheOption) {
  for (const int n : {0, 1, 5}) {
    uav::FigureOptions options;
    options.obstacle_snapshots = n;
    const std::string svg = uav::render_run_svg(demo_spec(), demo_path(), demo_result(), options);
    EXPECT_EQ(count_class(svg, "ghost"), static_cast<std::size_t>(n)) << n;
  }
}

TEST(RunSvg, SensorFootprintsOverTheAvoidSamples) {
  const Affine f = affine_of(uav::render_run_svg(demo_spec(), demo_path(), demo_result()));
  {
    const std::string svg = uav::render_run_svg(demo_spec(), demo_path(), demo_result());
    const auto sectors = with_class(elements(svg, "path"), "sensor");
    ASSERT_EQ(sectors.size(), 4u);
    // The first footprint is at the first avoid sample (30), the last at the last one (59).
    const std::string d0 = attr(sectors.front(), "d");
    const Vec2 c30 = f.map({sample_x(30), sample_y(30)});
    std::istringstream in(d0.substr(1));
    double cx = 0, cy = 0;
    char comma = 0;
    in >> cx >> comma >> cy;
    EXPECT_NEAR(cx, c30.x(), 0.02);
    EXPECT_NEAR(cy, c30.y(), 0.02);
    const std::string d3 = attr(sectors.back(), "d");
    std::istringstream in3(d3.substr(1));
    in3 >> cx >> comma >> cy;
    const Vec2 c59 = f.map({sample_x(59), sample_y(59)});
    EXPECT_NEAR(cx, c59.x(), 0.02);
    EXPECT_NEAR(cy, c59.y(), 0.02);
    EXPECT_NE(d0.find(" A"), std::string::npos);
  }
  {  // A full disc for a 2 pi field of view.
    uav::ScenarioSpec spec = demo_spec();
    spec.sensor.field_of_view = 2 * k_pi;
    uav::FigureOptions options;
    options.sensor_snapshots = 2;
    const std::string svg = uav::render_run_svg(spec, demo_path(), demo_result(), options);
    const auto discs = with_class(elements(svg, "circle"), "sensor");
    ASSERT_EQ(discs.size(), 2u);
    EXPECT_NEAR(std::stod(attr(discs[0], "r")), 150.0 * affine_of(svg).s, 0.05);
    EXPECT_EQ(count_class(svg, "sensor"), 2u);
  }
  {  // No avoid samples: spread over the whole run.
    uav::Result r = demo_result();
    for (auto& s : r.samples) s.mode = Mode::track;
    const std::string svg = uav::render_run_svg(demo_spec(), demo_path(), r);
    EXPECT_EQ(count_class(svg, "sensor"), 4u);
    EXPECT_EQ(with_class(elements(svg, "polyline"), "track").size(), 1u);
    EXPECT_EQ(with_class(elements(svg, "polyline"), "avoid").size(), 0u);
  }
}

TEST(RunSvg, ArcPathSampledAt64PointsPerPi) {
  uav::ScenarioSpec spec = demo_spec();
  spec.obstacles.clear();
  const uav::Path arc = uav::Path::arc({0, 0}, 100.0, 0.0, k_pi, 10.0);
  const std::string svg = uav::render_run_svg(spec, arc, uav::Result{});
  EXPECT_TRUE(parses_as_xml(svg, "svg"));
  const auto path = with_class(elements(svg, "polyline"), "path");
  ASSERT_EQ(path.size(), 1u);
  const std::vector<Vec2> pts = parse_points(attr(path[0], "points"));
  ASSERT_EQ(pts.size(), 65u);
  // Ends at (100, 0) and (-100, 0); the page transform from them; the middle at (0, 100).
  const double s = (pts.front().x() - pts.back().x()) / 200.0;
  ASSERT_GT(s, 0.0);
  const double cx = 0.5 * (pts.front().x() + pts.back().x());
  const double cy = pts.front().y();
  EXPECT_NEAR(pts.back().y(), cy, 0.02);
  EXPECT_NEAR(pts[32].x(), cx, 0.02);
  EXPECT_NEAR(pts[32].y(), cy - 100.0 * s, 0.02);  // y up: above the centre on the page
  for (const Vec2& p : pts) EXPECT_NEAR(std::hypot(p.x() - cx, p.y() - cy), 100.0 * s, 0.03);
}

TEST(RunSvg, EmptyResultIsStillAFigure) {
  const std::string svg = uav::render_run_svg(demo_spec(), demo_path(), uav::Result{});
  EXPECT_TRUE(parses_as_xml(svg, "svg"));
  const std::string low = lower(svg);
  EXPECT_EQ(low.find("nan"), std::string::npos);
  EXPECT_EQ(low.find("inf"), std::string::npos);
  EXPECT_EQ(with_class(elements(svg, "polyline"), "track").size(), 0u);
  EXPECT_EQ(count_class(svg, "sensor"), 0u);
  EXPECT_EQ(count_class(svg, "start"), 0u);
  // The obstacles at their spec poses; nothing moves, so no ghosts.
  EXPECT_EQ(count_class(svg, "obstacle"), 2u);
  EXPECT_EQ(count_class(svg, "ghost"), 0u);
  EXPECT_NE(svg.find("not reached"), std::string::npos);

  // Tiny widths and a spec with nothing in it either.
  uav::ScenarioSpec bare;
  uav::FigureOptions options;
  options.width = -5;
  options.sensor_snapshots = -1;
  options.obstacle_snapshots = -1;
  const std::string svg2 = uav::render_run_svg(bare, demo_path(), uav::Result{}, options);
  EXPECT_TRUE(parses_as_xml(svg2, "svg"));
  EXPECT_EQ(lower(svg2).find("nan"), std::string::npos);
}

TEST(RunSvg, NonFiniteSamplesNeverReachTheOutput) {
  uav::Result r = demo_result();
  r.samples[50].position = {k_nan, k_inf};
  r.samples[50].course = k_nan;
  r.samples[40].course = k_inf;
  r.obstacle_poses[1][60].position = {k_nan, 0.0};
  r.metrics.min_clearance = k_nan;
  r.metrics.cross_track_rms = k_inf;
  uav::FigureOptions options;
  options.sensor_snapshots = 30;  // every avoid sample, 40 and 50 included
  options.obstacle_snapshots = 99;
  const std::string svg = uav::render_run_svg(demo_spec(), demo_path(), r, options);
  EXPECT_TRUE(parses_as_xml(svg, "svg"));
  const std::string low = lower(svg);
  EXPECT_EQ(low.find("nan"), std::string::npos);
  EXPECT_EQ(low.find("inf"), std::string::npos);
}

TEST(RunSvg, EscapesTextAndHonoursTheCaptionOption) {
  uav::ScenarioSpec spec = demo_spec();
  spec.name = "a<b&c";
  spec.description = "\"quoted\" & <tagged>";
  const std::string svg = uav::render_run_svg(spec, demo_path(), demo_result());
  EXPECT_TRUE(parses_as_xml(svg, "svg"));
  EXPECT_NE(svg.find("a&lt;b&amp;c"), std::string::npos);
  EXPECT_NE(svg.find("&quot;quoted&quot; &amp; &lt;tagged&gt;"), std::string::npos);
  EXPECT_EQ(svg.find("<tagged>"), std::string::npos);
  // The caption: metrics of the result.
  EXPECT_NE(svg.find("collision: no"), std::string::npos);
  EXPECT_NE(svg.find("min clearance 12.50 ft"), std::string::npos);
  EXPECT_NE(svg.find("cross-track RMS 31.25 ft, max 100.00 ft"), std::string::npos);
  EXPECT_NE(svg.find("time avoiding 15.00 s"), std::string::npos);
  EXPECT_GE(count_class(svg, "caption"), 1u);
  uav::FigureOptions options;
  options.metrics_caption = false;
  EXPECT_EQ(count_class(uav::render_run_svg(spec, demo_path(), demo_result(), options), "caption"),
            0u);
}

// ---- CSV --------------------------------------------------------------------------------

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(s);
  while (std::getline(in, field, sep)) out.push_back(field);
  return out;
}

TEST(TrajectoryCsv, HeaderRowsAndExactNumbers) {
  const uav::Result r = demo_result();
  const std::string csv = uav::trajectory_csv(r);
  const std::vector<std::string> lines = split(csv, '\n');
  ASSERT_EQ(lines.size(), k_samples + 1);
  EXPECT_EQ(lines[0], "t,x,y,heading,speed,mode,cross_track,nearest");
  for (std::size_t i = 0; i < k_samples; ++i) {
    const std::vector<std::string> f = split(lines[i + 1], ',');
    ASSERT_EQ(f.size(), 8u) << i;
    const uav::Sample& s = r.samples[i];
    // Every number reads back to the very same double.
    EXPECT_EQ(std::strtod(f[0].c_str(), nullptr), s.t) << i;
    EXPECT_EQ(std::strtod(f[1].c_str(), nullptr), s.position.x()) << i;
    EXPECT_EQ(std::strtod(f[2].c_str(), nullptr), s.position.y()) << i;
    EXPECT_EQ(std::strtod(f[3].c_str(), nullptr), s.course) << i;
    EXPECT_EQ(std::strtod(f[4].c_str(), nullptr), s.speed) << i;
    EXPECT_EQ(f[5], i < 30 || i >= 80 ? "track" : i < 60 ? "avoid" : "rejoin") << i;
    EXPECT_EQ(std::strtod(f[6].c_str(), nullptr), s.cross_track) << i;
    if (i < 10) {
      EXPECT_EQ(f[7], "inf") << i;
    } else {
      EXPECT_EQ(std::strtod(f[7].c_str(), nullptr), s.nearest) << i;
    }
  }
  // 0.1 + 0.2 needs 17 significant digits; 1/3 too.
  EXPECT_EQ(split(lines[8], ',')[3], "0.30000000000000004");
  EXPECT_EQ(split(lines[1], ',')[1], "0.33333333333333331");
  EXPECT_EQ(split(lines[1], ',')[0], "0");
}

TEST(TrajectoryCsv, EmptyResultIsTheHeader) {
  EXPECT_EQ(uav::trajectory_csv(uav::Result{}), "t,x,y,heading,speed,mode,cross_track,nearest\n");
}

// ---- JSON -------------------------------------------------------------------------------

TEST(MetricsJson, ParsesWithEveryKey) {
  const nlohmann::json j = nlohmann::json::parse(uav::metrics_json(demo_spec(), demo_result()));
  ASSERT_TRUE(j.is_object());
  for (const char* key : {"name", "model", "collision", "min_clearance", "safety_radius",
                          "clearance_ok", "cross_track_rms", "cross_track_max", "path_length_ratio",
                          "time_to_rejoin", "rejoined", "arrival_time", "arrived", "time_avoiding",
                          "mode_switches", "avoidances", "duration", "episodes", "seed"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j.size(), 19u);
  EXPECT_EQ(j["name"], "demo");
  EXPECT_EQ(j["model"], "unicycle");
  EXPECT_EQ(j["collision"], false);
  EXPECT_EQ(j["min_clearance"].get<double>(), 12.5);
  EXPECT_EQ(j["safety_radius"].get<double>(), 10.0);
  EXPECT_EQ(j["clearance_ok"], true);  // 12.5 >= 10
  EXPECT_EQ(j["cross_track_rms"].get<double>(), 31.25);
  EXPECT_EQ(j["cross_track_max"].get<double>(), 100.0);
  EXPECT_EQ(j["path_length_ratio"].get<double>(), 1.125);
  EXPECT_EQ(j["time_to_rejoin"].get<double>(), 10.0);
  EXPECT_EQ(j["rejoined"], false);
  EXPECT_TRUE(j["arrival_time"].is_null());
  EXPECT_EQ(j["arrived"], false);
  EXPECT_EQ(j["time_avoiding"].get<double>(), 15.0);
  EXPECT_EQ(j["mode_switches"], 3);
  EXPECT_EQ(j["avoidances"], 2);
  EXPECT_EQ(j["duration"].get<double>(), 50.0);
  EXPECT_EQ(j["seed"], 42);
  ASSERT_EQ(j["episodes"].size(), 2u);
  EXPECT_EQ(j["episodes"][0]["start"].get<double>(), 15.0);
  EXPECT_EQ(j["episodes"][0]["end"].get<double>(), 30.0);
  EXPECT_EQ(j["episodes"][0]["rejoined"].get<double>(), 40.0);
  EXPECT_TRUE(j["episodes"][1]["rejoined"].is_null());
}

TEST(MetricsJson, NullsForAbsentAndNonFinite) {
  uav::ScenarioSpec spec = demo_spec();
  spec.model = uav::VehicleModel::paper;
  spec.name = "quote\"back\\slash\nnew";
  spec.seed = 18446744073709551615ull;
  uav::Result r = demo_result();
  r.metrics.time_to_rejoin.reset();
  r.metrics.arrival_time = 0.1 + 0.2;
  r.metrics.min_clearance = 5.0;  // below the safety radius of 10
  r.metrics.cross_track_rms = k_nan;
  r.metrics.cross_track_max = k_inf;
  r.episodes.clear();
  const nlohmann::json j = nlohmann::json::parse(uav::metrics_json(spec, r));
  EXPECT_EQ(j["model"], "paper");
  EXPECT_EQ(j["name"], "quote\"back\\slash\nnew");
  EXPECT_EQ(j["seed"].get<std::uint64_t>(), 18446744073709551615ull);
  EXPECT_TRUE(j["time_to_rejoin"].is_null());
  EXPECT_EQ(j["arrival_time"].get<double>(), 0.1 + 0.2);  // round-trips exactly
  EXPECT_EQ(j["arrived"], true);
  EXPECT_EQ(j["clearance_ok"], false);
  EXPECT_TRUE(j["cross_track_rms"].is_null());
  EXPECT_TRUE(j["cross_track_max"].is_null());
  EXPECT_TRUE(j["episodes"].is_array());
  EXPECT_TRUE(j["episodes"].empty());

  // No obstacles: min clearance is +inf, written null, and the clearance check passes.
  r.metrics.min_clearance = k_inf;
  const nlohmann::json k = nlohmann::json::parse(uav::metrics_json(spec, r));
  EXPECT_TRUE(k["min_clearance"].is_null());
  EXPECT_EQ(k["clearance_ok"], true);

  const nlohmann::json e = nlohmann::json::parse(uav::metrics_json(uav::ScenarioSpec{}, {}));
  EXPECT_EQ(e["collision"], false);
  EXPECT_TRUE(e["episodes"].empty());
}

// ---- HTML -------------------------------------------------------------------------------

TEST(IndexHtml, TableSectionsImagesAndEscaping) {
  uav::ScenarioSpec a = demo_spec();
  uav::ScenarioSpec b = demo_spec();
  b.name = "a<b&c";
  b.description = "x < y & z";
  uav::Result ra = demo_result();
  ra.metrics.arrival_time = 48.0;
  ra.metrics.rejoined = true;
  uav::Result rb = demo_result();
  rb.name = b.name;
  rb.metrics.collision = true;
  rb.metrics.min_clearance = -2.0;
  const std::string html =
      uav::index_html({a, b}, {ra, rb},
                      {{"surfaces/speed.svg", "Table 1 as a surface: v <ft/s>"}, {"turn.svg", ""}});
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("fuzzynav \xe2\x80\x94 UAV path tracking and obstacle avoidance"),
            std::string::npos);
  EXPECT_NE(html.find("<img src=\"demo/figure.svg\""), std::string::npos);
  EXPECT_NE(html.find("<img src=\"a%3Cb%26c/figure.svg\""), std::string::npos);
  EXPECT_NE(html.find("<img src=\"surfaces/speed.svg\""), std::string::npos);
  EXPECT_NE(html.find("<img src=\"turn.svg\""), std::string::npos);
  // Captions: the one given (escaped), else the path.
  EXPECT_NE(html.find("<figcaption>Table 1 as a surface: v &lt;ft/s&gt;</figcaption>"),
            std::string::npos);
  EXPECT_NE(html.find("<figcaption>turn.svg</figcaption>"), std::string::npos);
  // The description once: as the figure's text (the figure shows it), not again as a paragraph.
  EXPECT_NE(html.find("alt=\"run figure of demo: " + a.description + "\""), std::string::npos);
  EXPECT_EQ(html.find("<p>" + a.description), std::string::npos);
  // Each run links its replay and its data, the name percent-encoded.
  for (const std::string file : {"replay.html", "trajectory.csv", "metrics.json"}) {
    EXPECT_NE(html.find("<a href=\"demo/" + file + "\">"), std::string::npos) << file;
    EXPECT_NE(html.find("<a href=\"a%3Cb%26c/" + file + "\">"), std::string::npos) << file;
  }
  // Units in the table header.
  EXPECT_NE(html.find("<th>min clearance / safety radius (ft)</th>"), std::string::npos);
  EXPECT_NE(html.find("<th>time to rejoin (s)</th>"), std::string::npos);
  EXPECT_NE(html.find("Control surfaces"), std::string::npos);
  EXPECT_NE(html.find(">demo<"), std::string::npos);
  EXPECT_NE(html.find("a&lt;b&amp;c"), std::string::npos);
  EXPECT_NE(html.find("x &lt; y &amp; z"), std::string::npos);
  EXPECT_EQ(html.find("a<b&c"), std::string::npos);
  EXPECT_EQ(html.find("x < y"), std::string::npos);
  EXPECT_NE(html.find(a.description), std::string::npos);
  // Self-contained: inline style, no script, nothing fetched.
  EXPECT_NE(html.find("<style>"), std::string::npos);
  EXPECT_EQ(lower(html).find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);
  // Two table rows; the failing checks highlighted: run b's collision and clearance, both
  // runs' arrival or rejoin.
  std::size_t rows = 0;
  for (std::size_t p = html.find("<tr><td>"); p != std::string::npos;
       p = html.find("<tr><td>", p + 1)) {
    ++rows;
  }
  EXPECT_EQ(rows, 2u);
  EXPECT_NE(html.find("<td class=\"fail\">yes</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"fail\">-2.00 / 10.00</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"ok\">12.50 / 10.00</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"ok\">48.00</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"fail\">not reached</td>"), std::string::npos);
  EXPECT_EQ(count_class(html, "fail"), 4u);  // b: collision, clearance, rejoin, arrival; a: none
}

TEST(IndexHtml, SizeMismatchIsAnError) {
  EXPECT_THROW((void)uav::index_html({demo_spec()}, {}, {}), uav::Error);
  const std::string empty = uav::index_html({}, {}, {});
  EXPECT_NE(empty.find("</html>"), std::string::npos);
  EXPECT_EQ(empty.find("Control surfaces"), std::string::npos);
}

}  // namespace
