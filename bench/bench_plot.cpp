// bench_plot: the log-log scaling plot of docs/performance.md, drawn without any plotting
// library (io/png_write.h only, so the benchmark suite needs nothing beyond the build).
//
//   bench_plot SCALING.tsv OUT.png
//
// SCALING.tsv: the lines of `bench_perf size N` (column 2 triangles, 4 threads, 6 median
// seconds; lines starting with '#' are skipped). Draws seconds against triangles on
// log-log axes, one polyline per thread count (1: blue, 2: orange, other: grey), a dashed
// grey line of slope 1 (linear time) through the first 1-thread point, and decade ticks
// labelled with a built-in 3x5 pixel font (10k, 100k, 1M; 0.01 s ... 100 s).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io/png_write.h"

namespace {

using Color = std::array<std::uint8_t, 3>;

struct Canvas {
  whet::RgbImage img;
  explicit Canvas(int w, int h) : img(w, h) {}
  void put(int x, int y, Color c) {
    if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) +
                               static_cast<std::size_t>(x));
    img.pixels[i] = c[0];
    img.pixels[i + 1] = c[1];
    img.pixels[i + 2] = c[2];
  }
  void dot(int x, int y, Color c, int r) {
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (dx * dx + dy * dy <= r * r) put(x + dx, y + dy, c);
  }
  void line(double x0, double y0, double x1, double y1, Color c, int width = 1, int dash = 0) {
    const int n = static_cast<int>(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
    for (int i = 0; i <= n; ++i) {
      if (dash > 0 && (i / dash) % 2) continue;
      const double t = static_cast<double>(i) / n;
      dot(static_cast<int>(std::lround(x0 + t * (x1 - x0))), static_cast<int>(std::lround(y0 + t * (y1 - y0))), c,
          width / 2);
    }
  }
  // 3x5 glyphs, scaled by s.
  void text(int x, int y, const std::string& s, Color c, int scale = 2) {
    static const std::map<char, std::array<const char*, 5>> font = {
        {'0', {"111", "101", "101", "101", "111"}}, {'1', {"010", "110", "010", "010", "111"}},
        {'2', {"111", "001", "111", "100", "111"}}, {'3', {"111", "001", "111", "001", "111"}},
        {'4', {"101", "101", "111", "001", "001"}}, {'5', {"111", "100", "111", "001", "111"}},
        {'6', {"111", "100", "111", "101", "111"}}, {'7', {"111", "001", "010", "010", "010"}},
        {'8', {"111", "101", "111", "101", "111"}}, {'9', {"111", "101", "111", "001", "111"}},
        {'.', {"000", "000", "000", "000", "010"}}, {'k', {"100", "101", "110", "101", "101"}},
        {'M', {"101", "111", "111", "101", "101"}}, {'s', {"000", "011", "110", "011", "110"}},
        {'t', {"010", "111", "010", "010", "011"}}, {'h', {"100", "100", "111", "101", "101"}},
        {'r', {"000", "110", "101", "100", "100"}}, {'i', {"010", "000", "010", "010", "010"}},
        {'a', {"000", "111", "011", "101", "111"}}, {'n', {"000", "110", "101", "101", "101"}},
        {'g', {"111", "101", "111", "001", "111"}}, {'l', {"010", "010", "010", "010", "011"}},
        {'e', {"111", "101", "111", "100", "111"}}, {'d', {"001", "001", "111", "101", "111"}},
        {'=', {"000", "111", "000", "111", "000"}}, {' ', {"000", "000", "000", "000", "000"}},
        {'/', {"001", "001", "010", "100", "100"}},
        {'x', {"000", "101", "010", "101", "000"}}, {'p', {"000", "111", "101", "111", "100"}},
        {'o', {"000", "111", "101", "101", "111"}}, {'c', {"000", "111", "100", "100", "111"}},
        {'u', {"000", "101", "101", "101", "111"}}, {'m', {"000", "111", "111", "101", "101"}},
        {'w', {"000", "101", "101", "111", "111"}}, {'v', {"000", "101", "101", "101", "010"}},
        {'b', {"100", "100", "111", "101", "111"}}, {'-', {"000", "000", "111", "000", "000"}}};
    for (const char ch : s) {
      const auto it = font.find(ch);
      if (it != font.end())
        for (int r = 0; r < 5; ++r)
          for (int col = 0; col < 3; ++col)
            if (it->second[static_cast<std::size_t>(r)][col] == '1')
              for (int a = 0; a < scale; ++a)
                for (int b = 0; b < scale; ++b) put(x + col * scale + a, y + r * scale + b, c);
      x += 4 * scale;
    }
  }
};

std::string decade_label(double v, bool seconds) {
  if (seconds) {
    char b[32];
    if (v >= 1.0) std::snprintf(b, sizeof b, "%.0fs", v);
    else std::snprintf(b, sizeof b, "%gs", v);
    return b;
  }
  if (v >= 1e6) return std::to_string(static_cast<long>(v / 1e6)) + "M";
  if (v >= 1e3) return std::to_string(static_cast<long>(v / 1e3)) + "k";
  return std::to_string(static_cast<long>(v));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: bench_plot SCALING.tsv OUT.png\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "bench_plot: cannot read %s\n", argv[1]);
    return 1;
  }
  std::map<int, std::vector<std::pair<double, double>>> series;  // threads -> (tris, s)
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::vector<std::string> f;
    std::string cell;
    while (std::getline(ss, cell, '\t')) f.push_back(cell);
    if (f.size() < 6) {
      std::fprintf(stderr, "bench_plot: %s:%d: expected >= 6 tab-separated fields\n", argv[1], lineno);
      return 1;
    }
    const double tris = std::atof(f[1].c_str()), secs = std::atof(f[5].c_str());
    if (!(tris > 0.0) || !(secs > 0.0)) {
      std::fprintf(stderr, "bench_plot: %s:%d: triangles and seconds must be > 0\n", argv[1], lineno);
      return 1;
    }
    series[std::atoi(f[3].c_str())].emplace_back(tris, secs);
  }
  if (series.empty()) {
    std::fprintf(stderr, "bench_plot: %s has no data lines\n", argv[1]);
    return 1;
  }
  for (auto& [t, pts] : series) std::sort(pts.begin(), pts.end());

  const int W = 900, H = 600, L = 110, R = 30, T = 50, B = 70;
  Canvas cv(W, H);
  const double x0 = 3.0, x1 = 7.0;  // log10 triangles: 1k .. 10M
  const double y0 = -2.0, y1 = 2.0;  // log10 seconds: 0.01 .. 100
  auto px = [&](double tris) { return L + (std::log10(tris) - x0) / (x1 - x0) * (W - L - R); };
  auto py = [&](double s) { return H - B - (std::log10(s) - y0) / (y1 - y0) * (H - T - B); };
  const Color grid{225, 225, 225}, axis{60, 60, 60};
  for (int d = 3; d <= 7; ++d) {
    const double v = std::pow(10.0, d);
    cv.line(px(v), T, px(v), H - B, grid);
    cv.text(static_cast<int>(px(v)) - 10, H - B + 12, decade_label(v, false), axis);
  }
  for (int d = -2; d <= 2; ++d) {
    const double v = std::pow(10.0, d);
    cv.line(L, py(v), W - R, py(v), grid);
    cv.text(10, static_cast<int>(py(v)) - 5, decade_label(v, true), axis);
  }
  cv.line(L, H - B, W - R, H - B, axis, 2);
  cv.line(L, T, L, H - B, axis, 2);
  cv.text(L + 250, H - 30, "triangles", axis);
  cv.text(L, 15, "whet recover time   1 thread = blue  2 threads = orange  dashed = linear", axis);
  // Linear-time reference through the first 1-thread point (or the first point).
  const auto& ref = series.count(1) ? series.at(1) : series.begin()->second;
  const double k = ref.front().second / ref.front().first;
  const double ta = std::max(1e3, 1e-2 / k), tb = std::min(1e7, 1e2 / k);  // inside the axes
  if (ta < tb) cv.line(px(ta), py(k * ta), px(tb), py(k * tb), Color{150, 150, 150}, 1, 6);
  for (const auto& [t, pts] : series) {
    const Color c = t == 1 ? Color{40, 90, 200} : t == 2 ? Color{230, 120, 20} : Color{120, 120, 120};
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
      cv.line(px(pts[i].first), py(pts[i].second), px(pts[i + 1].first), py(pts[i + 1].second), c, 2);
    for (const auto& p : pts) cv.dot(static_cast<int>(px(p.first)), static_cast<int>(py(p.second)), c, 4);
  }
  whet::write_png(argv[2], cv.img);
  std::printf("bench_plot: wrote %s (%zu series)\n", argv[2], series.size());
  return 0;
}
