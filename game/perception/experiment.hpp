#pragma once
// An experiment file (assets/experiments/*.json): the stimulus (a scene and the deformation
// shown in each interval), the timing of a trial in whole 60 Hz frames, the staircase rules and
// the conditions. Every value is checked where it is read; errors name the file and JSON path.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "rubble/core/result.hpp"
#include "perception/staircase.hpp"

namespace rubble::perception {

enum class Presentation { Pop, Blend };  // each level replaces the last / cross-fades into the next
std::string_view presentation_name(Presentation p);

struct Condition {
  std::string id;
  float camera_distance = 1.0f;    // times the scene camera's distance: the object's screen size
  float orbit_deg_per_s = 0.0f;    // camera motion during each interval (0: still)
  int levels = 3;                  // distinct levels shown, the last at full detail
  Presentation presentation = Presentation::Pop;
};

// The deformation both intervals show: the study's clip of `percent` of `object` along `axis`.
struct StimulusEvent {
  std::string object;
  int axis = 0;
  float percent = 30.0f;
};

struct Experiment {
  std::string name;
  std::string description;
  std::string instructions;        // shown before the first trial
  std::uint64_t seed = 1;
  std::string scene;               // a scene name or file, as `rubble play --scene` takes
  StimulusEvent event;
  int lead_frames = 20;            // frames shown before the event in each interval
  int tail_frames = 12;            // after the longest delay, so every interval lasts the same
  int fixation_ms = 500;           // the fixation mark before and between the intervals
  int rest_every = 40;             // a rest break after this many trials (0: none)
  double catch_rate = 0.1;         // trials with no delay in either interval
  double max_frame_ms = 20.0;      // a stimulus frame longer than this excludes the trial
  int max_consecutive_exclusions = 8;  // then the session stops: this display cannot show it
  StaircaseRules high;             // the staircase that starts long
  StaircaseRules low;              // the one that starts short
  std::vector<Condition> conditions;
  std::filesystem::path source;    // the file it was read from

  int interval_frames() const { return lead_frames + static_cast<int>(high.max_frames) + tail_frames; }
};

// A scene file given as an experiment is refused as such.
Result<Experiment> parse_experiment(std::string_view json_text, std::string_view source);
Result<Experiment> load_experiment(const std::filesystem::path& path);

// The shipped experiments (assets/experiments/*.json, every one an experiment), by name.
std::vector<std::string> experiment_names();
// `--experiment NAME|FILE`: an existing file, else a shipped experiment's name; anything else
// is refused, naming the shipped experiments.
Result<std::filesystem::path> find_experiment(const std::string& name_or_file);

}  // namespace rubble::perception
