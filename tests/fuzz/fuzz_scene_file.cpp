// Fuzzes the scene and replay parsers: any bytes give a Scene or an Error, never a crash, and
// never more memory than the limits allow. The scene's files are looked up in the corpus
// folder only (FUZZ_SCENE_DIR), so a mutated input can name the test's small .vox and .raw.
#include <cstdint>
#include <string_view>

#include "scenes/scene_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rubble::scenes;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const SceneLimits limits{.max_objects = 64, .max_generated_axis = 64, .max_voxels = std::uint64_t{1} << 20};
  (void)parse_scene(text, "fuzz.json", {FUZZ_SCENE_DIR, FUZZ_SCENE_DIR}, limits);
  Scene scene;
  (void)parse_replay(text, "fuzz.jsonl", scene);
  return 0;
}
