#include "runtime/cost_report.hpp"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "rubble/core/stats.hpp"

namespace rubble::runtime {

SeriesSummary summarise(const std::vector<double>& values) {
  SeriesSummary s;
  if (values.empty()) return s;
  s.median = median(values);
  s.p99 = percentile(values, 99.0);
  double sum = 0.0;
  for (const double v : values) {
    s.max = std::max(s.max, v);
    sum += v;
    s.over_budget += v > kFrameBudgetMs;
  }
  s.mean = sum / static_cast<double>(values.size());
  return s;
}

// Keeps names_ in tree order: a new name goes after the last entry below its parent (the
// nearest earlier sample of the frame one level up), so the table reads like the call tree.
void CostReport::insert_name(const ProfileFrame& frame, std::size_t sample) {
  const ProfileSample& s = frame.samples[sample];
  auto at = names_.end();
  if (s.depth > 0) {
    const char* parent = nullptr;
    for (std::size_t j = sample; j-- > 0;)
      if (frame.samples[j].depth + 1 == s.depth) {
        parent = frame.samples[j].name;
        break;
      }
    auto p = std::find_if(names_.begin(), names_.end(), [&](const auto& n) { return parent && n.first == parent; });
    if (p != names_.end()) {
      at = p + 1;
      while (at != names_.end() && at->second > p->second) ++at;
    }
  }
  names_.insert(at, {s.name, s.depth});
}

void CostReport::add_frame(const ProfileFrame& frame) {
  const std::size_t index = frame_ms_.size();
  const double total = ns_to_ms(frame.duration_ns);
  frame_ms_.push_back(total);
  dropped_samples_ += frame.dropped_samples;
  // Totals per name this frame (a name may be opened several times).
  for (std::size_t i = 0; i < frame.sample_count; ++i) {
    const ProfileSample& s = frame.samples[i];
    // Names are string literals: look them up by address first, so a frame allocates nothing
    // once every scope has been seen (the same text at two addresses shares one series).
    auto known = by_address_.find(s.name);
    if (known == by_address_.end()) {
      auto it = per_name_.find(s.name);
      if (it == per_name_.end()) {
        it = per_name_.emplace(s.name, std::vector<double>()).first;
        insert_name(frame, i);
      }
      known = by_address_.emplace(s.name, &it->second).first;
    }
    std::vector<double>& v = *known->second;
    if (v.size() < index + 1) v.resize(index + 1, 0.0);
    v[index] += ns_to_ms(s.duration_ns);
  }
  for (auto& [name, v] : per_name_)
    if (v.size() < index + 1) v.resize(index + 1, 0.0);
  cpu_frame_ms_.push_back(total - frame.total_ms("render.gpu"));
  no_render_ms_.push_back(total - frame.total_ms("render"));
}

const std::vector<double>* CostReport::series(const std::string& name) const {
  auto it = per_name_.find(name);
  return it == per_name_.end() ? nullptr : &it->second;
}

namespace {
nlohmann::json summary_json(const SeriesSummary& s) {
  return {{"median_ms", s.median}, {"p99_ms", s.p99}, {"max_ms", s.max}, {"mean_ms", s.mean},
          {"over_budget_frames", s.over_budget}};
}
}  // namespace

nlohmann::json CostReport::to_json() const {
  nlohmann::json phases = nlohmann::json::array();
  for (const auto& [name, depth] : names_) {
    nlohmann::json p = summary_json(summarise(per_name_.at(name)));
    p["name"] = name;
    p["depth"] = depth;
    phases.push_back(std::move(p));
  }
  return {{"budget_ms", kFrameBudgetMs},
          {"frames", frames()},
          {"frame", summary_json(summarise(frame_ms_))},
          {"cpu_frame", summary_json(summarise(cpu_frame_ms_))},
          {"frame_without_render", summary_json(summarise(no_render_ms_))},
          {"dropped_profile_samples", dropped_samples_},
          {"phases", std::move(phases)}};
}

std::string CostReport::table() const {
  std::string out;
  char line[160];
  std::snprintf(line, sizeof line, "%-34s %9s %9s %9s %9s\n", "phase (ms per frame)", "median", "p99", "max",
                "mean");
  out += line;
  auto row = [&](const std::string& label, const std::vector<double>& v) {
    const SeriesSummary s = summarise(v);
    std::snprintf(line, sizeof line, "%-34s %9.3f %9.3f %9.3f %9.3f\n", label.c_str(), s.median, s.p99, s.max, s.mean);
    out += line;
  };
  for (const auto& [name, depth] : names_) row(std::string(2 * depth, ' ') + name, per_name_.at(name));
  row("frame", frame_ms_);
  row("CPU frame (frame - render.gpu)", cpu_frame_ms_);
  row("frame without render", no_render_ms_);
  const SeriesSummary cpu = summarise(cpu_frame_ms_), all = summarise(frame_ms_), game = summarise(no_render_ms_);
  std::snprintf(line, sizeof line,
                "budget %.2f ms: over it in %zu of %zu frames (whole frame), %zu (CPU frame), %zu (without render)\n",
                kFrameBudgetMs, all.over_budget, frames(), cpu.over_budget, game.over_budget);
  out += line;
  return out;
}

}  // namespace rubble::runtime
