#include "runtime/object_octrees.hpp"

#include <algorithm>
#include <thread>

#include "rubble/core/clock.hpp"
#include "rubble/core/profile.hpp"
#include "rubble/octree/alpha_reader.hpp"
#include "scenes/scene.hpp"

namespace rubble::runtime {

std::string_view strategy_name(RebuildStrategy s) {
  const auto i = static_cast<std::size_t>(s);
  return i < scenes::kRebuildStrategyNames.size() ? scenes::kRebuildStrategyNames[i] : scenes::kRebuildStrategyNames[0];
}

std::optional<RebuildStrategy> strategy_from_name(std::string_view name) {
  for (std::size_t i = 0; i < scenes::kRebuildStrategyNames.size(); ++i)
    if (name == scenes::kRebuildStrategyNames[i]) return static_cast<RebuildStrategy>(i);
  return std::nullopt;
}

ObjectOctrees::ObjectOctrees(octree::BuildScheduler::Backend backend, int threads, const octree::BuildSettings& build)
    : ObjectOctrees(ObjectOctreesSettings{backend, threads, build}) {}

ObjectOctrees::ObjectOctrees(const ObjectOctreesSettings& settings)
    : settings_(settings),
      build_settings_(settings.build),
      solid_alpha_(std::make_shared<const octree::AlphaLut>(octree::AlphaLut::solid8())) {
  if (settings.units_per_tick > 0) {
    const int hw = static_cast<int>(std::thread::hardware_concurrency());
    runner_ = std::make_unique<WorkUnitRunner>(settings.threads > 0 ? settings.threads : std::max(1, hw - 1));
  } else {
    scheduler_ = std::make_unique<octree::BuildScheduler>(settings.backend, settings.threads);
  }
}

ObjectOctrees::~ObjectOctrees() {
  if (runner_) runner_->wait();
}

int ObjectOctrees::threads() const { return runner_ ? runner_->threads() : scheduler_->threads(); }

std::vector<std::uint64_t> ObjectOctrees::sorted_keys() const {
  std::vector<std::uint64_t> keys;
  keys.reserve(objects_.size());
  for (const auto& [k, t] : objects_) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  return keys;
}

void ObjectOctrees::schedule(std::span<const ObjectEvent> events, const VolumeLookup& volumes,
                             std::uint64_t frame, const ScreenSize& screen_size) {
  RUBBLE_PROFILE_SCOPE("octree.schedule");
  if (runner_) runner_->wait();  // the tick's units are done: builds can be looked at
  const std::int64_t now = now_ns();
  dirty_keys_.clear();
  for (const ObjectEvent& e : events) {
    const std::uint64_t k = e.object.key();
    switch (e.kind) {
      case ObjectEvent::Kind::Created: {
        Tracked& t = objects_[k];
        t = Tracked{};
        t.object = e.object;
        t.created_frame = frame;
        if (const voxel::MaterialVolume* vol = volumes(e.object)) t.palette = vol->palette;
        dirty_keys_.push_back(k);
        break;
      }
      case ObjectEvent::Kind::Edited: {
        auto it = objects_.find(k);
        if (it == objects_.end()) break;
        const Edit edit{e.version, e.dirty, now, frame};
        it->second.edits_since_complete.push_back(edit);
        it->second.edits_unshown.push_back(edit);
        dirty_keys_.push_back(k);
        break;
      }
      case ObjectEvent::Kind::Destroyed: {
        auto it = objects_.find(k);
        if (it == objects_.end()) break;
        for (InFlight& f : it->second.in_flight) f.build->cancel();
        if (it->second.ever_published) removed_pending_.push_back(e.object);
        objects_.erase(it);
        break;
      }
    }
  }

  // Edits that waited for an old build are tried again with this frame's.
  dirty_keys_.insert(dirty_keys_.end(), deferred_keys_.begin(), deferred_keys_.end());
  deferred_keys_.clear();
  std::sort(dirty_keys_.begin(), dirty_keys_.end());
  dirty_keys_.erase(std::unique(dirty_keys_.begin(), dirty_keys_.end()), dirty_keys_.end());
  for (const std::uint64_t k : dirty_keys_) {
    auto it = objects_.find(k);
    if (it == objects_.end()) continue;
    Tracked& t = it->second;
    const voxel::MaterialVolume* vol = volumes(t.object);
    if (vol == nullptr) continue;
    // Not shown up to date for too long (edits keep cancelling its builds): let the build in
    // flight finish and send the newer edits after it.
    const std::uint64_t waiting_since = !t.ever_complete            ? t.created_frame
                                        : t.edits_unshown.empty() ? frame
                                                                  : t.edits_unshown.front().frame;
    const bool build_running = std::any_of(t.in_flight.begin(), t.in_flight.end(), [](const InFlight& f) {
      return !f.build->done() && !f.build->cancelled();
    });
    if (settings_.strategy != RebuildStrategy::Study && build_running && frame - waiting_since >= kMaxCancelAgeFrames) {
      deferred_keys_.push_back(k);
      continue;
    }
    const float priority = screen_size ? screen_size(t.object) : static_cast<float>(vol->indices.data().size());
    submit(t, *vol, priority);
  }
}

void ObjectOctrees::submit(Tracked& t, const voxel::MaterialVolume& volume, float priority) {
  // The snapshot the worker reads while the game goes on editing the original.
  auto snapshot = std::make_shared<const voxel::Volume8>(volume.indices);
  stats_.snapshot_bytes += snapshot->data().size();
  auto reader = std::make_shared<octree::SnapshotAlphaReader<std::uint8_t>>(snapshot, solid_alpha_);

  std::shared_ptr<octree::ProgressiveBuild> build;
  const bool incremental = settings_.strategy != RebuildStrategy::Study;  // the study rebuilt from scratch
  if (incremental && t.complete_builder && t.complete_builder->dims() == snapshot->dims()) {
    voxel::DirtyBox dirty;
    for (const Edit& e : t.edits_since_complete) dirty = dirty.merged(e.box);
    auto builder = std::make_shared<octree::OctreeBuilder>(*t.complete_builder);
    build = std::make_shared<octree::ProgressiveBuild>(reader, std::move(builder), dirty.clamped(snapshot->dims()),
                                                       octree::ProgressiveSettings{}, t.complete_octree);
    ++stats_.incremental_builds;
  } else {
    build = std::make_shared<octree::ProgressiveBuild>(reader, build_settings_);
  }
  // The scheduler cancels the object's queued or running build (it is stale now); a
  // complete one is still delivered.
  stats_.builds_superseded += static_cast<std::uint64_t>(
      std::count_if(t.in_flight.begin(), t.in_flight.end(), [](const InFlight& f) { return !f.build->done(); }));
  if (scheduler_) {
    const std::int64_t edit_time = t.edits_unshown.empty() ? now_ns() : t.edits_unshown.front().time_ns;
    scheduler_->submit(t.object.key(), build, priority, edit_time);
  } else {
    for (InFlight& f : t.in_flight)
      if (!f.build->done()) f.build->cancel();  // as the scheduler does: the older build is stale
  }
  std::erase_if(t.in_flight, [](const InFlight& f) { return f.build->cancelled() && !f.build->done(); });
  InFlight f{std::move(build), snapshot, priority};
  f.submitted_ns = now_ns();
  f.counts_first_level = !t.edits_unshown.empty();
  f.first_edit_frame = t.edits_unshown.empty() ? 0 : t.edits_unshown.front().frame;
  t.in_flight.push_back(std::move(f));
  ++stats_.builds_submitted;
}

std::optional<ObjectOctrees::ObjectInfo> ObjectOctrees::info(ObjectId object) const {
  const auto it = objects_.find(object.key());
  if (it == objects_.end()) return std::nullopt;
  const Tracked& t = it->second;
  return ObjectInfo{t.complete_version, t.ever_complete, t.last_build_ms, t.builds, t.in_flight.size()};
}

void ObjectOctrees::take_finished(Tracked& t, const std::shared_ptr<octree::ProgressiveBuild>& build,
                                  std::uint64_t frame) {
  auto it = std::find_if(t.in_flight.begin(), t.in_flight.end(),
                         [&](const InFlight& f) { return f.build == build; });
  if (it == t.in_flight.end()) return;
  const InFlight done = *it;
  t.in_flight.erase(it);
  const std::uint64_t v = build->version();
  if (t.ever_complete && v <= t.complete_version) {  // an older build finished late
    ++stats_.builds_superseded;
    return;
  }
  // Done builds are no longer touched by any worker: their pyramid is the new base.
  ++stats_.builds_completed;
  t.complete_builder = build->builder();
  t.complete_octree = build->latest();
  t.complete_version = v;
  t.ever_complete = true;
  t.last_build_ms = ns_to_ms(now_ns() - done.submitted_ns);
  ++t.builds;
  std::erase_if(t.edits_since_complete, [&](const Edit& e) { return e.version <= v; });
  publish(t, done, t.complete_octree, frame);
}

void ObjectOctrees::publish(Tracked& t, const InFlight& from, std::shared_ptr<const octree::Octree> tree,
                            std::uint64_t frame) {
  OctreePublication p;
  p.object = t.object;
  p.octree = std::move(tree);
  p.snapshot = from.snapshot;
  p.palette = &t.palette;
  p.first = !t.ever_published;
  const std::uint64_t v = from.snapshot->version();
  const bool complete = p.octree->complete;
  if (p.first || !complete) {
    // Young objects send their whole (small) volume with each level.
    p.dirty = {glm::ivec3(0), from.snapshot->dims()};
  } else {
    for (const Edit& e : t.edits_unshown)
      if (e.version <= v) p.dirty = p.dirty.merged(e.box);
    p.dirty = p.dirty.clamped(from.snapshot->dims());
  }
  if (complete) {
    const std::int64_t now = now_ns();
    for (const Edit& e : t.edits_unshown)
      if (e.version <= v) {
        stats_.edit_to_complete_frames.push_back(static_cast<int>(frame - e.frame));
        stats_.edit_to_complete_ms.push_back(ns_to_ms(now - e.time_ns));
      }
    std::erase_if(t.edits_unshown, [&](const Edit& e) { return e.version <= v; });
    ++stats_.complete_publications;
  }
  if (p.first) stats_.create_to_first_level_frames.push_back(static_cast<int>(frame - t.created_frame));
  t.ever_published = true;
  t.published_level = p.octree->ready_level;
  t.shown = p.octree;
  ++stats_.publications;
  publications_.push_back(std::move(p));
}

std::span<const OctreePublication> ObjectOctrees::collect(std::uint64_t frame) {
  RUBBLE_PROFILE_SCOPE("octree.collect");
  publications_.clear();
  removed_.swap(removed_pending_);
  removed_pending_.clear();
  if (runner_) {
    collect_budgeted(frame);
  } else {
    for (const octree::BuildScheduler::Finished& f : scheduler_->collect()) {
      auto it = objects_.find(f.object_id);
      if (it == objects_.end()) continue;  // destroyed while it was built
      take_finished(it->second, f.build, frame);
    }
    publish_partial_levels(frame);
  }
  // One order whatever finished first: a replay's frames are the same on every run.
  std::stable_sort(publications_.begin(), publications_.end(),
                   [](const OctreePublication& a, const OctreePublication& b) { return a.object.key() < b.object.key(); });
  return publications_;
}

void ObjectOctrees::publish_partial_levels(std::uint64_t frame) {
  // Objects that have never been complete show their coarse levels as they appear; with the
  // incremental and study strategies, so do edited objects. Any order: collect() sorts what
  // this publishes, so the frame's hot path sorts no keys here.
  for (auto& [k, t] : objects_) {
    std::erase_if(t.in_flight, [](const InFlight& f) { return f.build->cancelled() && !f.build->done(); });
    const bool shows_levels = !t.ever_complete || settings_.strategy != RebuildStrategy::KeepComplete;
    if (!shows_levels || t.in_flight.empty()) continue;
    InFlight& newest = t.in_flight.back();
    std::shared_ptr<const octree::Octree> latest = newest.build->latest();
    if (!latest || latest->complete) continue;
    // Young objects under keep-complete never step back to a coarser level than they showed.
    const int shown_level = settings_.strategy == RebuildStrategy::KeepComplete ? t.published_level : newest.published_level;
    if (latest->ready_level <= shown_level) continue;
    newest.published_level = latest->ready_level;
    if (newest.counts_first_level) {
      stats_.edit_to_first_level_frames.push_back(static_cast<int>(frame - newest.first_edit_frame));
      newest.counts_first_level = false;
    }
    publish(t, newest, latest, frame);
  }
}

void ObjectOctrees::collect_budgeted(std::uint64_t frame) {
  runner_->wait();
  std::uint64_t nodes = 0;
  for (const auto& [build, before] : tick_nodes_) {
    const auto latest = build->latest();
    const std::size_t now = latest ? latest->nodes.size() : 0;
    nodes += now > before ? now - before : 0;
  }
  tick_nodes_.clear();
  stats_.nodes_built_per_frame.push_back(nodes);
  stats_.work_units = runner_->units_run();
  stats_.work_ms = runner_->busy_ms();
  for (const std::uint64_t k : sorted_keys()) {
    Tracked& t = objects_.at(k);
    std::vector<std::shared_ptr<octree::ProgressiveBuild>> done;
    for (const InFlight& f : t.in_flight)
      if (f.build->done()) done.push_back(f.build);
    for (const auto& b : done) take_finished(t, b, frame);
  }
  publish_partial_levels(frame);
  start_budgeted_tick();
}

void ObjectOctrees::start_budgeted_tick() {
  struct Candidate {
    std::shared_ptr<octree::ProgressiveBuild> build;
    float priority;
    std::uint64_t key;
  };
  std::vector<Candidate> live;
  for (const std::uint64_t k : sorted_keys())
    for (const InFlight& f : objects_.at(k).in_flight)
      if (!f.build->done() && !f.build->cancelled()) live.push_back({f.build, f.priority, k});
  if (live.empty()) return;
  // Largest on screen first, then by object: the budget's share goes the same way every run.
  std::stable_sort(live.begin(), live.end(), [](const Candidate& a, const Candidate& b) { return a.priority > b.priority; });
  const std::uint32_t budget = settings_.units_per_tick;
  const std::size_t n = std::min<std::size_t>(live.size(), budget);
  std::vector<WorkUnitRunner::Job> jobs;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t share = budget / static_cast<std::uint32_t>(n) + (i < budget % n ? 1u : 0u);
    const auto latest = live[i].build->latest();
    tick_nodes_.emplace_back(live[i].build, latest ? latest->nodes.size() : 0);
    jobs.push_back({live[i].build, share});
  }
  runner_->start(std::move(jobs));
}

void ObjectOctrees::wait_idle() {
  if (scheduler_) {
    scheduler_->wait_idle();
    return;
  }
  runner_->wait();
  for (const auto& [k, t] : objects_)
    for (const InFlight& f : t.in_flight)
      if (!f.build->cancelled()) f.build->run_to_completion();
}

void ObjectOctrees::finish(const VolumeLookup& volumes, std::uint64_t frame) {
  wait_idle();
  while (!deferred_keys_.empty()) {
    schedule({}, volumes, frame);  // nothing runs now, so nothing is deferred again
    wait_idle();
  }
}

std::shared_ptr<const octree::Octree> ObjectOctrees::published(ObjectId object) const {
  auto it = objects_.find(object.key());
  if (it == objects_.end()) return nullptr;
  return it->second.ever_complete ? it->second.complete_octree : nullptr;
}

std::shared_ptr<const octree::Octree> ObjectOctrees::shown(ObjectId object) const {
  auto it = objects_.find(object.key());
  return it == objects_.end() ? nullptr : it->second.shown;
}

}  // namespace rubble::runtime
