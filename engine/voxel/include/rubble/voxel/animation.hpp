#pragma once
// Pre-recorded volume animation: a numbered sequence of .raw files (frame_000.raw,
// frame_001.raw, ...), or the models of a .vox file taken as frames.

#include <filesystem>
#include <vector>

#include "rubble/voxel/raw_io.hpp"
#include "rubble/voxel/vox_io.hpp"

namespace rubble::voxel {

struct ScalarAnimation {
  std::vector<ScalarVolume> frames;
  std::vector<std::filesystem::path> files;
};

// Loads `first` and every following file whose name differs only by the frame number (the last
// run of digits in the name, same zero padding), until one is missing. All frames share
// `format`; together they must fit limits.max_bytes.
Result<ScalarAnimation> load_raw_sequence(const std::filesystem::path& first, const RawFormat& format,
                                          const VolumeLimits& limits = {});

// The models of a .vox file as animation frames, each with the file's palette.
std::vector<MaterialVolume> vox_frames(const VoxFile& file, std::string_view name);

}  // namespace rubble::voxel
