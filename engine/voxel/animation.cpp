#include "rubble/voxel/animation.hpp"

#include <cctype>

namespace rubble::voxel {
namespace {

// Splits "frame_007.raw.gz" into prefix "frame_", number 7, width 3, suffix ".raw.gz".
struct NumberedName {
  std::string prefix, suffix;
  long long number = 0;
  std::size_t width = 0;
};

std::optional<NumberedName> split_number(const std::string& name) {
  std::size_t end = name.size();
  while (end > 0 && !std::isdigit(static_cast<unsigned char>(name[end - 1]))) --end;
  if (end == 0) return std::nullopt;
  std::size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(name[begin - 1]))) --begin;
  if (end - begin > 12) return std::nullopt;
  NumberedName n;
  n.prefix = name.substr(0, begin);
  n.suffix = name.substr(end);
  n.number = std::stoll(name.substr(begin, end - begin));
  n.width = end - begin;
  return n;
}

std::string numbered(const NumberedName& n, long long number) {
  std::string digits = std::to_string(number);
  if (digits.size() < n.width) digits.insert(0, n.width - digits.size(), '0');
  return n.prefix + digits + n.suffix;
}

}  // namespace

Result<ScalarAnimation> load_raw_sequence(const std::filesystem::path& first, const RawFormat& format,
                                          const VolumeLimits& limits) {
  const auto parts = split_number(first.filename().string());
  if (!parts)
    return make_error(first.string(), ": an animation's first file needs a frame number in its "
                                      "name, e.g. frame_000.raw");
  ScalarAnimation anim;
  const std::uint64_t frame_bytes = static_cast<std::uint64_t>(format.dims.x) * format.dims.y *
                                    format.dims.z * static_cast<std::uint64_t>(format.bits / 8);
  for (long long k = parts->number;; ++k) {
    const std::filesystem::path file = first.parent_path() / numbered(*parts, k);
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) break;
    if (frame_bytes * (anim.frames.size() + 1) > limits.max_bytes)
      return make_error(file.string(), ": the animation's frames together exceed the memory limit of ",
                        limits.max_bytes >> 20, " MiB");
    RUBBLE_TRY(ScalarVolume frame, load_raw(file, format, limits));
    anim.frames.push_back(std::move(frame));
    anim.files.push_back(file);
  }
  if (anim.frames.empty()) return make_error(first.string(), ": no such file");
  return anim;
}

std::vector<MaterialVolume> vox_frames(const VoxFile& file, std::string_view name) {
  std::vector<MaterialVolume> frames;
  frames.reserve(file.models.size());
  for (std::size_t i = 0; i < file.models.size(); ++i)
    frames.push_back(file.material(i, str(name, "#", i)));
  return frames;
}

}  // namespace rubble::voxel
