#pragma once
// Where the octree panel's builds run, the 2011 study's build modes: at once (the frame waits),
// on one dedicated thread (the window goes on; the tree appears when done), or on the main
// thread in the time left in each frame (a progressive build of Rubble's tree, cut into
// bounded units). The builders' own threading (Rubble's pool, the per-octant threads) is the
// builder's choice. A new request while a thread build runs lets that build finish unseen (the
// study's builders cannot stop); a progressive one is cancelled.

#include <cstdint>
#include <future>
#include <list>
#include <memory>
#include <optional>

#include "modes/view_octree.hpp"

namespace rubble::modes {

enum class PanelBuildMode { AtOnce, OneThread, FrameTime };
const char* panel_build_mode_name(PanelBuildMode mode);  // "at-once", "one-thread", "frame-time"

class PanelOctreeBuilder {
 public:
  ~PanelOctreeBuilder();
  void start(PanelBuildMode mode, std::shared_ptr<const scenes::LoadedVolume> volume, std::shared_ptr<const octree::AlphaLut> lut,
             int builder, int depth, float threshold);
  // Runs a frame-time build until `deadline_ns`; the finished octree, once, when there is one.
  std::optional<PanelOctree> poll(std::int64_t deadline_ns);
  bool busy() const { return thread_.valid() || progressive_ != nullptr; }

 private:
  std::future<PanelOctree> thread_;
  std::list<std::future<PanelOctree>> abandoned_;  // superseded thread builds, let finish
  std::optional<PanelOctree> ready_;               // an at-once build, handed out by poll
  std::unique_ptr<octree::ProgressiveBuild> progressive_;
  std::int64_t started_ns_ = 0, work_ns_ = 0;
  int frames_ = 0;
};

}  // namespace rubble::modes
