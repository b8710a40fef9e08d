#pragma once
// ObjectOctrees: keeps one octree per voxel object in step with its volume. The volume sources
// say what changed (ObjectEvents, from the ObjectRegistry); each frame this snapshots the
// changed volumes, queues progressive builds on the BuildScheduler (a newer edit cancels the
// stale build), and hands the main thread what is ready to publish: new objects level by level
// as soon as their coarse levels exist, edited objects once their rebuild is complete (until
// then the previous complete octree stays on screen). The texture and the octree of a
// publication come from the same snapshot, so what is drawn is always one consistent version
// of the volume. Workers only read snapshots; Bullet and GL stay on the main thread.

#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "rubble/octree/build_scheduler.hpp"
#include "rubble/octree/octree_builder.hpp"
#include "runtime/object_id.hpp"
#include "runtime/work_unit_runner.hpp"
#include "rubble/voxel/material_volume.hpp"

namespace rubble::runtime {

// One object's octree (and the snapshot it was built from) ready to be shown.
struct OctreePublication {
  ObjectId object;
  std::shared_ptr<const octree::Octree> octree;
  std::shared_ptr<const voxel::Volume8> snapshot;  // the voxels `octree` describes
  const voxel::Palette* palette = nullptr;         // valid until the next ObjectOctrees call
  voxel::DirtyBox dirty;  // voxels changed since the previous publication (all of it when first)
  bool first = false;     // the object's first publication: create its GPU resources
};

// What an edited object shows while its octree is rebuilt.
enum class RebuildStrategy : std::uint8_t {
  KeepComplete,  // Rubble's default: the previous complete octree until the incremental rebuild is complete
  Incremental,   // Rubble's incremental rebuild, each level shown as soon as it is complete
  Study,         // the 2011 study's: a rebuild from scratch, each level shown as it completes, and a
                 // new edit restarts it
};
std::string_view strategy_name(RebuildStrategy s);  // kRebuildStrategyNames (scene.hpp): "keep-complete", ...
std::optional<RebuildStrategy> strategy_from_name(std::string_view name);

struct ObjectOctreesSettings {
  octree::BuildScheduler::Backend backend = octree::BuildScheduler::Backend::Pool;
  int threads = 0;                  // worker threads (0 = hardware threads - 1)
  octree::BuildSettings build;      // every object's octree depth and threshold
  RebuildStrategy strategy = RebuildStrategy::KeepComplete;
  // 0: builds run as fast as the workers go (play). N > 0 (replays): each tick the builds in
  // flight share N work units, so what is published when depends on the replay alone, never
  // on the machine, the thread count or the pacing.
  std::uint32_t units_per_tick = 0;
};

// Counters and delays for the cost report.
struct OctreeSyncStats {
  std::uint64_t builds_submitted = 0;
  std::uint64_t incremental_builds = 0;  // built from the previous pyramid and octree
  std::uint64_t builds_superseded = 0;   // cancelled or finished stale: a newer edit came first
  std::uint64_t publications = 0;        // partial levels included
  std::uint64_t complete_publications = 0;
  std::uint64_t snapshot_bytes = 0;
  // Per completed edit-to-screen: frames and ms from the edit to the publication of the
  // complete octree of that version (or a later one).
  std::vector<int> edit_to_complete_frames;
  std::vector<double> edit_to_complete_ms;
  // Per created object: frames from creation to its first visible level.
  std::vector<int> create_to_first_level_frames;
  // Per edit: frames from the edit to the first level of its rebuild on screen (the strategies
  // that show levels; keep-complete shows none before the complete octree).
  std::vector<int> edit_to_first_level_frames;
  std::uint64_t builds_completed = 0;
  std::uint64_t work_units = 0;              // units run (work-unit budget only)
  double work_ms = 0.0;                      // worker time they took, all threads together
  std::vector<std::uint64_t> nodes_built_per_frame;  // work-unit budget only, one per collect()
};

class ObjectOctrees {
 public:
  // An object not shown up to date for this many frames keeps the build in flight even when
  // newer edits arrive (they wait for it and go into the next build), so an object edited
  // every frame still completes.
  static constexpr std::uint64_t kMaxCancelAgeFrames = 8;

  // threads: worker threads of the pool (0 = hardware threads - 1).
  // build: the depth and threshold of every object's octree.
  explicit ObjectOctrees(octree::BuildScheduler::Backend backend = octree::BuildScheduler::Backend::Pool,
                         int threads = 0, const octree::BuildSettings& build = {});
  explicit ObjectOctrees(const ObjectOctreesSettings& settings);
  ~ObjectOctrees();

  // Where the volumes live (the ObjectRegistry's lookup). Null for an object that is gone.
  using VolumeLookup = std::function<const voxel::MaterialVolume*(ObjectId)>;
  // Ranks builds: larger (e.g. projected pixels) first.
  using ScreenSize = std::function<float(ObjectId)>;

  // Takes the volume events since the last call, snapshots every changed volume once and
  // queues its build. Without `screen_size` builds are ranked by voxel count. `frame` numbers
  // the frame for the delay figures.
  void schedule(std::span<const ObjectEvent> events, const VolumeLookup& volumes, std::uint64_t frame,
                const ScreenSize& screen_size = {});

  // What became ready since the last call: finished builds and new coarse levels of objects
  // not yet complete. The spans stay valid until the next call.
  std::span<const OctreePublication> collect(std::uint64_t frame);
  // Objects destroyed since the last collect(): drop their GPU resources.
  std::span<const ObjectId> removed() const { return removed_; }

  // The newest complete octree of the object, or null.
  std::shared_ptr<const octree::Octree> published(ObjectId object) const;
  // What the object shows now: its last publication (partial or complete), or null.
  std::shared_ptr<const octree::Octree> shown(ObjectId object) const;
  // Every tracked object, in key order, with what it shows (null before its first level).
  template <class F>
  void for_each_shown(F&& f) const {
    for (const std::uint64_t k : sorted_keys()) f(ObjectId::from_key(k), objects_.at(k).shown.get());
  }
  // Blocks until every queued build has finished (tests, end of a headless run); with a
  // work-unit budget, runs the builds in flight to completion.
  void wait_idle();
  // Blocks until every edit so far is built, those that waited for an old build included;
  // collect() then publishes them.
  void finish(const VolumeLookup& volumes, std::uint64_t frame);
  std::size_t tracked() const { return objects_.size(); }
  int threads() const;
  RebuildStrategy strategy() const { return settings_.strategy; }
  std::uint32_t units_per_tick() const { return settings_.units_per_tick; }
  const OctreeSyncStats& stats() const { return stats_; }

  // One object's octree as the inspector shows it.
  struct ObjectInfo {
    std::uint64_t complete_version = 0;  // the volume version of its last complete build
    bool ever_complete = false;
    double last_build_ms = 0.0;          // queued to complete (wall time, pool wait included)
    std::uint64_t builds = 0;            // complete builds delivered
    std::size_t builds_in_flight = 0;
  };
  std::optional<ObjectInfo> info(ObjectId object) const;

 private:
  struct InFlight {
    std::shared_ptr<octree::ProgressiveBuild> build;
    std::shared_ptr<const voxel::Volume8> snapshot;
    float priority = 0.0f;
    int published_level = -1;  // of this build's partial publications
    std::uint64_t first_edit_frame = 0;  // the oldest edit it carries (edit to first level)
    bool counts_first_level = false;     // an edit's rebuild whose first level is still to show
    std::int64_t submitted_ns = 0;       // when it was queued (the inspector's last build time)
  };
  struct Edit {
    std::uint64_t version = 0;
    voxel::DirtyBox box;
    std::int64_t time_ns = 0;
    std::uint64_t frame = 0;
  };
  struct Tracked {
    ObjectId object;
    voxel::Palette palette;  // a copy: the object (and its volume) may go before a publication is used
    // Builds queued or running; the last one is the newest. Cancelled ones are dropped.
    std::vector<InFlight> in_flight;
    // From the last complete build: its pyramid (never shared with a running build: each
    // incremental build gets a copy), octree and version.
    std::shared_ptr<const octree::OctreeBuilder> complete_builder;
    std::shared_ptr<const octree::Octree> complete_octree;
    std::uint64_t complete_version = 0;
    // Edits not yet in the complete octree (the next incremental build's dirty box) and not
    // yet shown complete (the delay figures), oldest first.
    std::vector<Edit> edits_since_complete;
    std::vector<Edit> edits_unshown;
    int published_level = -1;  // of a partial publication; depth once complete
    std::shared_ptr<const octree::Octree> shown;  // the last publication
    bool ever_published = false;
    bool ever_complete = false;
    std::uint64_t created_frame = 0;
    double last_build_ms = 0.0;  // queued to complete, of the last complete build
    std::uint64_t builds = 0;    // complete builds delivered
  };
  void submit(Tracked& t, const voxel::MaterialVolume& volume, float priority);
  void take_finished(Tracked& t, const std::shared_ptr<octree::ProgressiveBuild>& build, std::uint64_t frame);
  void publish(Tracked& t, const InFlight& from, std::shared_ptr<const octree::Octree> tree,
               std::uint64_t frame);
  void publish_partial_levels(std::uint64_t frame);
  std::vector<std::uint64_t> sorted_keys() const;
  void collect_budgeted(std::uint64_t frame);
  void start_budgeted_tick();

  ObjectOctreesSettings settings_;
  std::unique_ptr<octree::BuildScheduler> scheduler_;  // null with a work-unit budget
  std::unique_ptr<WorkUnitRunner> runner_;             // with a work-unit budget
  std::vector<std::pair<std::shared_ptr<octree::ProgressiveBuild>, std::size_t>> tick_nodes_;  // nodes at tick start
  octree::BuildSettings build_settings_;
  std::shared_ptr<const octree::AlphaLut> solid_alpha_;
  std::unordered_map<std::uint64_t, Tracked> objects_;
  std::vector<OctreePublication> publications_;
  std::vector<ObjectId> removed_, removed_pending_;
  std::vector<std::uint64_t> dirty_keys_, deferred_keys_;
  OctreeSyncStats stats_;
};

}  // namespace rubble::runtime
