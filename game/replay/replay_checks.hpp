#pragma once
// A replay's checkpoints against a run's state hashes: what `record` writes and `replay
// --verify` compares, naming the first subsystem that diverged.

#include <cstdint>
#include <optional>
#include <string_view>

#include "runtime/game.hpp"

namespace rubble::replay {

// Checks are written every this many ticks, and at the end.
inline constexpr std::int64_t kCheckEveryTicks = 60;

scenes::ReplayCheck make_check(std::int64_t tick, const runtime::StateHashes& hashes);

// The first subsystem whose hash differs from the check: "physics", "volumes", "octrees"
// (skipped when `compare_octrees` is false: a run with another strategy or budget than the
// recording shows other octrees), else "state" when only the combined hash differs; none when
// they agree.
std::optional<std::string_view> diverged(const scenes::ReplayCheck& expected, const runtime::StateHashes& got, bool compare_octrees);

}  // namespace rubble::replay
