#include "perception/experiment.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

#include "scenes/scene.hpp"
#include "rubble/core/file.hpp"
#include "rubble/voxel/json_parse.hpp"

namespace rubble::perception {
namespace {

using voxel::JsonReader;
using nlohmann::json;

Result<StaircaseRules> read_rules(const JsonReader& r, const json& s, const std::string& path, double start) {
  RUBBLE_TRY_VOID(r.only_keys(s, path, {"start_high_frames", "start_low_frames", "min_frames", "max_frames", "down",
                                        "up", "initial_factor", "final_factor", "factor_switch_reversals",
                                        "stop_reversals", "min_trials", "max_trials"}));
  StaircaseRules k;
  RUBBLE_TRY(k.min_frames, r.number(s, path, "min_frames", 0.0, 600.0, 0.0));
  RUBBLE_TRY(k.max_frames, r.number(s, path, "max_frames", 1.0, 600.0, 60.0));
  if (k.max_frames <= k.min_frames)
    return r.fail(JsonReader::child(path, "max_frames"), "must be above min_frames (", k.min_frames, ")");
  k.start = start;
  if (start < k.min_frames || start > k.max_frames)
    return r.fail(path, "a start of ", start, " frames lies outside [", k.min_frames, ", ", k.max_frames, "]");
  RUBBLE_TRY(k.down, r.integer(s, path, "down", 1, 10, 3));
  RUBBLE_TRY(k.up, r.integer(s, path, "up", 1, 10, 1));
  RUBBLE_TRY(k.initial_factor, r.number(s, path, "initial_factor", 1.01, 10.0, 2.0));
  RUBBLE_TRY(k.final_factor, r.number(s, path, "final_factor", 1.01, 10.0, 1.41421356237309505));
  RUBBLE_TRY(k.factor_switch_reversals, r.integer(s, path, "factor_switch_reversals", 0, 100, 2));
  RUBBLE_TRY(k.stop_reversals, r.integer(s, path, "stop_reversals", 1, 100, 10));
  RUBBLE_TRY(k.min_trials, r.integer(s, path, "min_trials", 1, 1000, 40));
  RUBBLE_TRY(k.max_trials, r.integer(s, path, "max_trials", 1, 1000, 80));
  if (k.max_trials < k.min_trials)
    return r.fail(JsonReader::child(path, "max_trials"), "must be at least min_trials (", k.min_trials, ")");
  return k;
}

Result<Condition> read_condition(const JsonReader& r, const json& c, const std::string& path) {
  RUBBLE_TRY_VOID(r.only_keys(c, path, {"id", "camera_distance", "orbit_deg_per_s", "levels", "presentation"}));
  Condition k;
  RUBBLE_TRY(k.id, r.string(c, path, "id"));
  if (k.id.empty() || k.id.find_first_of(",\"\n\r") != std::string::npos)
    return r.fail(JsonReader::child(path, "id"), "expected a non-empty id without commas, quotes or line breaks");
  RUBBLE_TRY(const double distance, r.number(c, path, "camera_distance", 0.1, 20.0, 1.0));
  RUBBLE_TRY(const double orbit, r.number(c, path, "orbit_deg_per_s", -360.0, 360.0, 0.0));
  k.camera_distance = static_cast<float>(distance);
  k.orbit_deg_per_s = static_cast<float>(orbit);
  RUBBLE_TRY(k.levels, r.integer(c, path, "levels", 2, 12, 3));
  RUBBLE_TRY(const std::string p, r.string(c, path, "presentation", std::string("pop")));
  if (p == "pop")
    k.presentation = Presentation::Pop;
  else if (p == "blend")
    k.presentation = Presentation::Blend;
  else
    return r.fail(JsonReader::child(path, "presentation"), "expected \"pop\" or \"blend\", got \"", p, "\"");
  return k;
}

}  // namespace

std::string_view presentation_name(Presentation p) { return p == Presentation::Pop ? "pop" : "blend"; }

Result<Experiment> parse_experiment(std::string_view text, std::string_view source) {
  RUBBLE_TRY(const json doc, voxel::parse_json_text(text, source));
  const JsonReader r(source);
  // A scene file (the stimulus an experiment names) is the likeliest wrong file: say so.
  if (doc.is_object() && doc.contains("objects") && !doc.contains("event"))
    return r.fail("(top level)", "this is a scene file, not an experiment (an experiment names its scene in \"scene\" "
                  "and holds \"event\" and \"conditions\"; docs/formats.md)");
  RUBBLE_TRY_VOID(r.only_keys(doc, "", {"name", "description", "instructions", "seed", "scene", "event", "lead_frames",
                                        "tail_frames", "fixation_ms", "rest_every", "catch_rate", "max_frame_ms",
                                        "max_consecutive_exclusions", "staircase", "conditions"}));
  Experiment e;
  e.source = std::filesystem::path(source);
  RUBBLE_TRY(e.name, r.string(doc, "", "name"));
  RUBBLE_TRY(e.description, r.string(doc, "", "description", std::string()));
  RUBBLE_TRY(e.instructions, r.string(doc, "", "instructions",
                                       std::string("Each trial shows the same object being cut twice. In one of the two "
                                                   "intervals its detail builds up late. Press 1 (or Left) if it was the "
                                                   "first interval, 2 (or Right) if it was the second. Guess when unsure.")));
  RUBBLE_TRY(const int seed, r.integer(doc, "", "seed", 0, 2147483647, 1));
  e.seed = static_cast<std::uint64_t>(seed);
  RUBBLE_TRY(e.scene, r.string(doc, "", "scene"));
  RUBBLE_TRY(const json* ev, r.required(doc, "", "event"));
  RUBBLE_TRY_VOID(r.only_keys(*ev, "event", {"clip"}));
  RUBBLE_TRY(const json* clip, r.required(*ev, "event", "clip"));
  RUBBLE_TRY_VOID(r.only_keys(*clip, "event.clip", {"object", "axis", "percent"}));
  RUBBLE_TRY(e.event.object, r.string(*clip, "event.clip", "object"));
  RUBBLE_TRY(const std::string axis, r.string(*clip, "event.clip", "axis", std::string("x")));
  if (axis != "x" && axis != "y" && axis != "z")
    return r.fail("event.clip.axis", "expected \"x\", \"y\" or \"z\", got \"", axis, "\"");
  e.event.axis = axis[0] - 'x';
  RUBBLE_TRY(const double percent, r.number(*clip, "event.clip", "percent", 0.0, 100.0, 30.0));
  e.event.percent = static_cast<float>(percent);
  RUBBLE_TRY(e.lead_frames, r.integer(doc, "", "lead_frames", 1, 600, 20));
  RUBBLE_TRY(e.tail_frames, r.integer(doc, "", "tail_frames", 1, 600, 12));
  RUBBLE_TRY(e.fixation_ms, r.integer(doc, "", "fixation_ms", 0, 10000, 500));
  RUBBLE_TRY(e.rest_every, r.integer(doc, "", "rest_every", 0, 10000, 40));
  RUBBLE_TRY(e.catch_rate, r.number(doc, "", "catch_rate", 0.0, 0.5, 0.1));
  RUBBLE_TRY(e.max_frame_ms, r.number(doc, "", "max_frame_ms", 1.0, 1000.0, 20.0));
  RUBBLE_TRY(e.max_consecutive_exclusions, r.integer(doc, "", "max_consecutive_exclusions", 1, 1000, 8));
  const json empty = json::object();
  const json* st = r.find(doc, "staircase");
  const json& s = st ? *st : empty;
  RUBBLE_TRY(const double high, r.number(s, "staircase", "start_high_frames", 0.0, 600.0, 30.0));
  RUBBLE_TRY(const double low, r.number(s, "staircase", "start_low_frames", 0.0, 600.0, 2.0));
  RUBBLE_TRY(e.high, read_rules(r, s, "staircase", high));
  RUBBLE_TRY(e.low, read_rules(r, s, "staircase", low));
  RUBBLE_TRY(const json* conditions, r.required(doc, "", "conditions"));
  if (!conditions->is_array() || conditions->empty() || conditions->size() > 64)
    return r.fail("conditions", "expected an array of 1 to 64 conditions, got ", voxel::json_read::shown(*conditions));
  for (std::size_t i = 0; i < conditions->size(); ++i) {
    const std::string path = "conditions[" + std::to_string(i) + "]";
    RUBBLE_TRY(Condition c, read_condition(r, (*conditions)[i], path));
    for (const Condition& other : e.conditions)
      if (other.id == c.id) return r.fail(path + ".id", "\"", c.id, "\" is used twice");
    e.conditions.push_back(std::move(c));
  }
  return e;
}

std::vector<std::string> experiment_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(scenes::default_assets_dir() / "experiments", ec))
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

Result<std::filesystem::path> find_experiment(const std::string& name) {
  const std::filesystem::path file(name);
  if (std::filesystem::is_regular_file(file)) return file;
  const std::filesystem::path shipped = scenes::default_assets_dir() / "experiments" / (name + ".json");
  if (!name.empty() && name.find('/') == std::string::npos && std::filesystem::is_regular_file(shipped)) return shipped;
  std::string known;
  for (const std::string& n : experiment_names()) known += (known.empty() ? "" : ", ") + n;
  return make_error("--experiment: '", name, "' is neither an experiment file nor a shipped experiment (experiments: ",
                    known.empty() ? "none found" : known, ", in ", (scenes::default_assets_dir() / "experiments").string(),
                    "; set $RUBBLE_ASSETS to move them)");
}

Result<Experiment> load_experiment(const std::filesystem::path& path) {
  RUBBLE_TRY(const std::string text, read_file_text(path, 1u << 20));
  RUBBLE_TRY(Experiment e, parse_experiment(text, path.string()));
  e.source = path;
  return e;
}

}  // namespace rubble::perception
