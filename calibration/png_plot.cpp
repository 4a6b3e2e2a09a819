#include "calibration/png_plot.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/atomic_file.h"
#include "calibration/bitmap_font.h"
#include "core/error.h"

namespace twin::calibration {
namespace {

class Canvas {
 public:
  Canvas(int w, int h) : w_(w), h_(h), px_(static_cast<std::size_t>(w) * h * 3, 255) {}
  void set(int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
    std::uint8_t* p = &px_[(static_cast<std::size_t>(y) * w_ + x) * 3];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }
  void dot(int x, int y, Rgb c, int t) {
    for (int dy = -(t - 1) / 2; dy <= t / 2; ++dy)
      for (int dx = -(t - 1) / 2; dx <= t / 2; ++dx) set(x + dx, y + dy, c);
  }
  // Bresenham, clipped to a box so lines never draw over the tick labels.
  void line(int x0, int y0, int x1, int y1, Rgb c, int t, int bx0, int by0, int bx1, int by1) {
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int err = dx + dy;
    for (int guard = 0; guard < 100000; ++guard) {
      if (x0 >= bx0 && x0 <= bx1 && y0 >= by0 && y0 <= by1) dot(x0, y0, c, t);
      if (x0 == x1 && y0 == y1) break;
      const int e2 = 2 * err;
      if (e2 >= dy) {
        err += dy;
        x0 += sx;
      }
      if (e2 <= dx) {
        err += dx;
        y0 += sy;
      }
    }
  }
  void text(int x, int y, const std::string& s, Rgb c) {
    for (char ch : s) {
      const std::uint8_t* cols = glyphColumns(ch);
      for (int cx = 0; cx < kGlyphWidth; ++cx)
        for (int cy = 0; cy < kGlyphHeight; ++cy)
          if (cols[cx] & (1u << cy)) set(x + cx, y + cy, c);
      x += kGlyphWidth + 1;
    }
  }
  static int textWidth(const std::string& s) { return static_cast<int>(s.size()) * (kGlyphWidth + 1); }
  std::vector<std::uint8_t>& pixels() { return px_; }

 private:
  int w_, h_;
  std::vector<std::uint8_t> px_;
};

std::string tickLabel(double v, double step) {
  char buf[32];
  if (std::abs(v) < 1e-12 * std::max(1.0, step)) v = 0;
  const double a = std::max(std::abs(v), step);
  if (a >= 1e5 || a < 1e-3) {
    std::snprintf(buf, sizeof buf, "%.2g", v);
  } else {
    const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", std::min(decimals, 4), v);
  }
  return buf;
}

void pngWrite(png_structp png, png_bytep data, png_size_t len) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + len);
}
void pngFlush(png_structp) {}

}  // namespace

Rgb seriesColor(int i) {
  static const Rgb palette[] = {{31, 119, 180}, {214, 39, 40},  {44, 160, 44},  {255, 127, 14}, {148, 103, 189},
                                {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};
  return palette[static_cast<std::size_t>(i) % 10];
}

std::vector<double> niceTicks(double lo, double hi, int target) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step) ticks.push_back(t);
  return ticks;
}

PlotFigure::PlotFigure(int w, int h, std::string title, std::string xl, std::string yl)
    : width_(w), height_(h), title_(std::move(title)), x_label_(std::move(xl)), y_label_(std::move(yl)) {
  TWIN_DEMAND(w >= 120 && h >= 100, "figure too small");
}

void PlotFigure::addLine(const std::vector<double>& x, const std::vector<double>& y, Rgb c, int t, const std::string& legend) {
  series_.push_back({Series::Line, x, y, {}, c, t, legend});
}
void PlotFigure::addPoints(const std::vector<double>& x, const std::vector<double>& y, Rgb c, int r, const std::string& legend) {
  series_.push_back({Series::Points, x, y, {}, c, r, legend});
}
void PlotFigure::addIntervals(const std::vector<double>& x, const std::vector<double>& lo, const std::vector<double>& hi, Rgb c) {
  series_.push_back({Series::Intervals, x, lo, hi, c, 1, ""});
}
void PlotFigure::setRanges(double x0, double x1, double y0, double y1) {
  fixed_ranges_ = true;
  fx0_ = x0;
  fx1_ = x1;
  fy0_ = y0;
  fy1_ = y1;
}

void PlotFigure::ranges(double& x0, double& x1, double& y0, double& y1) const {
  if (fixed_ranges_) {
    x0 = fx0_, x1 = fx1_, y0 = fy0_, y1 = fy1_;
    return;
  }
  x0 = y0 = std::numeric_limits<double>::infinity();
  x1 = y1 = -std::numeric_limits<double>::infinity();
  for (const Series& s : series_) {
    for (double v : s.x) if (std::isfinite(v)) x0 = std::min(x0, v), x1 = std::max(x1, v);
    for (double v : s.y) if (std::isfinite(v)) y0 = std::min(y0, v), y1 = std::max(y1, v);
    for (double v : s.y2) if (std::isfinite(v)) y0 = std::min(y0, v), y1 = std::max(y1, v);
  }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 <= y0) y1 = y0 + 1;
  const double px = 0.04 * (x1 - x0), py = 0.06 * (y1 - y0);
  x0 -= px, x1 += px, y0 -= py, y1 += py;
}

std::vector<std::uint8_t> PlotFigure::renderRgb() const {
  Canvas cv(width_, height_);
  double x0, x1, y0, y1;
  ranges(x0, x1, y0, y1);
  const int left = 64, right = width_ - 16, top = 32, bottom = height_ - 40;
  auto X = [&](double v) { return left + static_cast<int>(std::lround((v - x0) / (x1 - x0) * (right - left))); };
  auto Y = [&](double v) { return bottom - static_cast<int>(std::lround((v - y0) / (y1 - y0) * (bottom - top))); };
  const Rgb black{0, 0, 0}, grid{225, 225, 225};
  const std::vector<double> xt = niceTicks(x0, x1), yt = niceTicks(y0, y1);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
  for (double t : xt) {
    cv.line(X(t), top, X(t), bottom, grid, 1, left, top, right, bottom);
    const std::string s = tickLabel(t, xstep);
    cv.text(X(t) - Canvas::textWidth(s) / 2, bottom + 6, s, black);
  }
  for (double t : yt) {
    cv.line(left, Y(t), right, Y(t), grid, 1, left, top, right, bottom);
    const std::string s = tickLabel(t, ystep);
    cv.text(left - 6 - Canvas::textWidth(s), Y(t) - kGlyphHeight / 2, s, black);
  }
  const int W = width_, H = height_;
  cv.line(left, top, right, top, black, 1, 0, 0, W, H);
  cv.line(left, bottom, right, bottom, black, 1, 0, 0, W, H);
  cv.line(left, top, left, bottom, black, 1, 0, 0, W, H);
  cv.line(right, top, right, bottom, black, 1, 0, 0, W, H);
  cv.text((width_ - Canvas::textWidth(title_)) / 2, 8, title_, black);
  cv.text((left + right - Canvas::textWidth(x_label_)) / 2, height_ - 16, x_label_, black);
  // The y label sits above the axis box, left-aligned: no rotated text needed.
  cv.text(left + 2, top - 11, y_label_, black);
  int legend_y = top + 6;
  for (const Series& s : series_) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (s.kind == Series::Line) {
      for (std::size_t i = 1; i < n; ++i) {
        if (!std::isfinite(s.y[i - 1]) || !std::isfinite(s.y[i])) continue;
        cv.line(X(s.x[i - 1]), Y(s.y[i - 1]), X(s.x[i]), Y(s.y[i]), s.color, s.size, left, top, right, bottom);
      }
    } else if (s.kind == Series::Points) {
      for (std::size_t i = 0; i < n; ++i) {
        const int px = X(s.x[i]), py = Y(s.y[i]);
        if (px < left || px > right || py < top || py > bottom) continue;
        cv.dot(px, py, s.color, 2 * s.size + 1);
      }
    } else {
      for (std::size_t i = 0; i < n && i < s.y2.size(); ++i) {
        cv.line(X(s.x[i]), Y(s.y[i]), X(s.x[i]), Y(s.y2[i]), s.color, 1, left, top, right, bottom);
      }
    }
    if (!s.legend.empty()) {
      const int lx = right - 8 - Canvas::textWidth(s.legend) - 16;
      cv.line(lx, legend_y + 3, lx + 10, legend_y + 3, s.color, 3, 0, 0, W, H);
      cv.text(lx + 14, legend_y, s.legend, black);
      legend_y += 11;
    }
  }
  return std::move(cv.pixels());
}

std::vector<std::uint8_t> encodeRgbPng(const std::vector<std::uint8_t>& rgb, int w, int h) {
  TWIN_DEMAND(rgb.size() == static_cast<std::size_t>(w) * h * 3, "pixel buffer size mismatch");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) throw InvariantError("libpng: cannot create write structs");
  std::vector<std::uint8_t> out;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw InvariantError("libpng: encoding failed");
  }
  png_set_write_fn(png, &out, pngWrite, pngFlush);
  png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < h; ++y) {
    png_write_row(png, const_cast<png_bytep>(&rgb[static_cast<std::size_t>(y) * w * 3]));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

std::vector<std::uint8_t> PlotFigure::encodePng() const { return encodeRgbPng(renderRgb(), width_, height_); }

void PlotFigure::savePng(const std::string& path) const { writeBytesAtomically(path, encodePng()); }

}  // namespace twin::calibration
