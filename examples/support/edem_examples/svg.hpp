// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <edem/io/atomic_file.hpp>

#include "edem_examples/format.hpp"

/// Dependency-free SVG output for the examples (examples only, not part of the library):
/// `svg_plot` for x-y line plots (load-slip curves and the like, good enough to put in a
/// README) and `svg_canvas` for drawings in data coordinates with equal aspect ratio (wall
/// outlines, nail positions).
namespace edem_examples {

// ---------------------------------------------------------------------------------------
// Axis ticks
// ---------------------------------------------------------------------------------------

/// Tick positions and labels for one axis.
struct axis_ticks {
  std::vector<double> values;       ///< ascending; values.front() <= lo, values.back() >= hi
  std::vector<std::string> labels;  ///< one per value, all with the same number of decimals
  double step = 0.0;
};

namespace detail {

/// 10^n by repeated multiplication: exact for n <= 22, unlike std::pow on some libraries,
/// which matters because tick values are compared with decimal literals.
inline double pow10_int(int n) {
  double r = 1.0;
  for (int i = 0; i < n; ++i) r *= 10.0;
  return r;
}

/// i * m * 10^k, computed so that the result is the double nearest the decimal value
/// (dividing by an exact power of ten instead of multiplying by an inexact 0.1).
inline double scaled_tick(long long i, int m, int k) {
  const double im = static_cast<double>(i) * static_cast<double>(m);
  const double v = k >= 0 ? im * pow10_int(k) : im / pow10_int(-k);
  return v == 0.0 ? 0.0 : v;  // no "-0" labels
}

/// A range too narrow to label (lo == hi, or a width far below the precision of the
/// values) becomes [v - |v|/10, v + |v|/10], or [-1, 1] around 0.
inline void widen_degenerate(double& lo, double& hi) {
  const double mag = std::max(std::abs(lo), std::abs(hi));
  if (hi - lo <= 1e-12 * mag || hi == lo) {
    const double mid = lo + (hi - lo) / 2;
    if (mid == 0.0) {
      lo = -1.0;
      hi = 1.0;
    } else {
      lo = mid - std::abs(mid) / 10;
      hi = mid + std::abs(mid) / 10;
    }
  }
}

}  // namespace detail

/// "Nice" ticks covering [lo, hi]. The rule: the step is the smallest number of the form
/// {1, 2, 5} x 10^k for which the ticks from floor(lo/step)*step to ceil(hi/step)*step span
/// at most `max_intervals` intervals; the first and last tick enclose the range, so an
/// axis drawn from values.front() to values.back() starts and ends on a labelled tick.
/// Examples (max_intervals = 7): [0, 7.3] -> 0 2 4 6 8; [0, 1] -> 0 0.2 ... 1;
/// [-1, 1] -> -1 -0.5 0 0.5 1. A range with lo == hi (or one far below the precision of
/// its values) is padded to [v - |v|/10, v + |v|/10], or to [-1, 1] for v == 0.
/// Labels use max(0, -k) decimals, or the shortest exact form for very large or very
/// small magnitudes (|tick| >= 1e6 or step < 1e-4), where fixed notation gets unreadable.
inline axis_ticks nice_ticks(double lo, double hi, std::size_t max_intervals = 7) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    throw std::invalid_argument("nice_ticks: range [" + detail::format_double(lo) + ", " +
                                detail::format_double(hi) + "] is not finite");
  }
  if (lo > hi) {
    throw std::invalid_argument("nice_ticks: lo = " + detail::format_double(lo) +
                                " is greater than hi = " + detail::format_double(hi));
  }
  if (max_intervals < 1) {
    throw std::invalid_argument("nice_ticks: max_intervals is 0 (expected at least 1)");
  }
  detail::widen_degenerate(lo, hi);
  const double span = hi - lo;
  if (!std::isfinite(span)) {
    throw std::invalid_argument("nice_ticks: range [" + detail::format_double(lo) + ", " +
                                detail::format_double(hi) + "] is too wide to tick");
  }
  static constexpr std::array<int, 3> mantissas{1, 2, 5};
  int k = static_cast<int>(std::floor(std::log10(span / static_cast<double>(max_intervals)))) - 1;
  // The loop ends within a few decades: each decade multiplies the step by 10.
  for (int guard = 0; guard < 64; ++guard, ++k) {
    for (const int m : mantissas) {
      const double step = detail::scaled_tick(1, m, k);
      if (!(step > 0.0) || !std::isfinite(step)) continue;
      // The tolerance keeps ends that are exact ticks from gaining an extra tick
      // through rounding: 0.3 / 0.1 = 2.9999999999999996, 0.07 / 0.01 = 7.000000000000001.
      const double first = std::floor(lo / step + 1e-9);
      const double last = std::ceil(hi / step - 1e-9);
      if (last - first > static_cast<double>(max_intervals)) continue;
      axis_ticks t;
      t.step = step;
      const auto i0 = static_cast<long long>(first);
      const auto i1 = static_cast<long long>(last);
      for (long long i = i0; i <= i1; ++i) t.values.push_back(detail::scaled_tick(i, m, k));
      const double big = std::max(std::abs(t.values.front()), std::abs(t.values.back()));
      const bool shortest = big >= 1e6 || step < 1e-4;
      for (const double v : t.values) {
        std::string s;
        if (shortest) {
          detail::append_double(s, v);
        } else {
          detail::append_fixed(s, v, std::max(0, -k));
        }
        t.labels.push_back(std::move(s));
      }
      return t;
    }
  }
  throw std::invalid_argument("nice_ticks: cannot find ticks for [" + detail::format_double(lo) +
                              ", " + detail::format_double(hi) + "]");
}

// ---------------------------------------------------------------------------------------
// Colours
// ---------------------------------------------------------------------------------------

/// Sequential colour map from dark violet (t = 0) through blue and green to yellow
/// (t = 1), piecewise linear between 9 stops chosen to resemble viridis: lightness rises
/// monotonically, so the order survives greyscale printing and common colour blindness.
/// t is clamped to [0, 1]; NaN throws std::invalid_argument.
inline std::string colour_map(double t) {
  if (std::isnan(t)) {
    throw std::invalid_argument("colour_map: t is NaN (expected a value in [0, 1])");
  }
  static constexpr std::array<std::array<double, 3>, 9> stops{{
      {68, 1, 84},
      {71, 44, 122},
      {59, 81, 139},
      {44, 113, 142},
      {33, 144, 141},
      {39, 173, 129},
      {92, 200, 99},
      {170, 220, 50},
      {253, 231, 37},
  }};
  t = std::clamp(t, 0.0, 1.0);
  const double pos = t * static_cast<double>(stops.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(pos), stops.size() - 2);
  const double f = pos - static_cast<double>(i);
  static constexpr char hex[] = "0123456789abcdef";
  std::string s = "#";
  for (std::size_t c = 0; c < 3; ++c) {
    const double v = stops[i][c] + (stops[i + 1][c] - stops[i][c]) * f;
    const auto b = static_cast<unsigned>(std::clamp(std::lround(v), 0L, 255L));
    s += hex[b >> 4U];
    s += hex[b & 0xFU];
  }
  return s;
}

/// Okabe-Ito colours (distinguishable with the common colour-vision deficiencies),
/// used in order for series that do not name their colour.
inline constexpr std::array<std::string_view, 8> default_palette{
    "#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9", "#000000", "#f0e442"};

namespace detail {

inline void attr(std::string& out, std::string_view name, double v) {
  out += ' ';
  out += name;
  out += "=\"";
  append_coord(out, v);
  out += '"';
}

inline void attr(std::string& out, std::string_view name, std::string_view v) {
  out += ' ';
  out += name;
  out += "=\"";
  append_xml_escaped(out, v);
  out += '"';
}

/// Rough width of a label at `font_px`: sans-serif glyphs average about 0.6 em. Only used
/// to size legend boxes and margins, where a few pixels either way do not matter.
inline double text_width(std::string_view s, double font_px) {
  return 0.6 * font_px * static_cast<double>(utf8_length(s));
}

inline void svg_open(std::string& out, double width, double height) {
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\"";
  attr(out, "width", width);
  attr(out, "height", height);
  out += " viewBox=\"0 0 ";
  append_coord(out, width);
  out += ' ';
  append_coord(out, height);
  out += "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"12\">\n";
  // An explicit background keeps the plot readable on dark-themed pages.
  out += "<rect x=\"0\" y=\"0\"";
  attr(out, "width", width);
  attr(out, "height", height);
  out += " fill=\"#ffffff\"/>\n";
}

inline void text_element(std::string& out, double x, double y, std::string_view text,
                         std::string_view anchor, std::string_view extra = {}) {
  out += "<text";
  attr(out, "x", x);
  attr(out, "y", y);
  if (anchor != "start") attr(out, "text-anchor", anchor);
  if (!extra.empty()) {
    out += ' ';
    out += extra;
  }
  out += '>';
  append_xml_escaped(out, text);
  out += "</text>\n";
}

inline void check_size(double width, double height, std::string_view who) {
  if (!(width >= 100.0 && height >= 100.0) || !std::isfinite(width) || !std::isfinite(height)) {
    throw std::invalid_argument(std::string(who) + ": size " + format_double(width) + " x " +
                                format_double(height) + " px (expected finite values >= 100)");
  }
}

}  // namespace detail

// ---------------------------------------------------------------------------------------
// Line plot
// ---------------------------------------------------------------------------------------

struct series_style {
  std::string colour;          ///< "#rrggbb" or any SVG colour; empty = next palette colour
  double line_width = 2.0;     ///< px
  bool line = true;            ///< false draws markers only (scatter plot)
  bool markers = false;        ///< a dot at every point
  double marker_radius = 3.0;  ///< px
  bool dashed = false;
};

enum class legend_position { automatic, top_left, top_right, bottom_left, bottom_right, none };

/// An x-y line plot with nice axis ticks, grid, legend, point annotations and reference
/// lines. Axis ranges cover all finite series points, annotations and reference lines
/// with a little headroom, unless fixed with set_x_range / set_y_range; ticks are the
/// nice_ticks values that fall inside the axis range. Non-finite points are skipped and break the
/// line there, so a gap in the data shows as a gap (each finite stretch is its own <polyline>); a
/// stretch of a single point is drawn as a dot.
class svg_plot {
 public:
  explicit svg_plot(std::string title = {}, std::string x_label = {}, std::string y_label = {})
      : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)) {}

  svg_plot& set_title(std::string s) {
    title_ = std::move(s);
    return *this;
  }
  svg_plot& set_x_label(std::string s) {
    x_label_ = std::move(s);
    return *this;
  }
  svg_plot& set_y_label(std::string s) {
    y_label_ = std::move(s);
    return *this;
  }
  svg_plot& set_legend(legend_position p) {
    legend_ = p;
    return *this;
  }

  svg_plot& set_size(double width, double height) {
    detail::check_size(width, height, "svg_plot::set_size");
    width_ = width;
    height_ = height;
    return *this;
  }

  svg_plot& set_x_range(double lo, double hi) {
    x_range_ = checked_range(lo, hi, "set_x_range");
    return *this;
  }
  svg_plot& set_y_range(double lo, double hi) {
    y_range_ = checked_range(lo, hi, "set_y_range");
    return *this;
  }

  /// Copies the data. x and y must have the same length.
  svg_plot& add_series(std::string name, std::span<const double> x, std::span<const double> y,
                       series_style style = {}) {
    if (x.size() != y.size()) {
      throw std::invalid_argument("svg_plot::add_series: series '" + name + "' has " +
                                  std::to_string(x.size()) + " x values but " +
                                  std::to_string(y.size()) + " y values");
    }
    if (style.colour.empty()) {
      style.colour = std::string(default_palette[series_.size() % default_palette.size()]);
    }
    series_.push_back(
        {std::move(name), {x.begin(), x.end()}, {y.begin(), y.end()}, std::move(style)});
    return *this;
  }

  /// A labelled marker at (x, y), e.g. the peak load "Pmax". Non-finite points are ignored.
  svg_plot& annotate(double x, double y, std::string label, std::string colour = "#000000") {
    annotations_.push_back({x, y, std::move(label), std::move(colour)});
    return *this;
  }

  /// Dashed reference line across the plot at y (e.g. a design load).
  svg_plot& add_hline(double y, std::string label = {}, std::string colour = "#666666") {
    ref_lines_.push_back({false, y, std::move(label), std::move(colour)});
    return *this;
  }

  /// Dashed reference line across the plot at x (e.g. a slip limit).
  svg_plot& add_vline(double x, std::string label = {}, std::string colour = "#666666") {
    ref_lines_.push_back({true, x, std::move(label), std::move(colour)});
    return *this;
  }

  [[nodiscard]] std::size_t series_count() const noexcept { return series_.size(); }

  [[nodiscard]] std::string render() const {
    const auto [xlo, xhi] = axis_range(true);
    const auto [ylo, yhi] = axis_range(false);
    const axis_ticks xt = ticks_inside(xlo, xhi, x_intervals());
    const axis_ticks yt = ticks_inside(ylo, yhi, y_intervals());

    double widest_label = 0.0;
    for (const auto& l : yt.labels)
      widest_label = std::max(widest_label, detail::text_width(l, 12));
    frame f;
    f.left = (y_label_.empty() ? 14.0 : 34.0) + widest_label + 10.0;
    f.right = width_ - 24.0;
    f.top = title_.empty() ? 20.0 : 44.0;
    f.bottom = height_ - (x_label_.empty() ? 34.0 : 54.0);
    f.xlo = xlo;
    f.xhi = xhi;
    f.ylo = ylo;
    f.yhi = yhi;

    std::string out;
    out.reserve(4096);
    detail::svg_open(out, width_, height_);
    out += "<defs><clipPath id=\"edem-plot-area\"><rect";
    detail::attr(out, "x", f.left);
    detail::attr(out, "y", f.top);
    detail::attr(out, "width", f.right - f.left);
    detail::attr(out, "height", f.bottom - f.top);
    out += "/></clipPath></defs>\n";

    render_axes(out, f, xt, yt);

    out += "<g clip-path=\"url(#edem-plot-area)\">\n";
    for (const auto& r : ref_lines_) {
      if (!std::isfinite(r.value)) continue;
      out += "<line";
      if (r.vertical) {
        const double px = f.px(r.value);
        detail::attr(out, "x1", px);
        detail::attr(out, "y1", f.top);
        detail::attr(out, "x2", px);
        detail::attr(out, "y2", f.bottom);
      } else {
        const double py = f.py(r.value);
        detail::attr(out, "x1", f.left);
        detail::attr(out, "y1", py);
        detail::attr(out, "x2", f.right);
        detail::attr(out, "y2", py);
      }
      detail::attr(out, "stroke", r.colour);
      out += " stroke-width=\"1.5\" stroke-dasharray=\"6 4\"/>\n";
    }
    for (const auto& s : series_) render_series(out, f, s);
    for (const auto& a : annotations_) {
      if (!std::isfinite(a.x) || !std::isfinite(a.y)) continue;
      out += "<circle";
      detail::attr(out, "cx", f.px(a.x));
      detail::attr(out, "cy", f.py(a.y));
      out += " r=\"4.5\"";
      detail::attr(out, "fill", a.colour);
      out += " stroke=\"#ffffff\" stroke-width=\"1.5\"/>\n";
    }
    out += "</g>\n";

    // Labels go outside the clip group so a label near the frame is not cut in half.
    constexpr std::string_view halo = R"(stroke="#ffffff" stroke-width="3" paint-order="stroke")";
    for (const auto& r : ref_lines_) {
      if (!std::isfinite(r.value) || r.label.empty()) continue;
      std::string extra = std::string(halo) + " fill=\"" + detail::xml_escaped(r.colour) + "\"";
      if (r.vertical) {
        const double px = f.px(r.value);
        if (px < f.left || px > f.right) continue;
        const bool near_right = px + detail::text_width(r.label, 12) + 8 > f.right;
        detail::text_element(out, near_right ? px - 4 : px + 4, f.top + 14, r.label,
                             near_right ? "end" : "start", extra);
      } else {
        const double py = f.py(r.value);
        if (py < f.top || py > f.bottom) continue;
        detail::text_element(out, f.right - 4, py < f.top + 16 ? py + 14 : py - 5, r.label, "end",
                             extra);
      }
    }
    for (const auto& a : annotations_) {
      if (!std::isfinite(a.x) || !std::isfinite(a.y) || a.label.empty()) continue;
      const double px = f.px(a.x);
      const double py = f.py(a.y);
      if (px < f.left - 1 || px > f.right + 1 || py < f.top - 1 || py > f.bottom + 1) continue;
      const bool near_right = px + detail::text_width(a.label, 12) + 10 > f.right;
      const double ty = py - 8 < f.top + 12 ? py + 18 : py - 8;
      detail::text_element(out, near_right ? px - 8 : px + 8, ty, a.label,
                           near_right ? "end" : "start",
                           std::string(halo) + " font-weight=\"bold\"");
    }

    render_legend(out, f);

    if (!title_.empty()) {
      detail::text_element(out, (f.left + f.right) / 2, 28, title_, "middle",
                           "font-size=\"16\" font-weight=\"bold\"");
    }
    if (!x_label_.empty()) {
      detail::text_element(out, (f.left + f.right) / 2, height_ - 14, x_label_, "middle",
                           "font-size=\"13\"");
    }
    if (!y_label_.empty()) {
      const double cx = 18;
      const double cy = (f.top + f.bottom) / 2;
      std::string rot = "font-size=\"13\" transform=\"rotate(-90 ";
      detail::append_coord(rot, cx);
      rot += ' ';
      detail::append_coord(rot, cy);
      rot += ")\"";
      detail::text_element(out, cx, cy, y_label_, "middle", rot);
    }
    out += "</svg>\n";
    return out;
  }

  void save(const std::filesystem::path& path) const {
    edem::io::write_file_atomic(path, render());
  }

 private:
  struct series {
    std::string name;
    std::vector<double> x;
    std::vector<double> y;
    series_style style;
  };
  struct annotation {
    double x;
    double y;
    std::string label;
    std::string colour;
  };
  struct ref_line {
    bool vertical;
    double value;
    std::string label;
    std::string colour;
  };
  struct frame {
    double left = 0, right = 0, top = 0, bottom = 0;
    double xlo = 0, xhi = 1, ylo = 0, yhi = 1;
    [[nodiscard]] double px(double x) const {
      return left + (x - xlo) / (xhi - xlo) * (right - left);
    }
    [[nodiscard]] double py(double y) const {
      return bottom - (y - ylo) / (yhi - ylo) * (bottom - top);
    }
  };

  static std::pair<double, double> checked_range(double lo, double hi, std::string_view who) {
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
      throw std::invalid_argument("svg_plot::" + std::string(who) + ": [" +
                                  detail::format_double(lo) + ", " + detail::format_double(hi) +
                                  "] is not a finite range with lo < hi");
    }
    return {lo, hi};
  }

  // At most one interval per ~90 px horizontally (labels need room side by side) and
  // per ~55 px vertically: 8 and 8 at the default 720 x 480.
  [[nodiscard]] std::size_t x_intervals() const {
    return std::clamp(static_cast<std::size_t>(width_ / 90.0), std::size_t{3}, std::size_t{10});
  }
  [[nodiscard]] std::size_t y_intervals() const {
    return std::clamp(static_cast<std::size_t>(height_ / 55.0), std::size_t{3}, std::size_t{10});
  }

  /// The fixed range if one was set; otherwise the data range with 4 % headroom at each
  /// end, so extreme points and peak annotations do not sit on the frame. An end at
  /// exactly 0 gets no headroom: load curves start at the origin and an axis starting
  /// at -0.2 kN would suggest negative loads.
  [[nodiscard]] std::pair<double, double> axis_range(bool x_axis) const {
    const auto& fixed = x_axis ? x_range_ : y_range_;
    if (fixed) return *fixed;
    auto [lo, hi] = data_range(x_axis);
    detail::widen_degenerate(lo, hi);
    const double pad = 0.04 * (hi - lo);
    if (lo != 0.0) lo -= pad;
    if (hi != 0.0) hi += pad;
    return {lo, hi};
  }

  [[nodiscard]] std::pair<double, double> data_range(bool x_axis) const {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    auto take = [&](double v) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    };
    for (const auto& s : series_) {
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) take(x_axis ? s.x[i] : s.y[i]);
      }
    }
    for (const auto& a : annotations_) {
      if (std::isfinite(a.x) && std::isfinite(a.y)) take(x_axis ? a.x : a.y);
    }
    for (const auto& r : ref_lines_) {
      if (std::isfinite(r.value) && r.vertical == x_axis) take(r.value);
    }
    if (lo > hi) return {0.0, 1.0};  // nothing to show: a plain unit range
    return {lo, hi};
  }

  /// The axis spans exactly [lo, hi]; only the nice ticks inside it are drawn.
  static axis_ticks ticks_inside(double lo, double hi, std::size_t max_intervals) {
    const axis_ticks t = nice_ticks(lo, hi, max_intervals);
    axis_ticks inside;
    inside.step = t.step;
    const double tol = 1e-9 * t.step;
    for (std::size_t i = 0; i < t.values.size(); ++i) {
      if (t.values[i] >= lo - tol && t.values[i] <= hi + tol) {
        inside.values.push_back(t.values[i]);
        inside.labels.push_back(t.labels[i]);
      }
    }
    return inside;
  }

  void render_axes(std::string& out, const frame& f, const axis_ticks& xt,
                   const axis_ticks& yt) const {
    out += "<g stroke=\"#e3e3e3\" stroke-width=\"1\">\n";
    for (const double v : xt.values) {
      const double px = f.px(v);
      out += "<line";
      detail::attr(out, "x1", px);
      detail::attr(out, "y1", f.top);
      detail::attr(out, "x2", px);
      detail::attr(out, "y2", f.bottom);
      out += "/>\n";
    }
    for (const double v : yt.values) {
      const double py = f.py(v);
      out += "<line";
      detail::attr(out, "x1", f.left);
      detail::attr(out, "y1", py);
      detail::attr(out, "x2", f.right);
      detail::attr(out, "y2", py);
      out += "/>\n";
    }
    out += "</g>\n<rect";
    detail::attr(out, "x", f.left);
    detail::attr(out, "y", f.top);
    detail::attr(out, "width", f.right - f.left);
    detail::attr(out, "height", f.bottom - f.top);
    out += " fill=\"none\" stroke=\"#333333\" stroke-width=\"1\"/>\n";
    out += "<g fill=\"#333333\">\n";
    for (std::size_t i = 0; i < xt.values.size(); ++i) {
      detail::text_element(out, f.px(xt.values[i]), f.bottom + 17, xt.labels[i], "middle");
    }
    for (std::size_t i = 0; i < yt.values.size(); ++i) {
      detail::text_element(out, f.left - 6, f.py(yt.values[i]) + 4, yt.labels[i], "end");
    }
    out += "</g>\n";
  }

  static void render_dot(std::string& out, double px, double py, double r,
                         const std::string& colour) {
    out += "<circle";
    detail::attr(out, "cx", px);
    detail::attr(out, "cy", py);
    detail::attr(out, "r", r);
    detail::attr(out, "fill", colour);
    out += "/>\n";
  }

  static void render_series(std::string& out, const frame& f, const series& s) {
    const auto& st = s.style;
    std::size_t i = 0;
    const std::size_t n = s.x.size();
    auto finite = [&](std::size_t k) { return std::isfinite(s.x[k]) && std::isfinite(s.y[k]); };
    while (i < n) {
      while (i < n && !finite(i)) ++i;
      std::size_t j = i;
      while (j < n && finite(j)) ++j;
      if (j == i) break;
      if (st.line && j - i >= 2) {
        out += "<polyline fill=\"none\"";
        detail::attr(out, "stroke", st.colour);
        detail::attr(out, "stroke-width", st.line_width);
        out += " stroke-linejoin=\"round\" stroke-linecap=\"round\"";
        if (st.dashed) out += " stroke-dasharray=\"8 5\"";
        out += " points=\"";
        for (std::size_t k = i; k < j; ++k) {
          if (k != i) out += ' ';
          detail::append_coord(out, f.px(s.x[k]));
          out += ',';
          detail::append_coord(out, f.py(s.y[k]));
        }
        out += "\"/>\n";
      }
      if (st.markers || !st.line || j - i == 1) {
        const double r =
            st.markers || !st.line ? st.marker_radius : std::max(st.marker_radius, st.line_width);
        for (std::size_t k = i; k < j; ++k)
          render_dot(out, f.px(s.x[k]), f.py(s.y[k]), r, st.colour);
      }
      i = j;
    }
  }

  void render_legend(std::string& out, const frame& f) const {
    if (legend_ == legend_position::none) return;
    std::vector<const series*> named;
    double text_w = 0.0;
    for (const auto& s : series_) {
      if (s.name.empty()) continue;
      named.push_back(&s);
      text_w = std::max(text_w, detail::text_width(s.name, 12));
    }
    if (named.empty()) return;
    constexpr double row_h = 18.0;
    constexpr double inset = 10.0;
    const double w = 10 + 26 + 6 + text_w + 10;
    const double h = 6 + row_h * static_cast<double>(named.size()) + 4;
    const std::array<std::pair<double, double>, 4> corners{{
        {f.right - inset - w, f.top + inset},         // top right
        {f.left + inset, f.top + inset},              // top left
        {f.right - inset - w, f.bottom - inset - h},  // bottom right
        {f.left + inset, f.bottom - inset - h},       // bottom left
    }};
    std::size_t pick = 0;
    switch (legend_) {
      case legend_position::top_right:
        pick = 0;
        break;
      case legend_position::top_left:
        pick = 1;
        break;
      case legend_position::bottom_right:
        pick = 2;
        break;
      case legend_position::bottom_left:
        pick = 3;
        break;
      default:
        pick = least_covered_corner(f, corners, w, h);
        break;
    }
    const auto [bx, by] = corners[pick];
    out += "<g class=\"legend\">\n<rect";
    detail::attr(out, "x", bx);
    detail::attr(out, "y", by);
    detail::attr(out, "width", w);
    detail::attr(out, "height", h);
    out += " fill=\"#ffffff\" fill-opacity=\"0.85\" stroke=\"#bbbbbb\" stroke-width=\"1\"/>\n";
    for (std::size_t i = 0; i < named.size(); ++i) {
      const auto& st = named[i]->style;
      const double cy = by + 6 + row_h * (static_cast<double>(i) + 0.5);
      if (st.line) {
        out += "<line";
        detail::attr(out, "x1", bx + 10);
        detail::attr(out, "y1", cy);
        detail::attr(out, "x2", bx + 36);
        detail::attr(out, "y2", cy);
        detail::attr(out, "stroke", st.colour);
        detail::attr(out, "stroke-width", st.line_width);
        if (st.dashed) out += " stroke-dasharray=\"8 5\"";
        out += "/>\n";
      }
      if (st.markers || !st.line) render_dot(out, bx + 23, cy, st.marker_radius, st.colour);
      detail::text_element(out, bx + 42, cy + 4, named[i]->name, "start");
    }
    out += "</g>\n";
  }

  /// The corner whose legend box would hide the fewest data points (vertices and
  /// segment midpoints, so sparse lines crossing the box still count).
  std::size_t least_covered_corner(const frame& f,
                                   const std::array<std::pair<double, double>, 4>& corners,
                                   double w, double h) const {
    std::array<std::size_t, 4> hits{};
    auto count = [&](double px, double py) {
      for (std::size_t c = 0; c < 4; ++c) {
        if (px >= corners[c].first && px <= corners[c].first + w && py >= corners[c].second &&
            py <= corners[c].second + h) {
          ++hits[c];
        }
      }
    };
    for (const auto& s : series_) {
      for (std::size_t k = 0; k < s.x.size(); ++k) {
        if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
        count(f.px(s.x[k]), f.py(s.y[k]));
        if (k + 1 < s.x.size() && std::isfinite(s.x[k + 1]) && std::isfinite(s.y[k + 1])) {
          count(f.px((s.x[k] + s.x[k + 1]) / 2), f.py((s.y[k] + s.y[k + 1]) / 2));
        }
      }
    }
    for (const auto& a : annotations_) {
      if (std::isfinite(a.x) && std::isfinite(a.y)) count(f.px(a.x), f.py(a.y));
    }
    std::size_t best = 0;
    for (std::size_t c = 1; c < 4; ++c) {
      if (hits[c] < hits[best]) best = c;
    }
    return best;
  }

  std::string title_;
  std::string x_label_;
  std::string y_label_;
  double width_ = 720.0;
  double height_ = 480.0;
  legend_position legend_ = legend_position::automatic;
  std::optional<std::pair<double, double>> x_range_;
  std::optional<std::pair<double, double>> y_range_;
  std::vector<series> series_;
  std::vector<annotation> annotations_;
  std::vector<ref_line> ref_lines_;
};

// ---------------------------------------------------------------------------------------
// Canvas in data coordinates
// ---------------------------------------------------------------------------------------

struct shape_style {
  std::string stroke = "#000000";  ///< "none" for no outline
  double stroke_width = 1.0;       ///< px, independent of the data scale
  std::string fill = "none";
  double opacity = 1.0;
  bool dashed = false;
};

struct text_style {
  double size = 12.0;  ///< px
  std::string colour = "#000000";
  std::string anchor = "start";  ///< "start", "middle" or "end"
  bool bold = false;
};

/// A drawing in data coordinates (y up) mapped to a fixed-size SVG with equal scale on
/// both axes, so a wall drawn in metres keeps its proportions. The view is the bounding
/// box of everything drawn (circles with their radius; markers and text by their anchor
/// point) unless set_view fixes it. Line widths, marker radii and text sizes are in pixels
/// so they stay legible whatever the data scale. Non-finite coordinates throw
/// std::invalid_argument: unlike plot data, a drawing has no meaningful gap to show.
class svg_canvas {
 public:
  explicit svg_canvas(double width = 720.0, double height = 480.0, double margin = 20.0)
      : width_(width), height_(height), margin_(margin) {
    detail::check_size(width, height, "svg_canvas");
    if (!(margin >= 0.0) || 2 * margin >= std::min(width, height) / 2) {
      throw std::invalid_argument("svg_canvas: margin " + detail::format_double(margin) +
                                  " px (expected >= 0 and below a quarter of the smaller side)");
    }
  }

  svg_canvas& set_title(std::string title) {
    title_ = std::move(title);
    return *this;
  }

  svg_canvas& set_view(double x_min, double x_max, double y_min, double y_max) {
    if (!finite_all({x_min, x_max, y_min, y_max}) || !(x_min < x_max) || !(y_min < y_max)) {
      throw std::invalid_argument(
          "svg_canvas::set_view: [" + detail::format_double(x_min) + ", " +
          detail::format_double(x_max) + "] x [" + detail::format_double(y_min) + ", " +
          detail::format_double(y_max) + "] is not a finite box with min < max");
    }
    view_ = std::array<double, 4>{x_min, x_max, y_min, y_max};
    return *this;
  }

  /// A vertical colour bar at the right edge explaining colour_map(t) over [lo, hi].
  svg_canvas& set_colour_bar(std::string label, double lo, double hi) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
      throw std::invalid_argument("svg_canvas::set_colour_bar: range [" +
                                  detail::format_double(lo) + ", " + detail::format_double(hi) +
                                  "] is not finite");
    }
    colour_bar_ = colour_bar{std::move(label), lo, hi};
    return *this;
  }

  void line(double x1, double y1, double x2, double y2, const shape_style& style = {}) {
    require_finite({x1, y1, x2, y2}, "line");
    shapes_.push_back(
        shape{shape_kind::poly, {x1, x2}, {y1, y2}, false, 0.0, false, {}, style, {}});
  }

  void polyline(std::span<const double> x, std::span<const double> y,
                const shape_style& style = {}) {
    shapes_.push_back(make_poly(x, y, style, false, "polyline"));
  }

  void polygon(std::span<const double> x, std::span<const double> y,
               const shape_style& style = {}) {
    shapes_.push_back(make_poly(x, y, style, true, "polygon"));
  }

  /// Circle with radius in data units (a nail of real diameter).
  void circle(double cx, double cy, double r, const shape_style& style = {}) {
    require_finite({cx, cy, r}, "circle");
    if (r < 0)
      throw std::invalid_argument("svg_canvas::circle: negative radius " +
                                  detail::format_double(r));
    shapes_.push_back(shape{shape_kind::circle, {cx}, {cy}, false, r, false, {}, style, {}});
  }

  /// Dot with radius in pixels (visible at any zoom).
  void marker(double cx, double cy, double r_px, const shape_style& style = {}) {
    require_finite({cx, cy, r_px}, "marker");
    if (r_px < 0)
      throw std::invalid_argument("svg_canvas::marker: negative radius " +
                                  detail::format_double(r_px));
    shapes_.push_back(shape{shape_kind::circle, {cx}, {cy}, false, r_px, true, {}, style, {}});
  }

  void text(double x, double y, std::string s, const text_style& style = {}) {
    require_finite({x, y}, "text");
    if (style.anchor != "start" && style.anchor != "middle" && style.anchor != "end") {
      throw std::invalid_argument("svg_canvas::text: anchor '" + style.anchor +
                                  "' (expected start, middle or end)");
    }
    shapes_.push_back(
        shape{shape_kind::text, {x}, {y}, false, 0.0, false, std::move(s), {}, style});
  }

  [[nodiscard]] std::size_t shape_count() const noexcept { return shapes_.size(); }

  [[nodiscard]] std::string render() const {
    const double bar_w = colour_bar_ ? 90.0 : 0.0;
    const double title_h = title_.empty() ? 0.0 : 30.0;
    const double avail_l = margin_;
    const double avail_r = width_ - margin_ - bar_w;
    const double avail_t = margin_ + title_h;
    const double avail_b = height_ - margin_;

    std::array<double, 4> box = view_ ? *view_ : bounding_box();
    // A degenerate box (one point, or a horizontal line) still needs a finite scale.
    for (std::size_t a = 0; a < 4; a += 2) {
      if (!(box[a + 1] > box[a])) {
        const double pad = box[a] == 0.0 ? 1.0 : std::abs(box[a]) / 10;
        box[a] -= pad;
        box[a + 1] += pad;
      }
    }
    const double sx = (avail_r - avail_l) / (box[1] - box[0]);
    const double sy = (avail_b - avail_t) / (box[3] - box[2]);
    const double s = std::min(sx, sy);
    const double ox = avail_l + ((avail_r - avail_l) - s * (box[1] - box[0])) / 2;
    const double oy = avail_t + ((avail_b - avail_t) - s * (box[3] - box[2])) / 2;
    auto px = [&](double x) { return ox + (x - box[0]) * s; };
    auto py = [&](double y) { return oy + (box[3] - y) * s; };

    std::string out;
    out.reserve(4096);
    detail::svg_open(out, width_, height_);
    for (const auto& v : shapes_) {
      switch (v.kind) {
        case shape_kind::poly:
          out += v.closed ? "<polygon" : (v.x.size() == 2 ? "<line" : "<polyline");
          if (!v.closed && v.x.size() == 2) {
            detail::attr(out, "x1", px(v.x[0]));
            detail::attr(out, "y1", py(v.y[0]));
            detail::attr(out, "x2", px(v.x[1]));
            detail::attr(out, "y2", py(v.y[1]));
          } else {
            out += " points=\"";
            for (std::size_t k = 0; k < v.x.size(); ++k) {
              if (k != 0) out += ' ';
              detail::append_coord(out, px(v.x[k]));
              out += ',';
              detail::append_coord(out, py(v.y[k]));
            }
            out += '"';
          }
          style_attrs(out, v.style);
          out += "/>\n";
          break;
        case shape_kind::circle:
          out += "<circle";
          detail::attr(out, "cx", px(v.x[0]));
          detail::attr(out, "cy", py(v.y[0]));
          detail::attr(out, "r", v.pixels ? v.r : v.r * s);
          style_attrs(out, v.style);
          out += "/>\n";
          break;
        case shape_kind::text: {
          std::string extra = "font-size=\"";
          detail::append_coord(extra, v.font.size);
          extra += "\" fill=\"" + detail::xml_escaped(v.font.colour) + "\"";
          if (v.font.bold) extra += " font-weight=\"bold\"";
          detail::text_element(out, px(v.x[0]), py(v.y[0]), v.text, v.font.anchor, extra);
          break;
        }
      }
    }
    if (colour_bar_) render_colour_bar(out, avail_r + 20, avail_t, avail_b);
    if (!title_.empty()) {
      detail::text_element(out, width_ / 2, margin_ + 18, title_, "middle",
                           "font-size=\"16\" font-weight=\"bold\"");
    }
    out += "</svg>\n";
    return out;
  }

  void save(const std::filesystem::path& path) const {
    edem::io::write_file_atomic(path, render());
  }

 private:
  enum class shape_kind { poly, circle, text };
  // One plain struct rather than a std::variant of three: GCC 12 at -O2 reports false
  // -Wmaybe-uninitialized warnings inside libstdc++'s variant for these types.
  struct shape {
    shape_kind kind;
    std::vector<double> x;  ///< poly points, or the single anchor/centre point
    std::vector<double> y;
    bool closed;  ///< poly: polygon rather than polyline
    double r;     ///< circle radius
    bool pixels;  ///< circle: r in px rather than data units
    std::string text;
    shape_style style;
    text_style font;
  };
  struct colour_bar {
    std::string label;
    double lo;
    double hi;
  };

  static bool finite_all(std::initializer_list<double> vs) {
    return std::all_of(vs.begin(), vs.end(), [](double v) { return std::isfinite(v); });
  }

  static void require_finite(std::initializer_list<double> vs, std::string_view who) {
    if (!finite_all(vs)) {
      throw std::invalid_argument("svg_canvas::" + std::string(who) +
                                  ": non-finite coordinate or size");
    }
  }

  static shape make_poly(std::span<const double> x, std::span<const double> y,
                         const shape_style& style, bool closed, std::string_view who) {
    if (x.size() != y.size()) {
      throw std::invalid_argument("svg_canvas::" + std::string(who) + ": " +
                                  std::to_string(x.size()) + " x values but " +
                                  std::to_string(y.size()) + " y values");
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
        throw std::invalid_argument("svg_canvas::" + std::string(who) + ": point " +
                                    std::to_string(i) + " is not finite");
      }
    }
    return shape{shape_kind::poly,
                 {x.begin(), x.end()},
                 {y.begin(), y.end()},
                 closed,
                 0.0,
                 false,
                 {},
                 style,
                 {}};
  }

  static void style_attrs(std::string& out, const shape_style& st) {
    detail::attr(out, "fill", st.fill);
    detail::attr(out, "stroke", st.stroke);
    detail::attr(out, "stroke-width", st.stroke_width);
    if (st.opacity < 1.0) detail::attr(out, "opacity", std::max(0.0, st.opacity));
    if (st.dashed) out += " stroke-dasharray=\"6 4\"";
    out += " stroke-linejoin=\"round\"";
  }

  [[nodiscard]] std::array<double, 4> bounding_box() const {
    constexpr double inf = std::numeric_limits<double>::infinity();
    std::array<double, 4> b{inf, -inf, inf, -inf};
    auto take = [&](double x, double y, double r) {
      b[0] = std::min(b[0], x - r);
      b[1] = std::max(b[1], x + r);
      b[2] = std::min(b[2], y - r);
      b[3] = std::max(b[3], y + r);
    };
    for (const auto& v : shapes_) {
      const double r = v.kind == shape_kind::circle && !v.pixels ? v.r : 0.0;
      for (std::size_t k = 0; k < v.x.size(); ++k) take(v.x[k], v.y[k], r);
    }
    if (b[0] > b[1]) return {0.0, 1.0, 0.0, 1.0};
    return b;
  }

  void render_colour_bar(std::string& out, double x, double top, double bottom) const {
    const double bar_top = top + 20;
    const double bar_bottom = bottom - 20;
    out += "<defs><linearGradient id=\"edem-colour-bar\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">\n";
    for (int i = 0; i <= 8; ++i) {
      const double t = i / 8.0;
      out += "<stop";
      detail::attr(out, "offset", t);
      detail::attr(out, "stop-color", colour_map(t));
      out += "/>\n";
    }
    out += "</linearGradient></defs>\n<rect";
    detail::attr(out, "x", x);
    detail::attr(out, "y", bar_top);
    out += " width=\"16\"";
    detail::attr(out, "height", std::max(0.0, bar_bottom - bar_top));
    out += " fill=\"url(#edem-colour-bar)\" stroke=\"#333333\" stroke-width=\"1\"/>\n";
    detail::text_element(out, x + 20, bar_top + 10, detail::format_double(colour_bar_->hi),
                         "start");
    detail::text_element(out, x + 20, bar_bottom, detail::format_double(colour_bar_->lo), "start");
    detail::text_element(out, x + 8, bar_top - 8, colour_bar_->label, "middle");
  }

  double width_;
  double height_;
  double margin_;
  std::string title_;
  std::optional<std::array<double, 4>> view_;
  std::optional<colour_bar> colour_bar_;
  std::vector<shape> shapes_;
};

}  // namespace edem_examples
