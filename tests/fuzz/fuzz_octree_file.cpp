// Fuzzes the octree file loader: any bytes give an Octree whose structure was checked, or an
// Error, never a crash. The checksum would reject almost every mutation, so the fuzzer also
// tries each input with its checksum recomputed, to reach the structural checks behind it.
#include <cstdint>
#include <cstring>
#include <vector>

#include "rubble/core/hash.hpp"
#include "rubble/octree/inspect.hpp"
#include "rubble/octree/octree_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rubble::octree;
  auto check = [](std::span<const std::uint8_t> bytes) {
    auto tree = parse_octree(bytes, "fuzz.rbo");
    if (tree && tree.value().nodes.size() < 100000) {
      std::size_t n = 0;
      for_each_node(tree.value(), [&](const NodeRecord&) { ++n; });
    }
  };
  check(std::span(data, size));
  if (size >= 8) {
    std::vector<std::uint8_t> fixed(data, data + size);
    const std::uint64_t sum = rubble::hash_bytes(fixed.data(), fixed.size() - 8);
    std::memcpy(fixed.data() + fixed.size() - 8, &sum, 8);
    check(fixed);
  }
  return 0;
}
