#include "perception/simulated_observer.hpp"

#include <charconv>
#include <cmath>
#include <string>

#include "rubble/core/rng.hpp"

namespace rubble::perception {
namespace {

Result<double> finite_value(std::string_view key, std::string_view text) {
  double v = 0.0;
  const std::string s(text);
  std::size_t used = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (s.empty() || used != s.size() || !std::isfinite(v))
    return make_error("--simulate-observer: ", key, " must be a finite number, got '", s, "'");
  return v;
}

}  // namespace

Result<ObserverParams> parse_observer(std::string_view text) {
  ObserverParams p;
  bool have_threshold = false, have_slope = false, have_lapse = false, have_seed = false;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t end = std::min(text.find(',', at), text.size());
    const std::string_view item = text.substr(at, end - at);
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos)
      return make_error("--simulate-observer: expected key=value items (threshold=T,slope=B,lapse=L[,seed=S]), got '",
                        std::string(item), "'");
    const std::string_view key = item.substr(0, eq), value = item.substr(eq + 1);
    // A key given twice is refused: which of the two would the session's log claim?
    const bool* seen = key == "threshold" ? &have_threshold
                       : key == "slope"   ? &have_slope
                       : key == "lapse"   ? &have_lapse
                       : key == "seed"    ? &have_seed
                                          : nullptr;
    if (seen != nullptr && *seen)
      return make_error("--simulate-observer: '", std::string(key), "' is given twice (each of threshold, slope, lapse "
                        "and seed at most once)");
    if (key == "threshold") {
      RUBBLE_TRY(p.threshold, finite_value(key, value));
      if (p.threshold <= 0.0) return make_error("--simulate-observer: threshold must be above 0 frames");
      have_threshold = true;
    } else if (key == "slope") {
      RUBBLE_TRY(p.slope, finite_value(key, value));
      if (p.slope <= 0.0) return make_error("--simulate-observer: slope must be above 0");
      have_slope = true;
    } else if (key == "lapse") {
      RUBBLE_TRY(p.lapse, finite_value(key, value));
      if (p.lapse < 0.0 || p.lapse > 1.0) return make_error("--simulate-observer: lapse must lie in [0, 1]");
      have_lapse = true;
    } else if (key == "seed") {
      const std::string s(value);
      const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), p.seed);
      if (s.empty() || ec != std::errc() || ptr != s.data() + s.size())
        return make_error("--simulate-observer: seed must be a whole number in [0, 2^64), got '", s, "'");
      have_seed = true;
    } else {
      return make_error("--simulate-observer: unknown key '", std::string(key), "' (known: threshold, slope, lapse, seed)");
    }
    at = end + 1;
  }
  if (!have_threshold || !have_slope || !have_lapse)
    return make_error("--simulate-observer: threshold, slope and lapse are all required (threshold=T,slope=B,lapse=L)");
  return p;
}

double p_correct(const ObserverParams& p, double d) {
  if (d <= 0.0) return 0.5;
  return 0.5 + (0.5 - p.lapse / 2.0) * (1.0 - std::exp2(-std::pow(d / p.threshold, p.slope)));
}

bool SimulatedObserver::correct(std::uint64_t trial_seed, double delay_frames_shown) const {
  Rng rng(trial_seed ^ (params_.seed * 0x9E3779B97F4A7C15ull) ^ 0x4F42534552564552ull);  // "OBSERVER"
  return rng.next_double() < p_correct(params_, delay_frames_shown);
}

}  // namespace rubble::perception
