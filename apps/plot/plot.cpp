#include "plot/plot.hpp"

#include "plot/font.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace ballast::apps::plot {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr Rgb kInk{25, 25, 25};
constexpr Rgb kFrame{30, 30, 30};
constexpr Rgb kGrid{222, 222, 222};
constexpr Rgb kGridMinor{241, 241, 241};
constexpr Rgb kLegendBorder{160, 160, 160};
constexpr double kLabelScale = 2.0;  // tick labels, axis titles, legend
constexpr double kTitleScale = 2.0;
constexpr double kScript = 0.7;      // superscript / subscript size relative to the text around it

double capHeight(double scale) { return font::kAscent * scale; }

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("0.", 1) == std::string::npos) s.erase(0, 1);  // no "-0.0"
  return s;
}

}  // namespace

// ---------------------------------------------------------------------------------------------- ticks

double Scale::fraction(double v) const {
  if (!std::isfinite(v)) return kNaN;
  if (!log) return (v - lo) / (hi - lo);
  if (v <= 0.0) return kNaN;
  return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
}

Scale linearScale(double lo, double hi, int maxIntervals) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi)) throw std::invalid_argument("linearScale: needs finite lo < hi");
  if (hi - lo < 1e-12 * std::max(std::abs(lo), std::abs(hi)))
    throw std::invalid_argument("linearScale: range too narrow for the size of its numbers");
  maxIntervals = std::max(maxIntervals, 1);
  const std::array<double, 3> mantissa{1.0, 2.0, 5.0};
  const int e0 = static_cast<int>(std::floor(std::log10((hi - lo) / maxIntervals)));
  double step = 0.0;
  long long k0 = 0, k1 = 0;
  for (int i = 0; step == 0.0; ++i) {
    const double s = mantissa[static_cast<size_t>(i % 3)] * std::pow(10.0, e0 + i / 3);
    const auto a = static_cast<long long>(std::floor(lo / s + 1e-9));
    const auto b = static_cast<long long>(std::ceil(hi / s - 1e-9));
    if (b - a <= maxIntervals) step = s, k0 = a, k1 = b;
  }
  Scale sc;
  sc.lo = static_cast<double>(k0) * step;
  sc.hi = static_cast<double>(k1) * step;
  sc.step = step;
  const double maxAbs = static_cast<double>(std::max(std::llabs(k0), std::llabs(k1))) * step;
  if (maxAbs >= 1e5 || maxAbs < 1e-3) sc.exponent = static_cast<int>(std::floor(std::log10(maxAbs) + 1e-9));
  const double unit = std::pow(10.0, sc.exponent);
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step / unit) + 1e-9)));
  for (long long k = k0; k <= k1; ++k) {
    const double v = static_cast<double>(k) * step;
    sc.ticks.push_back({v, true, fixed(v / unit, decimals)});
  }
  return sc;
}

Scale logScale(double lo, double hi) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo > 0.0 && lo < hi))
    throw std::invalid_argument("logScale: needs finite 0 < lo < hi");
  // Outwards to d * 10^k.
  auto down = [](double v) {
    const double p = std::pow(10.0, std::floor(std::log10(v)));
    return std::max(1.0, std::floor(v / p + 1e-9)) * p;
  };
  auto up = [](double v) {
    const double p = std::pow(10.0, std::floor(std::log10(v)));
    return std::ceil(v / p - 1e-9) * p;
  };
  Scale sc;
  sc.log = true;
  sc.lo = down(lo), sc.hi = up(hi);
  auto firstDecade = [&] { return static_cast<int>(std::ceil(std::log10(sc.lo) - 1e-9)); };
  auto lastDecade = [&] { return static_cast<int>(std::floor(std::log10(sc.hi) + 1e-9)); };
  if (lastDecade() - firstDecade() < 1) {
    sc.lo = std::pow(10.0, std::floor(std::log10(lo) + 1e-9));
    sc.hi = std::pow(10.0, std::ceil(std::log10(hi) - 1e-9));
    if (sc.hi <= sc.lo) sc.hi = 10.0 * sc.lo;
  }
  const int k0 = firstDecade(), k1 = lastDecade();
  const int every = std::max(1, static_cast<int>(std::ceil((k1 - k0 + 1) / 9.0)));
  sc.step = every;
  const double tol = 1e-9;
  for (int k = static_cast<int>(std::floor(std::log10(sc.lo) + tol)); k <= k1; ++k) {
    for (int d = 1; d <= 9; ++d) {
      if (d > 1 && every > 1) break;
      const double v = d * std::pow(10.0, k);
      if (v < sc.lo * (1 - tol) || v > sc.hi * (1 + tol)) continue;
      const bool labelled = d == 1 && ((k % every) + every) % every == 0;
      sc.ticks.push_back({v, labelled, labelled ? "10^{" + std::to_string(k) + "}" : std::string()});
    }
  }
  return sc;
}

// ----------------------------------------------------------------------------------------------- text

namespace {

struct Run {
  std::string text;
  double scale;     // relative to the text's scale
  double baseline;  // offset downwards, in units of the text's scale
};

std::vector<Run> parseMarkup(const std::string& s) {
  std::vector<Run> runs(1, Run{"", 1.0, 0.0});
  for (size_t i = 0; i < s.size(); ++i) {
    if ((s[i] == '^' || s[i] == '_') && i + 1 < s.size() && s[i + 1] == '{') {
      const size_t close = s.find('}', i + 2);
      if (close != std::string::npos) {
        const bool sup = s[i] == '^';
        runs.push_back({s.substr(i + 2, close - i - 2), kScript, sup ? -0.5 * font::kAscent : 0.3 * font::kAscent});
        runs.push_back({"", 1.0, 0.0});
        i = close;
        continue;
      }
    }
    runs.back().text.push_back(s[i]);
  }
  return runs;
}

double markupWidth(const std::vector<Run>& runs, double scale) {
  double w = 0.0, lastSpacing = 0.0;
  for (const Run& r : runs) {
    if (r.text.empty()) continue;
    w += static_cast<double>(r.text.size()) * font::kAdvance * r.scale * scale;
    lastSpacing = (font::kAdvance - font::kColumns) * r.scale * scale;
  }
  return w - lastSpacing;
}

// Coverage of text drawn with the left end of its baseline at (ox, oy) of the mask.
struct Mask {
  int w = 0, h = 0, ox = 0, oy = 0;
  std::vector<float> a;
};

void coverRect(Mask& m, double x0, double y0, double x1, double y1) {
  const int ix0 = std::max(0, static_cast<int>(std::floor(x0))), ix1 = std::min(m.w, static_cast<int>(std::ceil(x1)));
  const int iy0 = std::max(0, static_cast<int>(std::floor(y0))), iy1 = std::min(m.h, static_cast<int>(std::ceil(y1)));
  for (int y = iy0; y < iy1; ++y) {
    const double cy = std::min(y1, y + 1.0) - std::max(y0, static_cast<double>(y));
    for (int x = ix0; x < ix1; ++x) {
      const double cx = std::min(x1, x + 1.0) - std::max(x0, static_cast<double>(x));
      if (cx > 0 && cy > 0) m.a[static_cast<size_t>(y * m.w + x)] += static_cast<float>(cx * cy);
    }
  }
}

Mask textMask(const std::vector<Run>& runs, double scale) {
  double top = 0.0, bottom = 0.0;  // extents about the baseline, downwards positive
  for (const Run& r : runs) {
    if (r.text.empty()) continue;
    top = std::min(top, (r.baseline - font::kAscent * r.scale) * scale);
    bottom = std::max(bottom, (r.baseline + (font::kRows - font::kAscent) * r.scale) * scale);
  }
  Mask m;
  m.ox = 1;
  m.oy = static_cast<int>(std::ceil(-top)) + 1;
  m.w = static_cast<int>(std::ceil(markupWidth(runs, scale))) + 3;
  m.h = m.oy + static_cast<int>(std::ceil(bottom)) + 2;
  m.a.assign(static_cast<size_t>(m.w * m.h), 0.0f);
  double pen = m.ox;
  for (const Run& r : runs) {
    const double s = r.scale * scale;
    const double base = m.oy + r.baseline * scale;
    for (char c : r.text) {
      for (int row = 0; row < font::kRows; ++row)
        for (int col = 0; col < font::kColumns; ++col)
          if (font::ink(c, col, row)) {
            const double x = pen + col * s, y = base + (row - font::kAscent) * s;
            coverRect(m, x, y, x + s, y + s);
          }
      pen += font::kAdvance * s;
    }
  }
  return m;
}

}  // namespace

int textWidth(const std::string& text, double scale) {
  return static_cast<int>(std::ceil(markupWidth(parseMarkup(text), scale) - 1e-9));
}

void drawText(Image& image, const std::string& text, double x, double y, double scale, Rgb colour, HAlign h, VAlign v,
              bool vertical) {
  const auto runs = parseMarkup(text);
  const double width = markupWidth(runs, scale);
  // Where the left end of the baseline goes, in the text's own axes relative to the anchor.
  const double dx = h == HAlign::left ? 0.0 : h == HAlign::centre ? -0.5 * width : -width;
  const double dy = v == VAlign::baseline ? 0.0 : v == VAlign::top ? capHeight(scale) : 0.5 * capHeight(scale);
  const Mask m = textMask(runs, scale);
  const auto bx = static_cast<int>(std::lround(vertical ? x + dy : x + dx));
  const auto by = static_cast<int>(std::lround(vertical ? y - dx : y + dy));
  for (int my = 0; my < m.h; ++my)
    for (int mx = 0; mx < m.w; ++mx) {
      const float a = m.a[static_cast<size_t>(my * m.w + mx)];
      if (a <= 0.0f) continue;
      const int tx = mx - m.ox, ty = my - m.oy;
      if (vertical) image.blend(bx + ty, by - tx - 1, colour, std::min(1.0f, a));
      else image.blend(bx + tx, by + ty, colour, std::min(1.0f, a));
    }
}

// ---------------------------------------------------------------------------------------------- lines

namespace {

double distanceToSegment(double px, double py, const Point& a, const Point& b) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double len2 = ex * ex + ey * ey;
  double t = len2 > 0.0 ? ((px - a.x) * ex + (py - a.y) * ey) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (a.x + t * ex), py - (a.y + t * ey));
}

bool finite(const Point& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// Cuts the segment ab to the box [x0, x1] x [y0, y1] (Liang-Barsky); false when it misses the box. Keeps the
// distance computations below in the range of the image however far off the data lie.
bool clipSegment(Point& a, Point& b, double x0, double y0, double x1, double y1) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  double t0 = 0.0, t1 = 1.0;
  auto edge = [&](double p, double q) {  // the part with p t <= q
    if (p == 0.0) return q >= 0.0;
    const double r = q / p;
    if (p < 0.0) t0 = std::max(t0, r);
    else t1 = std::min(t1, r);
    return t0 <= t1;
  };
  if (!(edge(-dx, a.x - x0) && edge(dx, x1 - a.x) && edge(-dy, a.y - y0) && edge(dy, y1 - a.y))) return false;
  const Point a0 = a;
  a = {a0.x + t0 * dx, a0.y + t0 * dy};
  b = {a0.x + t1 * dx, a0.y + t1 * dy};
  return true;
}

}  // namespace

void drawPolyline(Image& image, const std::vector<Point>& points, Rgb colour, double width, Rect clip) {
  clip.x0 = std::max(clip.x0, 0), clip.y0 = std::max(clip.y0, 0);
  clip.x1 = std::min(clip.x1, image.width()), clip.y1 = std::min(clip.y1, image.height());
  const int w = clip.x1 - clip.x0, h = clip.y1 - clip.y0;
  if (w <= 0 || h <= 0 || points.empty() || !(width > 0.0)) return;
  const double hw = 0.5 * width;
  // The largest coverage of any segment per pixel, blended once: joints and dense points do not darken.
  std::vector<float> mask(static_cast<size_t>(w) * static_cast<size_t>(h), 0.0f);
  int dx0 = clip.x1, dy0 = clip.y1, dx1 = clip.x0, dy1 = clip.y0;  // touched region
  auto segment = [&](Point a, Point b) {
    const double reach = hw + 1.0;
    if (!clipSegment(a, b, clip.x0 - reach, clip.y0 - reach, clip.x1 + reach, clip.y1 + reach)) return;
    auto lo = [](double v, int floorTo, int ceilTo) {
      return static_cast<int>(std::floor(std::clamp(v, floorTo - 1.0, ceilTo + 1.0)));
    };
    const int x0 = std::max(clip.x0, lo(std::min(a.x, b.x) - reach, clip.x0, clip.x1));
    const int x1 = std::min(clip.x1, lo(std::max(a.x, b.x) + reach, clip.x0, clip.x1) + 1);
    const int y0 = std::max(clip.y0, lo(std::min(a.y, b.y) - reach, clip.y0, clip.y1));
    const int y1 = std::min(clip.y1, lo(std::max(a.y, b.y) + reach, clip.y0, clip.y1) + 1);
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const double c = std::clamp(hw + 0.5 - distanceToSegment(x + 0.5, y + 0.5, a, b), 0.0, 1.0);
        if (c <= 0.0) continue;
        float& m = mask[static_cast<size_t>(y - clip.y0) * static_cast<size_t>(w) + static_cast<size_t>(x - clip.x0)];
        m = std::max(m, static_cast<float>(c));
        dx0 = std::min(dx0, x), dx1 = std::max(dx1, x + 1), dy0 = std::min(dy0, y), dy1 = std::max(dy1, y + 1);
      }
  };
  for (size_t i = 0; i < points.size(); ++i) {
    if (!finite(points[i])) continue;
    const bool prev = i > 0 && finite(points[i - 1]);
    const bool next = i + 1 < points.size() && finite(points[i + 1]);
    if (next) segment(points[i], points[i + 1]);
    else if (!prev) segment(points[i], points[i]);
  }
  for (int y = dy0; y < dy1; ++y)
    for (int x = dx0; x < dx1; ++x)
      image.blend(x, y, colour,
                  mask[static_cast<size_t>(y - clip.y0) * static_cast<size_t>(w) + static_cast<size_t>(x - clip.x0)]);
}

// ---------------------------------------------------------------------------------------------- chart

double Layout::px(double xv) const {
  return plot.x0 + 0.5 + x.fraction(xv) * (plot.x1 - plot.x0 - 1);
}
double Layout::py(double yv) const {
  return plot.y1 - 0.5 - y.fraction(yv) * (plot.y1 - plot.y0 - 1);
}

namespace {

constexpr int kPad = 14;        // image border to the outermost text
constexpr int kTickLabelGap = 8;
constexpr int kTitleGap = 12;   // tick labels to the axis title
constexpr int kMajorTick = 7, kMinorTick = 4;
constexpr int kLegendInset = 12, kLegendPad = 10, kLegendSample = 30, kLegendRow = 24;

// Range of the finite data (positive only for a log axis), or nothing.
std::optional<std::pair<double, double>> dataRange(const Chart& c, bool xAxis, bool log) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Series& s : c.series) {
    const auto& v = xAxis ? s.x : s.y;
    const auto& other = xAxis ? s.y : s.x;
    for (size_t i = 0; i < v.size() && i < other.size(); ++i)
      if (std::isfinite(v[i]) && (!log || v[i] > 0.0)) lo = std::min(lo, v[i]), hi = std::max(hi, v[i]);
  }
  if (lo > hi) return std::nullopt;
  return std::make_pair(lo, hi);
}

Scale axisScale(const Chart& c, const Axis& axis, bool xAxis, int maxIntervals) {
  const auto data = dataRange(c, xAxis, axis.log);
  double lo = axis.min.value_or(data ? data->first : (axis.log ? 1.0 : 0.0));
  double hi = axis.max.value_or(data ? data->second : (axis.log ? 10.0 : 1.0));
  if (axis.log) {
    if (!(lo > 0.0) || !std::isfinite(lo)) lo = hi > 0.0 && std::isfinite(hi) ? hi / 10.0 : 1.0;
    if (!(hi > lo) || !std::isfinite(hi)) hi = lo * 10.0;
    if (hi < lo * (1 + 1e-9)) lo /= 2.0, hi *= 2.0;
    return logScale(lo, hi);
  }
  if (!std::isfinite(lo)) lo = 0.0;
  if (!std::isfinite(hi)) hi = lo + 1.0;
  if (hi < lo) std::swap(lo, hi);
  const double tiny = 1e-9 * std::max(std::abs(lo), std::abs(hi));
  if (hi - lo <= tiny) {
    const double d = lo != 0.0 ? 0.1 * std::abs(lo) : 1.0;
    lo -= d, hi += d;
  }
  return linearScale(lo, hi, maxIntervals);
}

int widestLabel(const Scale& s) {
  int w = 0;
  for (const Tick& t : s.ticks)
    if (!t.label.empty()) w = std::max(w, textWidth(t.label, kLabelScale));
  return w;
}

std::string titleWithExponent(const Axis& a, const Scale& s) {
  if (s.log || s.exponent == 0) return a.title;
  return a.title + (a.title.empty() ? "" : "  ") + "x10^{" + std::to_string(s.exponent) + "}";
}

std::vector<const Series*> legendEntries(const Chart& c) {
  std::vector<const Series*> out;
  for (const Series& s : c.series)
    if (!s.label.empty()) out.push_back(&s);
  return out;
}

}  // namespace

Layout layoutChart(const Chart& c) {
  Layout L;
  const int textRows = static_cast<int>(font::kRows * kLabelScale);  // a line of text, descenders included
  const int top = c.title.empty() ? 2 * kPad : kPad + static_cast<int>(capHeight(kTitleScale)) + 2 * kPad;
  const int bottom = kTickLabelGap + static_cast<int>(capHeight(kLabelScale)) + kTitleGap + textRows + kPad;
  const int plotHeight = c.height - top - bottom;
  L.y = axisScale(c, c.y, false, std::clamp(plotHeight / 50, 2, 10));
  const int left = kPad + (c.y.title.empty() ? 0 : textRows + kTitleGap) + widestLabel(L.y) + kTickLabelGap;
  int right = 28;
  int plotWidth = c.width - left - right;
  int maxIntervals = std::clamp(plotWidth / 80, 2, 10);
  for (int pass = 0; pass < 12; ++pass) {
    L.x = axisScale(c, c.x, true, maxIntervals);
    const int labelW = widestLabel(L.x);
    right = std::max(28, labelW / 2 + 8);
    plotWidth = c.width - left - right;
    int labelled = 0;
    for (const Tick& t : L.x.ticks) labelled += t.label.empty() ? 0 : 1;
    if (L.x.log || labelled < 3 || plotWidth / (labelled - 1) >= labelW + 16 || maxIntervals <= 2) break;
    maxIntervals = std::max(2, labelled - 2);
  }
  L.plot = {left, top, c.width - right, c.height - bottom};
  if (L.plot.x1 - L.plot.x0 < 10 || L.plot.y1 - L.plot.y0 < 10)
    throw std::invalid_argument("chart " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                                " too small for its labels");

  // Legend: in the corner of the plot where the series run least.
  const auto entries = legendEntries(c);
  if (!entries.empty()) {
    int labelW = 0;
    for (const Series* s : entries) labelW = std::max(labelW, textWidth(s->label, kLabelScale));
    const int w = 2 * kLegendPad + kLegendSample + 8 + labelW;
    const int h = 2 * kLegendPad + static_cast<int>(entries.size()) * kLegendRow - (kLegendRow - static_cast<int>(capHeight(kLabelScale)));
    const Rect p = L.plot;
    const std::array<Rect, 4> corners{{
        {p.x1 - kLegendInset - w, p.y0 + kLegendInset, p.x1 - kLegendInset, p.y0 + kLegendInset + h},  // top right
        {p.x0 + kLegendInset, p.y0 + kLegendInset, p.x0 + kLegendInset + w, p.y0 + kLegendInset + h},  // top left
        {p.x1 - kLegendInset - w, p.y1 - kLegendInset - h, p.x1 - kLegendInset, p.y1 - kLegendInset},  // bottom right
        {p.x0 + kLegendInset, p.y1 - kLegendInset - h, p.x0 + kLegendInset + w, p.y1 - kLegendInset},  // bottom left
    }};
    std::array<long, 4> hits{};
    for (const Series& s : c.series) {
      Point prev{kNaN, kNaN};
      for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        const Point q{L.px(s.x[i]), L.py(s.y[i])};
        if (!finite(q)) {
          prev = q;
          continue;
        }
        // Samples every 4 px along the segment from the previous point, so long segments count too.
        const double len = finite(prev) ? std::hypot(q.x - prev.x, q.y - prev.y) : 0.0;
        const int n = 1 + static_cast<int>(std::min(2000.0, len / 4.0));
        for (int k = 0; k < n; ++k) {
          const double t = finite(prev) ? (k + 1.0) / n : 1.0;
          const double sx = finite(prev) ? prev.x + t * (q.x - prev.x) : q.x;
          const double sy = finite(prev) ? prev.y + t * (q.y - prev.y) : q.y;
          for (size_t r = 0; r < corners.size(); ++r) {
            const Rect& b = corners[r];
            if (sx >= b.x0 - 4 && sx < b.x1 + 4 && sy >= b.y0 - 4 && sy < b.y1 + 4) ++hits[r];
          }
        }
        prev = q;
      }
    }
    L.legend = corners[static_cast<size_t>(std::min_element(hits.begin(), hits.end()) - hits.begin())];
  }
  return L;
}

Image render(const Chart& c) {
  const Layout L = layoutChart(c);
  Image img(c.width, c.height);
  const Rect p = L.plot;
  auto column = [&](double v) { return static_cast<int>(std::floor(L.px(v))); };
  auto row = [&](double v) { return static_cast<int>(std::floor(L.py(v))); };

  // Grid under everything, then the series inside the frame, then frame, ticks and text on top.
  for (const Tick& t : L.x.ticks) {
    const int x = column(t.value);
    if (x > p.x0 && x < p.x1 - 1) img.fillRect(x, p.y0 + 1, x + 1, p.y1 - 1, t.major ? kGrid : kGridMinor);
  }
  for (const Tick& t : L.y.ticks) {
    const int y = row(t.value);
    if (y > p.y0 && y < p.y1 - 1) img.fillRect(p.x0 + 1, y, p.x1 - 1, y + 1, t.major ? kGrid : kGridMinor);
  }
  const Rect inside{p.x0 + 1, p.y0 + 1, p.x1 - 1, p.y1 - 1};
  for (const Series& s : c.series) {
    std::vector<Point> pts;
    pts.reserve(std::min(s.x.size(), s.y.size()));
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) pts.push_back({L.px(s.x[i]), L.py(s.y[i])});
    drawPolyline(img, pts, s.colour, s.width, inside);
  }
  img.fillRect(p.x0, p.y0, p.x1, p.y0 + 1, kFrame);
  img.fillRect(p.x0, p.y1 - 1, p.x1, p.y1, kFrame);
  img.fillRect(p.x0, p.y0, p.x0 + 1, p.y1, kFrame);
  img.fillRect(p.x1 - 1, p.y0, p.x1, p.y1, kFrame);

  for (const Tick& t : L.x.ticks) {
    const int x = column(t.value), len = t.major ? kMajorTick : kMinorTick;
    img.fillRect(x, p.y1 - 1 - len, x + 1, p.y1 - 1, kFrame);
    img.fillRect(x, p.y0 + 1, x + 1, p.y0 + 1 + len, kFrame);
    if (!t.label.empty())
      drawText(img, t.label, x + 0.5, p.y1 + kTickLabelGap, kLabelScale, kInk, HAlign::centre, VAlign::top);
  }
  for (const Tick& t : L.y.ticks) {
    const int y = row(t.value), len = t.major ? kMajorTick : kMinorTick;
    img.fillRect(p.x0 + 1, y, p.x0 + 1 + len, y + 1, kFrame);
    img.fillRect(p.x1 - 1 - len, y, p.x1 - 1, y + 1, kFrame);
    if (!t.label.empty())
      drawText(img, t.label, p.x0 - kTickLabelGap, y + 0.5, kLabelScale, kInk, HAlign::right, VAlign::middle);
  }

  const std::string xTitle = titleWithExponent(c.x, L.x), yTitle = titleWithExponent(c.y, L.y);
  if (!xTitle.empty())
    drawText(img, xTitle, 0.5 * (p.x0 + p.x1), p.y1 + kTickLabelGap + capHeight(kLabelScale) + kTitleGap, kLabelScale,
             kInk, HAlign::centre, VAlign::top);
  if (!yTitle.empty())
    drawText(img, yTitle, kPad, 0.5 * (p.y0 + p.y1), kLabelScale, kInk, HAlign::centre, VAlign::top, true);
  if (!c.title.empty())  // bold: struck twice, one pixel apart
    for (int dx = 0; dx < 2; ++dx)
      drawText(img, c.title, 0.5 * c.width - 0.5 + dx, kPad, kTitleScale, kInk, HAlign::centre, VAlign::top);

  if (L.legend.x1 > L.legend.x0) {
    const Rect b = L.legend;
    img.fillRect(b.x0, b.y0, b.x1, b.y1, kWhite);
    img.fillRect(b.x0, b.y0, b.x1, b.y0 + 1, kLegendBorder);
    img.fillRect(b.x0, b.y1 - 1, b.x1, b.y1, kLegendBorder);
    img.fillRect(b.x0, b.y0, b.x0 + 1, b.y1, kLegendBorder);
    img.fillRect(b.x1 - 1, b.y0, b.x1, b.y1, kLegendBorder);
    int i = 0;
    for (const Series* s : legendEntries(c)) {
      const double cy = b.y0 + kLegendPad + i * kLegendRow + 0.5 * capHeight(kLabelScale);
      const double x0 = b.x0 + kLegendPad;
      drawPolyline(img, {{x0, cy}, {x0 + kLegendSample, cy}}, s->colour, s->width, b);
      drawText(img, s->label, x0 + kLegendSample + 8, cy, kLabelScale, kInk, HAlign::left, VAlign::middle);
      ++i;
    }
  }
  return img;
}

}  // namespace ballast::apps::plot
