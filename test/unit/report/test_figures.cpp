// The figures as a reader of a paper sees them: every label on the canvas,
// the run stated, one colour per robot in every figure, one scale for every
// trail panel. rsvg-convert renders them in the system tests.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <algorithm>
#include <string>
#include <vector>

#include "lost/report/report.hpp"

using namespace lost::report;
using lost::core::Vec2;

namespace {

struct Label {
  double x, y;
  std::string anchor, fill, content;
  int size;
};

// An attribute's value in a tag, as text; empty when it has none.
std::string word(const std::string& tag, const char* name) {
  const std::string key = std::string(" ") + name + "=\"";
  const auto at = tag.find(key);
  if (at == std::string::npos) return "";
  const auto from = at + key.size();
  return tag.substr(from, tag.find('"', from) - from);
}
double attribute(const std::string& tag, const char* name, double otherwise = 0.0) {
  const std::string w = word(tag, name);
  return w.empty() ? otherwise : std::stod(w);
}

// Every <text> of an SVG, with where and how it is drawn (no std::regex:
// GCC 12 warns inside it under the sanitizers).
std::vector<Label> labels(const std::string& svg) {
  std::vector<Label> out;
  for (std::size_t at = svg.find("<text "); at != std::string::npos; at = svg.find("<text ", at + 1)) {
    const auto open_end = svg.find('>', at);
    const auto close = svg.find("</text>", open_end);
    const std::string tag = svg.substr(at + 5, open_end - at - 5);
    if (tag.find("rotate(") != std::string::npos) continue;   // the drift figure's vertical axis title
    out.push_back(Label{attribute(tag, "x"), attribute(tag, "y"), word(tag, "text-anchor"), word(tag, "fill"),
                        svg.substr(open_end + 1, close - open_end - 1), static_cast<int>(attribute(tag, "font-size", 12))});
  }
  return out;
}

// The x of every crumb dot (r="1") of one colour.
std::vector<double> dots_x(const std::string& svg, const std::string& colour) {
  std::vector<double> xs;
  const std::string tail = "\" r=\"1\" fill=\"" + colour + "\"";
  for (std::size_t at = svg.find("<circle "); at != std::string::npos; at = svg.find("<circle ", at + 1)) {
    const std::string tag = svg.substr(at, svg.find('>', at) - at);
    if (tag.find(tail) != std::string::npos) xs.push_back(attribute(tag, "cx"));
  }
  return xs;
}

// Each label's box, at an average glyph of 0.6 em (as the figures lay out),
// lies on the canvas.
void expect_all_labels_on_canvas(const std::string& svg, const char* figure) {
  const std::string head = svg.substr(svg.find("<svg"), svg.find('>', svg.find("<svg")) - svg.find("<svg"));
  const double width = attribute(head, "width");
  const double height = attribute(head, "height");
  ASSERT_GT(width, 0) << figure;
  for (const auto& l : labels(svg)) {
    const double w = 0.6 * l.size * static_cast<double>(l.content.size());
    const double x0 = l.anchor == "middle" ? l.x - w / 2 : l.anchor == "end" ? l.x - w : l.x;
    EXPECT_GE(x0, -1.0) << figure << ": '" << l.content << "' is cut on the left";
    EXPECT_LE(x0 + w, width + 1.0) << figure << ": '" << l.content << "' is cut on the right";
    EXPECT_GE(l.y - l.size, -1.0) << figure << ": '" << l.content << "' is cut at the top";
    EXPECT_LE(l.y, height + 1.0) << figure << ": '" << l.content << "' is cut at the bottom";
  }
}

std::string fill_of(const std::string& svg, const std::string& name) {
  for (const auto& l : labels(svg))
    if (l.content == name && !l.fill.empty()) return l.fill;
  return "";
}

// A team of six with long names, out of order, with trails of very different sizes.
struct TeamScene {
  const std::vector<std::string> team{"zebra-with-a-long-name", "ant", "robot-number-three", "bug", "e", "fly-2"};
  const RobotPalette palette{team};
  const std::string run = "office.yaml · policy optimistic · seed 7 · 3 h 0 min of robot time";
  std::vector<std::vector<Vec2>> crumbs, paths;
  std::vector<std::vector<DriftSample>> drift;
  WallGrid grid;
  TeamScene() {
    for (std::size_t r = 0; r < palette.names().size(); ++r) {
      const double size = r == 0 ? 40.0 : 10.0;   // ant's trail is four times the others'
      std::vector<Vec2> c;
      for (int k = 0; k <= 100; ++k) c.push_back(Vec2{size * k / 100.0, 1.0});
      crumbs.push_back(c);
      paths.push_back({Vec2{1.0, 1.0}, Vec2{5.0, 1.0 + static_cast<double>(r)}});
      if (palette.names()[r] != "e") drift.push_back({{0.0, 0.0}, {3600.0, 12.0}});   // every line ends at one value
      else drift.emplace_back();
    }
    grid.width = 200;
    grid.height = 100;
    grid.resolution = 0.1;
    grid.wall.assign(200 * 100, 0);
    for (int c = 0; c < 200; ++c) grid.wall[c] = 1;
  }
  std::string events() const {
    std::vector<std::vector<Visit>> visits(palette.names().size(), {{60.0, 0}, {200.0, 1}});
    return events_svg(palette, visits, {"home", "source"}, 3 * 3600.0, run);
  }
  std::string trails() const { return trails_svg(palette, crumbs, run); }
  std::string map() const {
    return map_svg(grid, {{"home", Vec2{0.2, 9.8}, 1.0}, {"a-place-with-a-long-name", Vec2{19.9, 5.0}, 1.0}}, palette, paths,
                   run);
  }
  std::string drift_figure() const { return drift_svg(palette, drift, "ant", run); }
};

}  // namespace

TEST(Figures, EveryLabelIsOnTheCanvas) {
  TeamScene scene;
  expect_all_labels_on_canvas(scene.events(), "events");
  expect_all_labels_on_canvas(scene.trails(), "trails");
  expect_all_labels_on_canvas(scene.map(), "map");
  expect_all_labels_on_canvas(scene.drift_figure(), "drift");
}

TEST(Figures, EachStatesItsRun) {
  TeamScene scene;
  for (const auto& svg : {scene.events(), scene.trails(), scene.map(), scene.drift_figure()})
    EXPECT_NE(svg.find(">" + scene.run + "<"), std::string::npos);
}

TEST(Figures, ARobotHasOneColourInEveryFigureWhateverTheOrderItCameIn) {
  TeamScene scene;
  const RobotPalette reversed(std::vector<std::string>(scene.team.rbegin(), scene.team.rend()));
  EXPECT_EQ(reversed.names(), scene.palette.names());
  EXPECT_EQ(scene.palette.names().front(), "ant") << "the figures' order is by name";
  std::map<std::string, int> colours_in_use;
  for (const auto& name : scene.team) {
    const std::string colour = scene.palette.colour(name);
    EXPECT_EQ(colour, reversed.colour(name));
    ++colours_in_use[colour];
    for (const auto& svg : {scene.events(), scene.trails(), scene.map()}) EXPECT_EQ(fill_of(svg, name), colour) << name;
  }
  EXPECT_EQ(colours_in_use.size(), scene.team.size()) << "six robots, six colours";
  EXPECT_STREQ(scene.palette.colour("stranger"), "#999999");
}

TEST(Figures, TrailPanelsShareOneScaleWithABar) {
  TeamScene scene;
  const std::string svg = scene.trails();
  // Each panel's bar says the same length.
  std::vector<std::string> bars;
  for (const auto& l : labels(svg))
    if (l.content.size() > 2 && l.content.substr(l.content.size() - 2) == " m") bars.push_back(l.content);
  ASSERT_EQ(bars.size(), scene.palette.names().size());
  for (const auto& b : bars) EXPECT_EQ(b, bars.front());
  // ant's 40 m trail spans four times the width of bug's 10 m one.
  const auto spread = [&](const std::string& colour) {
    const auto xs = dots_x(svg, colour);
    return xs.empty() ? 0.0 : *std::max_element(xs.begin(), xs.end()) - *std::min_element(xs.begin(), xs.end());
  };
  EXPECT_NEAR(spread(scene.palette.colour("ant")) / spread(scene.palette.colour("bug")), 4.0, 0.05);
  EXPECT_NE(svg.find("the frame's origin"), std::string::npos) << "the origin marker is explained";
}

TEST(Figures, DriftLabelsLineEndsApartAndNamesARobotWithNoFrame) {
  TeamScene scene;
  const std::string svg = scene.drift_figure();
  std::vector<double> ends;
  for (const auto& l : labels(svg))
    for (const auto& name : scene.palette.names())
      if (l.content == name) ends.push_back(l.y);
  ASSERT_EQ(ends.size(), 5u) << "five lines, each named once at its end";
  std::sort(ends.begin(), ends.end());
  for (std::size_t k = 1; k < ends.size(); ++k) EXPECT_GE(ends[k] - ends[k - 1], 13.9) << "labels overlap";
  EXPECT_NE(svg.find("no frame yet for e (fewer than two Places in common with ant)"), std::string::npos);
  EXPECT_NE(svg.find("rotation (degrees)"), std::string::npos);
  EXPECT_NE(svg.find("robot time (min)"), std::string::npos);
  EXPECT_NE(drift_svg(scene.palette, {}, "", scene.run).find("no reference robot yet"), std::string::npos);
}

TEST(Figures, TableIIsInTheFiguresOrder) {
  const std::vector<RobotLife> lives{{"tanis", 0, 60, 1}, {"ant", 0, 60, 1}, {"fly", 0, 60, 1}};
  const auto stats = team_stats({}, lives, 60.0);
  ASSERT_EQ(stats.per_robot.size(), 3u);
  EXPECT_EQ(stats.per_robot[0].name, "ant");
  EXPECT_EQ(stats.per_robot[2].name, "tanis");
  EXPECT_EQ(robot_time_span(25 * 60.0), "25 min of robot time");
  EXPECT_EQ(robot_time_span(3 * 3600.0), "3 h 0 min of robot time");
}
