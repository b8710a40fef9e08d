#include "bench/vdb_peers.hpp"

#include <nanovdb/util/GridBuilder.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>

#include "rubble/core/clock.hpp"

namespace rubble::bench {

PeerBuild nanovdb_grid_builder(const std::vector<std::uint8_t>& alpha, glm::ivec3 d) {
  PeerBuild r;
  const std::int64_t t0 = now_ns();
  nanovdb::GridBuilder<float> builder(0.0f);
  auto acc = builder.getAccessor();
  std::size_t i = 0;
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x, ++i)
        if (alpha[i] != 0) acc.setValue(nanovdb::Coord(x, y, z), static_cast<float>(alpha[i]) / 255.0f);
  auto handle = builder.getHandle<>();
  r.ms = ns_to_ms(now_ns() - t0);
  r.bytes = handle.size();
  if (const auto* grid = handle.grid<float>()) r.nodes = grid->activeVoxelCount();
  return r;
}

PeerBuild openvdb_copy_from_dense(const std::vector<std::uint8_t>& alpha, glm::ivec3 d) {
  static const bool initialised = (openvdb::initialize(), true);
  (void)initialised;
  // Our data is x-fastest; OpenVDB's LayoutZYX has z fastest, so index it as (z, y, x).
  std::vector<float> values(alpha.size());
  for (std::size_t i = 0; i < alpha.size(); ++i) values[i] = static_cast<float>(alpha[i]) / 255.0f;
  const openvdb::CoordBBox box(openvdb::Coord(0), openvdb::Coord(d.z - 1, d.y - 1, d.x - 1));
  openvdb::tools::Dense<float, openvdb::tools::LayoutZYX> dense(box, values.data());
  PeerBuild r;
  const std::int64_t t0 = now_ns();
  auto grid = openvdb::FloatGrid::create(0.0f);
  openvdb::tools::copyFromDense(dense, *grid, 0.0f);
  r.ms = ns_to_ms(now_ns() - t0);
  r.nodes = grid->activeVoxelCount();
  r.bytes = grid->memUsage();
  return r;
}

}  // namespace rubble::bench
