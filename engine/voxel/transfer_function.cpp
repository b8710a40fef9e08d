#include "rubble/voxel/transfer_function.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <nlohmann/json.hpp>

#include "rubble/voxel/json_parse.hpp"
#include "rubble/core/file.hpp"

namespace rubble::voxel {
namespace {

using nlohmann::json;

// Fritsch-Carlson tangents for one channel of the control points.
std::vector<float> monotone_tangents(const std::vector<ControlPoint>& p, int channel) {
  const std::size_t n = p.size();
  std::vector<float> slope(n - 1), m(n, 0.0f);
  for (std::size_t i = 0; i + 1 < n; ++i)
    slope[i] = (p[i + 1].rgba[channel] - p[i].rgba[channel]) / (p[i + 1].x - p[i].x);
  m[0] = slope[0];
  m[n - 1] = slope[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i)
    m[i] = (slope[i - 1] * slope[i] <= 0.0f) ? 0.0f : 0.5f * (slope[i - 1] + slope[i]);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (slope[i] == 0.0f) {
      m[i] = m[i + 1] = 0.0f;
      continue;
    }
    const float a = m[i] / slope[i], b = m[i + 1] / slope[i];
    const float s = a * a + b * b;
    if (s > 9.0f) {  // keep the segment monotone
      const float t = 3.0f / std::sqrt(s);
      m[i] = t * a * slope[i];
      m[i + 1] = t * b * slope[i];
    }
  }
  return m;
}

// More points than this cannot shape a table of 256 entries; counted before any is read.
constexpr std::size_t kMaxControlPoints = 1024;

Result<std::vector<ControlPoint>> read_points(const json& j, std::string_view source) {
  if (!j.is_array() || j.empty())
    return make_error(source, ": \"points\" must be a non-empty array of {\"x\", \"rgba\"}");
  if (j.size() > kMaxControlPoints)
    return make_error(source, ": ", j.size(), " control points, more than the limit of ", kMaxControlPoints,
                      " (the table holds 256 entries)");
  std::vector<ControlPoint> pts;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const json& e = j[i];
    if (!e.is_object() || !e.contains("x") || !e.contains("rgba") || !e["x"].is_number() ||
        !e["rgba"].is_array() || e["rgba"].size() != 4)
      return make_error(source, ": point ", i, " must be {\"x\": 0..255, \"rgba\": [r, g, b, a]}");
    for (auto it = e.begin(); it != e.end(); ++it)
      if (it.key() != "x" && it.key() != "rgba")
        return make_error(source, ": point ", i, ": unknown key \"", it.key(), "\" (known: x, rgba)");
    ControlPoint p;
    p.x = static_cast<float>(e["x"].get<double>());
    for (int c = 0; c < 4; ++c) {
      const json& v = e["rgba"][static_cast<std::size_t>(c)];
      if (!v.is_number()) return make_error(source, ": point ", i, " has a non-numeric colour");
      p.rgba[c] = static_cast<float>(v.get<double>());
    }
    pts.push_back(p);
  }
  return pts;
}

}  // namespace

Result<TransferFunction> TransferFunction::from_points(std::vector<ControlPoint> points,
                                                       IntensityWindow window) {
  if (points.empty()) return make_error("transfer function: needs at least one control point");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ControlPoint& p = points[i];
    if (!std::isfinite(p.x) || p.x < 0.0f || p.x > 255.0f)
      return make_error("transfer function: control point ", i, " has x = ", p.x,
                        "; x must be a number in 0..255");
    for (int c = 0; c < 4; ++c)
      if (!std::isfinite(p.rgba[c]) || p.rgba[c] < 0.0f || p.rgba[c] > 1.0f)
        return make_error("transfer function: control point ", i, " has channel ", "rgba"[c],
                          " = ", p.rgba[c], "; channels must be numbers in 0..1");
    if (i > 0 && !(p.x > points[i - 1].x))
      return make_error("transfer function: control points must be sorted by x with no repeats, "
                        "but point ", i, " (x = ", p.x, ") follows x = ", points[i - 1].x);
  }
  if (!std::isfinite(window.lo) || !std::isfinite(window.hi) || window.lo < 0.0f ||
      window.hi > 65535.0f || !(window.lo < window.hi))
    return make_error("transfer function: window [", window.lo, ", ", window.hi,
                      "] must satisfy 0 <= lo < hi <= 65535");

  TransferFunction tf;
  tf.points_ = std::move(points);
  tf.window_ = window;
  const auto& p = tf.points_;
  if (p.size() == 1) {
    tf.table_.fill(p[0].rgba);
    return tf;
  }
  std::array<std::vector<float>, 4> tangents;
  for (int c = 0; c < 4; ++c) tangents[static_cast<std::size_t>(c)] = monotone_tangents(p, c);
  std::size_t seg = 0;
  for (int i = 0; i < 256; ++i) {
    const float x = static_cast<float>(i);
    glm::vec4 v;
    if (x <= p.front().x) {
      v = p.front().rgba;
    } else if (x >= p.back().x) {
      v = p.back().rgba;
    } else {
      while (x > p[seg + 1].x) ++seg;
      const float h = p[seg + 1].x - p[seg].x;
      const float t = (x - p[seg].x) / h;
      const float t2 = t * t, t3 = t2 * t;
      const float h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t;
      const float h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
      for (int c = 0; c < 4; ++c) {
        const auto& m = tangents[static_cast<std::size_t>(c)];
        v[c] = h00 * p[seg].rgba[c] + h10 * h * m[seg] + h01 * p[seg + 1].rgba[c] +
               h11 * h * m[seg + 1];
      }
    }
    tf.table_[static_cast<std::size_t>(i)] = glm::clamp(v, glm::vec4(0.0f), glm::vec4(1.0f));
  }
  return tf;
}

TransferFunction TransferFunction::ramp() {
  auto tf = from_points({{0.0f, {0.5f, 0.5f, 0.5f, 0.0f}}, {255.0f, {1.0f, 1.0f, 1.0f, 1.0f}}});
  return std::move(tf).value();
}

std::uint8_t TransferFunction::index_of(std::uint16_t value16) const {
  const float t = (static_cast<float>(value16) - window_.lo) / (window_.hi - window_.lo);
  return static_cast<std::uint8_t>(std::lround(std::clamp(t, 0.0f, 1.0f) * 255.0f));
}

std::array<Rgba8, 256> TransferFunction::to_rgba8() const {
  std::array<Rgba8, 256> out;
  auto q = [](float f) { return static_cast<std::uint8_t>(std::lround(f * 255.0f)); };
  for (std::size_t i = 0; i < 256; ++i)
    out[i] = Rgba8{q(table_[i].r), q(table_[i].g), q(table_[i].b), q(table_[i].a)};
  return out;
}

Result<TransferFunction> parse_transfer_function(std::string_view json_text, std::string_view source) {
  RUBBLE_TRY(const json root, parse_json_text(json_text, source));
  if (!root.is_object() || !root.contains("points"))
    return make_error(source, ": expected an object with \"points\"");
  for (const auto& [key, value] : root.items())
    if (key != "points" && key != "window")
      return make_error(source, ": unknown key \"", key, "\" (known: points, window)");
  RUBBLE_TRY(auto points, read_points(root.at("points"), source));
  IntensityWindow window;
  if (root.contains("window")) {
    const json& w = root.at("window");
    if (!w.is_array() || w.size() != 2 || !w[0].is_number() || !w[1].is_number())
      return make_error(source, ": \"window\" must be [lo, hi]");
    window = {static_cast<float>(w[0].get<double>()), static_cast<float>(w[1].get<double>())};
  }
  auto tf = TransferFunction::from_points(std::move(points), window);
  if (!tf) return make_error(source, ": ", tf.error().message);
  return tf;
}

std::string transfer_function_json(const TransferFunction& tf) {
  json pts = json::array();
  for (const ControlPoint& p : tf.points())
    pts.push_back({{"x", p.x}, {"rgba", {p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a}}});
  json j{{"points", pts}, {"window", {tf.window().lo, tf.window().hi}}};
  return j.dump(2) + "\n";
}

Result<TransferFunction> load_transfer_function(const std::filesystem::path& path) {
  RUBBLE_TRY(const std::string text, read_file_text(path, 1 << 20));
  return parse_transfer_function(text, path.string());
}

Result<void> save_transfer_function(const std::filesystem::path& path, const TransferFunction& tf) {
  return write_file_text(path, transfer_function_json(tf));
}

}  // namespace rubble::voxel
