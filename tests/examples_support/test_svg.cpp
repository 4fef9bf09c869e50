// SPDX-License-Identifier: MIT
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <edem_examples/svg.hpp>
#include "../io/io_test_util.hpp"

using edem::io::test::count_occurrences;
using edem::io::test::xml_structure_problem;
using edem_examples::nice_ticks;
using edem_examples::svg_canvas;
using edem_examples::svg_plot;

namespace {
constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();

std::vector<double> ticks(double lo, double hi, std::size_t max_intervals = 7) {
  return nice_ticks(lo, hi, max_intervals).values;
}
}  // namespace

// The rule under test (see nice_ticks): smallest step in {1,2,5}x10^k such that the
// enclosing ticks floor(lo/step)..ceil(hi/step) span at most max_intervals intervals.
TEST_CASE("io: nice_ticks follows the 1-2-5 rule") {
  // step 1 would need 8 intervals (0..8) > 7, so step 2.
  CHECK(ticks(0, 7.3) == std::vector<double>{0, 2, 4, 6, 8});
  // with room for 10 intervals, step 1 fits: 0..8.
  CHECK(ticks(0, 7.3, 10) == std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7, 8});
  // step 0.1 needs 10; step 0.2 needs 5.
  CHECK(ticks(0, 1) == std::vector<double>{0, 0.2, 0.4, 0.6, 0.8, 1.0});
  // step 0.2 needs 10; 0.5 needs 4.
  CHECK(ticks(-1, 1) == std::vector<double>{-1, -0.5, 0, 0.5, 1});
  CHECK(ticks(0, 100) == std::vector<double>{0, 20, 40, 60, 80, 100});
  // 100 -> 45, 200 -> 23, 500 -> 10 intervals; 1000 -> 5.
  CHECK(ticks(1234, 5678) == std::vector<double>{1000, 2000, 3000, 4000, 5000, 6000});
  // 0.001 -> 16, 0.002 -> -2..7 = 9; 0.005 -> -1..3 = 4.
  CHECK(ticks(-0.003, 0.0125) == std::vector<double>{-0.005, 0, 0.005, 0.01, 0.015});
  // Degenerate ranges are padded by 10 % (or to [-1, 1] at zero).
  CHECK(ticks(3, 3) == std::vector<double>{2.7, 2.8, 2.9, 3.0, 3.1, 3.2, 3.3});
  CHECK(ticks(0, 0) == std::vector<double>{-1, -0.5, 0, 0.5, 1});
  // Ends that are exact ticks do not gain an extra tick from rounding:
  // 0.3 / 0.1 = 2.9999999999999996 and 0.07 / 0.01 = 7.000000000000001.
  CHECK(ticks(0.3, 0.9) == std::vector<double>{0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9});
  CHECK(ticks(0, 0.07) == std::vector<double>{0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07});
}

TEST_CASE("io: nice_ticks labels share their decimals") {
  CHECK(nice_ticks(0, 1).labels ==
        std::vector<std::string>{"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"});
  CHECK(nice_ticks(0, 7.3).labels == std::vector<std::string>{"0", "2", "4", "6", "8"});
  CHECK(nice_ticks(-0.003, 0.0125).labels ==
        std::vector<std::string>{"-0.005", "0.000", "0.005", "0.010", "0.015"});
  CHECK(nice_ticks(0, 3e7).labels.back() == "3e+07");
  CHECK(nice_ticks(0, 1).step == 0.2);
}

TEST_CASE("io: nice_ticks rejects unusable ranges") {
  CHECK_THROWS_AS(nice_ticks(nan_v, 1), std::invalid_argument);
  CHECK_THROWS_AS(nice_ticks(0, std::numeric_limits<double>::infinity()), std::invalid_argument);
  CHECK_THROWS_AS(nice_ticks(2, 1), std::invalid_argument);
  CHECK_THROWS_AS(nice_ticks(0, 1, 0), std::invalid_argument);
}

TEST_CASE("io: svg_plot renders a well-formed plot with series / annotation / reference lines") {
  svg_plot p("Load-slip <nail & screw>", "slip [mm]", "F [kN]");
  const std::vector<double> u{0, 1, 2, 3, 4, 5};
  const std::vector<double> f{0, 2, 3.5, 4, 3.8, 3};
  edem_examples::series_style dots;
  dots.markers = true;
  p.add_series("simulation", u, f, dots);
  p.add_series("test", std::vector<double>{0, 2.5, 5}, std::vector<double>{0, 3.6, 3.1});
  p.annotate(3, 4, "Pmax");
  p.add_hline(3.2, "0.8 Pmax").add_vline(4.5, "u_lim");
  const std::string svg = p.render();
  CHECK(xml_structure_problem(svg, "svg").empty());
  CAPTURE(xml_structure_problem(svg, "svg"));
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK(svg.find("</svg>") != std::string::npos);
  CHECK(count_occurrences(svg, "<polyline") == 2);
  CHECK(svg.find(">Pmax</text>") != std::string::npos);
  CHECK(svg.find(">0.8 Pmax</text>") != std::string::npos);
  CHECK(svg.find(">u_lim</text>") != std::string::npos);
  CHECK(svg.find(">simulation</text>") != std::string::npos);
  CHECK(svg.find("Load-slip &lt;nail &amp; screw&gt;") != std::string::npos);
  CHECK(svg.find("width=\"720\" height=\"480\"") != std::string::npos);
  CHECK(count_occurrences(svg, "stroke-dasharray") == 2);
  // 6 markers of the first series, its legend sample, and the annotation dot.
  CHECK(count_occurrences(svg, "<circle") == 8);
  CHECK(svg.find("nan") == std::string::npos);
}

TEST_CASE("io: svg_plot handles empty / single-point / flat and non-finite series") {
  SUBCASE("no series at all") {
    const std::string svg = svg_plot("empty").render();
    CHECK(xml_structure_problem(svg, "svg").empty());
    CHECK(count_occurrences(svg, "<polyline") == 0);
  }
  SUBCASE("empty series") {
    svg_plot p;
    p.add_series("nothing", std::vector<double>{}, std::vector<double>{});
    const std::string svg = p.render();
    CHECK(xml_structure_problem(svg, "svg").empty());
    CHECK(count_occurrences(svg, "<polyline") == 0);
  }
  SUBCASE("single point becomes a dot") {
    svg_plot p;
    p.add_series("one", std::vector<double>{2.0}, std::vector<double>{5.0});
    const std::string svg = p.render();
    CHECK(xml_structure_problem(svg, "svg").empty());
    CHECK(count_occurrences(svg, "<polyline") == 0);
    CHECK(count_occurrences(svg, "<circle") == 1);
    CHECK(svg.find("nan") == std::string::npos);
    CHECK(svg.find("inf") == std::string::npos);
  }
  SUBCASE("constant series gets a padded range") {
    svg_plot p;
    p.add_series("flat", std::vector<double>{0, 1, 2}, std::vector<double>{7, 7, 7});
    const std::string svg = p.render();
    CHECK(xml_structure_problem(svg, "svg").empty());
    CHECK(count_occurrences(svg, "<polyline") == 1);
    CHECK(svg.find("nan") == std::string::npos);
    CHECK(svg.find(">7.0</text>") != std::string::npos);
  }
  SUBCASE("non-finite points are skipped and break the line") {
    svg_plot p;
    const double inf = std::numeric_limits<double>::infinity();
    p.add_series("gappy", std::vector<double>{0, 1, 2, 3, 4, 5, 6},
                 std::vector<double>{0, 1, nan_v, 3, 4, inf, 6});
    const std::string svg = p.render();
    CHECK(xml_structure_problem(svg, "svg").empty());
    // runs: {0,1} line, {3,4} line, {6} dot
    CHECK(count_occurrences(svg, "<polyline") == 2);
    CHECK(count_occurrences(svg, "<circle") == 1);
    CHECK(svg.find("nan") == std::string::npos);
    CHECK(svg.find("inf") == std::string::npos);
  }
  SUBCASE("all points non-finite") {
    svg_plot p;
    p.add_series("void", std::vector<double>{nan_v}, std::vector<double>{nan_v});
    p.annotate(nan_v, 1.0, "ignored");
    const std::string svg = p.render();
    CHECK(xml_structure_problem(svg, "svg").empty());
    CHECK(svg.find("ignored") == std::string::npos);
  }
}

TEST_CASE("io: svg_plot fixed ranges / legend placement and validation") {
  svg_plot p;
  p.set_x_range(0, 10).set_y_range(-1, 1).set_legend(edem_examples::legend_position::none);
  p.add_series("s", std::vector<double>{0, 20}, std::vector<double>{0, 5});
  const std::string svg = p.render();
  CHECK(xml_structure_problem(svg, "svg").empty());
  CHECK(svg.find("clip-path=\"url(#edem-plot-area)\"") != std::string::npos);
  CHECK(svg.find(">10</text>") != std::string::npos);
  CHECK(svg.find(">12</text>") == std::string::npos);  // ticks stay inside the fixed range
  CHECK(svg.find("class=\"legend\"") == std::string::npos);

  CHECK_THROWS_AS(p.add_series("bad", std::vector<double>{1, 2}, std::vector<double>{1}),
                  std::invalid_argument);
  CHECK_THROWS_AS(p.set_x_range(1, 1), std::invalid_argument);
  CHECK_THROWS_AS(p.set_size(10, 10), std::invalid_argument);
}

TEST_CASE("io: svg_plot save writes the rendered file") {
  edem::io::test::temp_dir dir;
  svg_plot p("t");
  p.add_series("a", std::vector<double>{0, 1}, std::vector<double>{0, 1});
  p.save(dir / "plot.svg");
  CHECK(edem::io::test::read_file(dir / "plot.svg") == p.render());
}

TEST_CASE("io: colour_map endpoints / interpolation and clamping") {
  using edem_examples::colour_map;
  CHECK(colour_map(0.0) == "#440154");
  CHECK(colour_map(0.5) == "#21908d");
  CHECK(colour_map(1.0) == "#fde725");
  CHECK(colour_map(1.0 / 16.0) == "#461767");  // halfway between the first two stops
  CHECK(colour_map(-3.0) == colour_map(0.0));
  CHECK(colour_map(7.0) == colour_map(1.0));
  CHECK_THROWS_AS(colour_map(nan_v), std::invalid_argument);
}

TEST_CASE("io: svg_canvas keeps equal aspect ratio") {
  svg_canvas c(720, 480, 20);
  edem_examples::shape_style grey;
  grey.fill = "#eeeeee";
  // 1 wide, 2 high: height limits the scale to 440/2 = 220 px per unit, centred horizontally.
  c.polygon(std::vector<double>{0, 1, 1, 0}, std::vector<double>{0, 0, 2, 2}, grey);
  c.marker(0.5, 1.0, 4);
  c.text(0.5, 2.0, "top & centre");
  const std::string svg = c.render();
  CHECK(xml_structure_problem(svg, "svg").empty());
  CHECK(svg.find("points=\"250,460 470,460 470,20 250,20\"") != std::string::npos);
  CHECK(svg.find("<circle cx=\"360\" cy=\"240\" r=\"4\"") != std::string::npos);
  CHECK(svg.find(">top &amp; centre</text>") != std::string::npos);
}

TEST_CASE("io: svg_canvas data circles / colour bar / view and validation") {
  svg_canvas c(720, 480, 20);
  c.set_view(0, 10, 0, 10).set_title("wall").set_colour_bar("failure order", 1, 12);
  c.circle(5, 5, 1);
  c.line(0, 0, 10, 10);
  c.polyline(std::vector<double>{0, 5, 10}, std::vector<double>{0, 2, 0});
  for (int i = 0; i < 5; ++i) {
    edem_examples::shape_style s;
    s.fill = edem_examples::colour_map(i / 4.0);
    s.stroke = "none";
    c.marker(i, 0.5, 3, s);
  }
  const std::string svg = c.render();
  CHECK(xml_structure_problem(svg, "svg").empty());
  CHECK(count_occurrences(svg, "<circle") == 6);
  CHECK(count_occurrences(svg, "<polyline") == 1);
  CHECK(count_occurrences(svg, "<line ") == 1);
  CHECK(count_occurrences(svg, "<stop") == 9);
  CHECK(svg.find(">failure order</text>") != std::string::npos);
  CHECK(c.shape_count() == 8);

  CHECK_THROWS_AS(c.line(0, nan_v, 1, 1), std::invalid_argument);
  CHECK_THROWS_AS(c.polygon(std::vector<double>{0, 1}, std::vector<double>{0}),
                  std::invalid_argument);
  CHECK_THROWS_AS(c.circle(0, 0, -1), std::invalid_argument);
  edem_examples::text_style bad;
  bad.anchor = "left";
  CHECK_THROWS_AS(c.text(0, 0, "x", bad), std::invalid_argument);
  CHECK_THROWS_AS(c.set_view(0, 0, 0, 1), std::invalid_argument);
  CHECK(xml_structure_problem(svg_canvas().render(), "svg").empty());
}
