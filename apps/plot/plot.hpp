// A small line-chart renderer: linear or log-10 axes with nice ticks, axis and chart titles, several
// series with a legend, anti-aliased lines clipped to the plot area, text in the built-in bitmap font.
// Free functions over value types; render(chart) gives an Image for writePng (plot/png.hpp).
#pragma once

#include "plot/png.hpp"

#include <optional>
#include <string>
#include <vector>

namespace ballast::apps::plot {

// ---------------------------------------------------------------------------------------------- ticks

struct Tick {
  double value = 0.0;
  bool major = true;
  std::string label;  // empty for minor ticks; may hold superscript markup, e.g. "10^{5}"
};

struct Scale {
  double lo = 0.0, hi = 1.0;  // axis range in data units
  bool log = false;
  double step = 1.0;          // linear: tick spacing; log: decades from one labelled tick to the next
  int exponent = 0;           // linear: labels show value / 10^exponent (said beside the axis title)
  std::vector<Tick> ticks;    // ascending, all inside [lo, hi]

  // Position of v along the axis: 0 at lo, 1 at hi (in log10 for log scales); NaN when v is not finite
  // or, on a log scale, not positive.
  double fraction(double v) const;
};

// Linear ticks at k * step, step one of 1, 2, 5 times a power of ten: the smallest step for which the
// range, widened outwards to multiples of the step, holds at most maxIntervals steps. The scale's range
// is that widened range. Labels have the decimals the step needs; when the largest |tick| is >= 1e5 or
// below 1e-3 they are divided by a common power of ten (Scale::exponent). Requires lo < hi, finite.
Scale linearScale(double lo, double hi, int maxIntervals = 8);

// Log-10 ticks: the range is widened outwards to the nearest d * 10^k (d = 1..9), or to whole decades when
// fewer than two decades would fall inside; major ticks at the decades, labelled "10^{k}", every
// ceil(decades / 8)-th decade labelled; minor ticks at 2..9 * 10^k when every decade is labelled.
// Requires 0 < lo < hi, finite.
Scale logScale(double lo, double hi);

// ----------------------------------------------------------------------------------------------- text

// Text is printable ASCII; "^{...}" sets a superscript and "_{...}" a subscript, anything else is literal.
// scale: font pixels per glyph cell (2 gives capitals 14 px tall). Integer scales at integer positions are
// crisp; others are anti-aliased.
enum class HAlign { left, centre, right };
enum class VAlign { top, middle, baseline };  // top/middle of the capitals, or the baseline

int textWidth(const std::string& text, double scale);
// Draws with the anchor point (x, y); vertical = rotated a quarter turn anticlockwise (reads upwards),
// the alignment then taken along the text's own axes.
void drawText(Image& image, const std::string& text, double x, double y, double scale, Rgb colour,
              HAlign h = HAlign::left, VAlign v = VAlign::baseline, bool vertical = false);

// ---------------------------------------------------------------------------------------------- lines

struct Point {
  double x = 0.0, y = 0.0;  // pixel coordinates, (0, 0) the top-left corner of the top-left pixel
};
struct Rect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pixels [x0, x1) x [y0, y1)
};

// Anti-aliased polyline `width` pixels wide with round joins and caps, drawn only inside `clip`. A point
// with a non-finite coordinate breaks the line; a lone point between breaks is drawn as a dot.
void drawPolyline(Image& image, const std::vector<Point>& points, Rgb colour, double width, Rect clip);

// ---------------------------------------------------------------------------------------------- chart

struct Series {
  std::string label;  // legend text; series with an empty label stay out of the legend
  std::vector<double> x, y;
  Rgb colour{31, 90, 180};
  double width = 2.0;  // line width in pixels
};

struct Axis {
  std::string title;
  bool log = false;
  std::optional<double> min, max;  // unset: from the data (finite values, positive ones on a log axis)
};

struct Chart {
  std::string title;
  Axis x, y;
  std::vector<Series> series;
  int width = 800, height = 600;
};

struct Layout {
  Rect plot;        // the frame; data map onto the centres of its outermost pixels
  Scale x, y;
  Rect legend;      // empty (x0 == x1) without a legend

  double px(double xv) const;  // pixel x of a data x (NaN off a log axis' domain)
  double py(double yv) const;
};

Layout layoutChart(const Chart& chart);
Image render(const Chart& chart);

}  // namespace ballast::apps::plot
