#include "replay/line_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include <stb_easy_font.h>

#include "runtime/json_file.hpp"
#include "rubble/core/assert.hpp"

namespace rubble::replay {
namespace {

struct Rect {
  int x0, y0, x1, y1;  // x1, y1 exclusive
};

constexpr PlotColor kBlack{0, 0, 0}, kGrid{228, 228, 228}, kText{40, 40, 40}, kWhite{255, 255, 255};

void put(render::Image& img, int x, int y, PlotColor c, const Rect& clip) {
  if (x < clip.x0 || y < clip.y0 || x >= clip.x1 || y >= clip.y1) return;
  std::uint8_t* p = img.pixel(x, y);
  p[0] = c[0], p[1] = c[1], p[2] = c[2], p[3] = 255;
}

void fill(render::Image& img, Rect r, PlotColor c, const Rect& clip) {
  for (int y = std::max(r.y0, clip.y0); y < std::min(r.y1, clip.y1); ++y)
    for (int x = std::max(r.x0, clip.x0); x < std::min(r.x1, clip.x1); ++x) put(img, x, y, c, clip);
}

// A thick line by stepping along its longer axis and stamping a square brush.
void line(render::Image& img, double x0, double y0, double x1, double y1, PlotColor c, int thickness,
          const Rect& clip) {
  const double steps = std::max({std::abs(x1 - x0), std::abs(y1 - y0), 1.0});
  const int lo = -(thickness - 1) / 2, hi = thickness / 2;
  for (int i = 0; i <= static_cast<int>(steps); ++i) {
    const double t = i / steps;
    const int x = static_cast<int>(std::lround(x0 + (x1 - x0) * t));
    const int y = static_cast<int>(std::lround(y0 + (y1 - y0) * t));
    fill(img, {x + lo, y + lo, x + hi + 1, y + hi + 1}, c, clip);
  }
}

// stb_easy_font indexes a table by (char - 32): keep to printable ASCII.
std::string printable(const std::string& text) {
  std::string s = text;
  for (char& ch : s)
    if (ch < 32 || ch > 126) ch = '?';
  return s;
}

int text_width(const std::string& text, int scale) {
  std::string s = printable(text);
  return stb_easy_font_width(s.data()) * scale;
}
constexpr int kGlyphHeight = 7;  // stb_easy_font's cap height in font pixels

// Text with its top-left corner at (x, y); vertical text reads bottom to top, starting at (x, y).
void text(render::Image& img, int x, int y, const std::string& str_in, PlotColor c, int scale, bool vertical = false) {
  std::string s = printable(str_in);
  // stb averages ~270 bytes a character but "8" takes more; floats keep the buffer aligned.
  std::vector<float> buffer(s.size() * 256 + 16);
  const int quads = stb_easy_font_print(0.0f, 0.0f, s.data(), nullptr, buffer.data(),
                                        static_cast<int>(buffer.size() * sizeof(float)));
  const Rect all{0, 0, img.width, img.height};
  for (int q = 0; q < quads; ++q) {
    const float* v = &buffer[static_cast<std::size_t>(q) * 16];  // 4 vertices of x, y, z, rgba
    float qx0 = v[0], qy0 = v[1], qx1 = v[0], qy1 = v[1];
    for (int k = 1; k < 4; ++k) {
      qx0 = std::min(qx0, v[k * 4]), qx1 = std::max(qx1, v[k * 4]);
      qy0 = std::min(qy0, v[k * 4 + 1]), qy1 = std::max(qy1, v[k * 4 + 1]);
    }
    const int ax0 = static_cast<int>(qx0) * scale, ax1 = static_cast<int>(qx1) * scale;
    const int ay0 = static_cast<int>(qy0) * scale, ay1 = static_cast<int>(qy1) * scale;
    if (vertical)
      fill(img, {x + ay0, y - ax1, x + ay1, y - ax0}, c, all);
    else
      fill(img, {x + ax0, y + ay0, x + ax1, y + ay1}, c, all);
  }
}

// Tick spacing of 1, 2 or 5 times a power of ten giving about `target` ticks over [lo, hi].
double nice_step(double lo, double hi, int target) {
  const double raw = (hi - lo) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / magnitude;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * magnitude;
}

std::string tick_label(double v, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < step * 1e-6 ? 0.0 : v);
  return buf;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  // An empty or zero-width range becomes a unit one.
  void settle() {
    if (!(lo <= hi)) lo = 0.0, hi = 1.0;
    if (!(hi - lo > 1e-9 * std::max(1.0, std::abs(lo)))) hi = lo + std::max(1.0, std::abs(lo) * 0.1);
  }
};

}  // namespace

PlotColor plot_palette(std::size_t i) {
  static constexpr PlotColor colors[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},  {148, 103, 189},
                                         {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34},
                                         {23, 190, 207}, {214, 39, 40}};
  return colors[i % std::size(colors)];
}

render::Image draw_line_plot(const LinePlot& plot) {
  RUBBLE_ASSERT(plot.width >= 160 && plot.height >= 128, "draw_line_plot: a plot needs at least 160 x 128 pixels");
  render::Image img = render::Image::filled(plot.width, plot.height, 255, 255, 255);
  const int label_scale = 2, tick_scale = 2;
  const Rect area{90, 48, plot.width - 24, plot.height - 64};

  Range xr, yr;
  for (const PlotSeries& s : plot.series) {
    for (const double x : s.x) xr.add(x);
    for (const double y : s.y) yr.add(y);
  }
  for (const PlotBand& b : plot.bands) xr.add(b.x0), xr.add(b.x1);
  for (const PlotLine& l : plot.lines) yr.add(l.y);
  xr.settle();
  if (yr.lo > 0.0 && yr.lo <= yr.hi) yr.lo = 0.0;
  yr.settle();
  // y ends on a tick, with a little room above the highest point.
  const double ystep = nice_step(yr.lo, yr.hi + (yr.hi - yr.lo) * 0.05, 6);
  yr.lo = std::floor(yr.lo / ystep) * ystep;
  yr.hi = std::ceil((yr.hi + (yr.hi - yr.lo) * 0.05) / ystep) * ystep;
  const double xstep = nice_step(xr.lo, xr.hi, 8);

  auto px = [&](double x) { return area.x0 + (x - xr.lo) / (xr.hi - xr.lo) * (area.x1 - 1 - area.x0); };
  auto py = [&](double y) { return area.y1 - 1 - (y - yr.lo) / (yr.hi - yr.lo) * (area.y1 - 1 - area.y0); };

  for (const PlotBand& b : plot.bands)
    fill(img, {static_cast<int>(px(b.x0)), area.y0, static_cast<int>(px(b.x1)), area.y1}, b.color, area);

  // Grid and tick labels.
  const Rect all{0, 0, plot.width, plot.height};
  // Ticks by count, not by adding steps: a step below a value's precision would never advance.
  const int ny = std::min(50, static_cast<int>(std::lround((yr.hi - yr.lo) / ystep)));
  for (int k = 0; k <= ny; ++k) {
    const double y = yr.lo + k * ystep;
    const int yy = static_cast<int>(std::lround(py(y)));
    line(img, area.x0, yy, area.x1 - 1, yy, kGrid, 1, area);
    const std::string label = tick_label(y, ystep);
    text(img, area.x0 - 8 - text_width(label, tick_scale), yy - kGlyphHeight * tick_scale / 2, label, kText,
         tick_scale);
  }
  const double x_first = std::ceil(xr.lo / xstep) * xstep;
  const int nx = std::min(50, static_cast<int>(std::floor((xr.hi - x_first) / xstep + 1e-6)));
  for (int k = 0; k <= nx; ++k) {
    const double x = x_first + k * xstep;
    const int xx = static_cast<int>(std::lround(px(x)));
    line(img, xx, area.y0, xx, area.y1 - 1, kGrid, 1, area);
    line(img, xx, area.y1, xx, area.y1 + 4, kBlack, 1, all);
    const std::string label = tick_label(x, xstep);
    text(img, xx - text_width(label, tick_scale) / 2, area.y1 + 8, label, kText, tick_scale);
  }

  for (const PlotLine& l : plot.lines) {
    const double yy = py(l.y);
    line(img, area.x0, yy, area.x1 - 1, yy, l.color, 2, area);
  }
  for (const PlotSeries& s : plot.series) {
    bool have_last = false;
    double lx = 0.0, ly = 0.0;
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        have_last = false;  // a gap, not a jump across it
        continue;
      }
      const double x = px(s.x[i]), y = py(s.y[i]);
      if (have_last) line(img, lx, ly, x, y, s.color, 2, area);
      else line(img, x, y, x, y, s.color, 3, area);
      lx = x, ly = y, have_last = true;
    }
  }

  // Frame, title, axis labels.
  line(img, area.x0 - 1, area.y0 - 1, area.x1, area.y0 - 1, kBlack, 1, all);
  line(img, area.x0 - 1, area.y1, area.x1, area.y1, kBlack, 1, all);
  line(img, area.x0 - 1, area.y0 - 1, area.x0 - 1, area.y1, kBlack, 1, all);
  line(img, area.x1, area.y0 - 1, area.x1, area.y1, kBlack, 1, all);
  text(img, (plot.width - text_width(plot.title, 3)) / 2, 12, plot.title, kBlack, 3);
  text(img, (area.x0 + area.x1 - text_width(plot.x_label, label_scale)) / 2, plot.height - 24, plot.x_label, kText,
       label_scale);
  text(img, 10, (area.y0 + area.y1 + text_width(plot.y_label, label_scale)) / 2, plot.y_label, kText, label_scale,
       true);

  // Legend, top right inside the plot.
  struct Entry {
    const std::string* name;
    PlotColor color;
    bool box;
  };
  std::vector<Entry> entries;
  for (const PlotSeries& s : plot.series) entries.push_back({&s.name, s.color, false});
  for (const PlotLine& l : plot.lines) entries.push_back({&l.name, l.color, false});
  for (const PlotBand& b : plot.bands) entries.push_back({&b.name, b.color, true});
  std::erase_if(entries, [](const Entry& e) { return e.name->empty(); });
  if (!entries.empty()) {
    int widest = 0;
    for (const Entry& e : entries) widest = std::max(widest, text_width(*e.name, label_scale));
    const int row = 22, w = widest + 46, h = static_cast<int>(entries.size()) * row + 8;
    const Rect box{area.x1 - 8 - w, area.y0 + 8, area.x1 - 8, area.y0 + 8 + h};
    fill(img, box, kWhite, all);
    line(img, box.x0, box.y0, box.x1, box.y0, kGrid, 1, all);
    line(img, box.x0, box.y1, box.x1, box.y1, kGrid, 1, all);
    line(img, box.x0, box.y0, box.x0, box.y1, kGrid, 1, all);
    line(img, box.x1, box.y0, box.x1, box.y1, kGrid, 1, all);
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const int y = box.y0 + 6 + static_cast<int>(i) * row;
      if (entries[i].box) fill(img, {box.x0 + 8, y + 2, box.x0 + 32, y + 14}, entries[i].color, all);
      else line(img, box.x0 + 8, y + 8, box.x0 + 32, y + 8, entries[i].color, 3, all);
      text(img, box.x0 + 38, y + 1, *entries[i].name, kText, label_scale);
    }
  }
  return img;
}

Result<void> write_line_plot(const LinePlot& plot, const std::filesystem::path& path) {
  return runtime::write_png_file(path, draw_line_plot(plot));
}

}  // namespace rubble::replay
