#include "replay/replay_checks.hpp"

namespace rubble::replay {

scenes::ReplayCheck make_check(std::int64_t tick, const runtime::StateHashes& h) {
  return {tick, h.state, h.physics, h.volumes, h.octrees};
}

std::optional<std::string_view> diverged(const scenes::ReplayCheck& expected, const runtime::StateHashes& got, bool compare_octrees) {
  // Physics first: voxels and octrees follow from what the bodies did.
  if (expected.physics != got.physics) return "physics";
  if (expected.volumes != got.volumes) return "volumes";
  if (!compare_octrees) return std::nullopt;
  if (expected.octrees != got.octrees) return "octrees";
  if (expected.state != got.state) return "state";
  return std::nullopt;
}

}  // namespace rubble::replay
