// GPU octree generation: base cells (4^3 bricks), the sum/range pyramid bottom-up, then
// emission top-down, one level at a time (count -> exclusive scan -> write). See
// docs/octree.md, "Generation on the GPU".

#include "rubble/render/gpu_octree_builder.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "gl.hpp"
#include "rubble/core/assert.hpp"
#include "rubble/core/profile.hpp"

namespace rubble::render {
namespace {

constexpr int kLocal = 64;       // local size of the cell and node passes
constexpr int kScanBlock = 256;  // local size (and block) of the scan

int groups(std::size_t n, int local) { return static_cast<int>((n + static_cast<std::size_t>(local) - 1) / static_cast<std::size_t>(local)); }

// The std140 layout of `LevelInfo` in octree_gen.glsl.
struct LevelInfoStd140 {
  std::int32_t offset, pad0, pad1, pad2;
  std::int32_t grid[4];
};
constexpr int kMaxLevels = 16;

// Texture fetches too: the ray caster reads the tree's buffers as buffer textures.
void barrier() {
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_UNIFORM_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT |
                  GL_TEXTURE_FETCH_BARRIER_BIT);
}

std::uint32_t read_uint(GLuint buffer, std::size_t index) {
  std::uint32_t v = 0;
  glGetNamedBufferSubData(buffer, static_cast<GLintptr>(index * sizeof(std::uint32_t)), sizeof(v), &v);
  return v;
}

glm::ivec3 ceil_div(glm::ivec3 a, int b) { return (a + (b - 1)) / b; }

// The scan's buffer keeps each of its arrays at a multiple of 64 entries.
template <class N>
N align64(N n) { return (n + 63) / 64 * 64; }

std::size_t cell_count(glm::ivec3 count) { return static_cast<std::size_t>(count.x) * count.y * count.z; }

}  // namespace

Result<GpuOctreeBuilder> GpuOctreeBuilder::create() {
  GpuOctreeBuilder b;
  RUBBLE_TRY(b.pyramid_, ShaderProgram::build_compute("octree_pyramid.comp", {"VOLUME_KIND 0"}));
  RUBBLE_TRY(b.scan_blocks_, ShaderProgram::build_compute("octree_scan.comp", {"SCAN_BLOCKS"}));
  RUBBLE_TRY(b.scan_add_, ShaderProgram::build_compute("octree_scan.comp", {"SCAN_ADD"}));
  b.levels_ubo_ = create_storage_buffer(sizeof(LevelInfoStd140) * kMaxLevels);
  b.header_ = create_storage_buffer(4 * sizeof(std::uint32_t));
  return b;
}

Result<GpuOctreeBuilder::Programs*> GpuOctreeBuilder::programs_for(VolumeKind kind) {
  const auto k = static_cast<std::size_t>(kind);
  if (!programs_[k]) {
    const std::string define = "VOLUME_KIND " + std::to_string(k);
    auto p = std::make_unique<Programs>();
    RUBBLE_TRY(p->bricks, ShaderProgram::build_compute("octree_bricks.comp", {define}));
    RUBBLE_TRY(p->emit_count, ShaderProgram::build_compute("octree_emit.comp", {define, "EMIT_COUNT"}));
    RUBBLE_TRY(p->emit_write, ShaderProgram::build_compute("octree_emit.comp", {define, "EMIT_WRITE"}));
    programs_[k] = std::move(p);
  }
  return programs_[k].get();
}

void GpuOctreeBuilder::allocate(glm::ivec3 dims, int max_level, int depth) {
  const bool same = dims == dims_ && max_level == max_level_ && depth == depth_ && pyramid_buffer_;
  dims_ = dims;
  max_level_ = max_level;
  depth_ = depth;
  base_level_ = std::max(max_level - 2, 0);
  base_size_ = 1 << (max_level - base_level_);
  const bool bricks = max_level >= 2 && depth >= max_level - 1;
  node_levels_ = bricks ? max_level - 1 : depth + 1;
  grids_.assign(static_cast<std::size_t>(base_level_) + 1, glm::ivec3(1));
  offsets_.assign(grids_.size(), 0);
  std::size_t total = 0;
  std::vector<LevelInfoStd140> info(kMaxLevels, LevelInfoStd140{});
  for (int lv = 0; lv <= base_level_; ++lv) {
    const glm::ivec3 g = ceil_div(dims, 1 << (max_level - lv));
    grids_[static_cast<std::size_t>(lv)] = g;
    offsets_[static_cast<std::size_t>(lv)] = total;
    info[static_cast<std::size_t>(lv)] = {static_cast<std::int32_t>(total), 0, 0, 0, {g.x, g.y, g.z, 0}};
    total += cell_count(g);
  }
  // Nodes of a level are cells of it that overlap the volume; the level below the pyramid (a
  // volume of side 2) has at most 8.
  max_level_nodes_ = 1;
  node_bound_ = 0;
  for (int lv = 0; lv < node_levels_; ++lv) {
    const std::size_t n = lv <= base_level_ ? cell_count(grids_[static_cast<std::size_t>(lv)]) : 8u;
    max_level_nodes_ = std::max(max_level_nodes_, n);
    node_bound_ += n;
  }
  const glm::ivec3 bg = grids_.back();
  brick_bound_ = bricks ? cell_count(bg) : 0;
  glNamedBufferSubData(levels_ubo_.get(), 0, static_cast<GLsizeiptr>(sizeof(LevelInfoStd140) * info.size()), info.data());
  if (same) return;
  pyramid_buffer_ = create_storage_buffer(total * 4 * sizeof(std::uint32_t));
  base_bits_ = create_storage_buffer(cell_count(bg) * 2 * sizeof(std::uint32_t));
  cells_[0] = create_storage_buffer(max_level_nodes_ * sizeof(std::uint32_t));
  cells_[1] = create_storage_buffer(max_level_nodes_ * sizeof(std::uint32_t));
  // The counts (N + 1) and the block totals of each recursion of the scan, each aligned.
  std::size_t scan_entries = 0;
  for (std::size_t n = max_level_nodes_ + 1; ; n = (n + kScanBlock - 1) / kScanBlock) {
    scan_entries += align64(n);
    if (n <= 1) break;
  }
  scan_buffer_ = create_storage_buffer((scan_entries + 64) * sizeof(std::uint32_t));
}

void GpuOctreeBuilder::bind_common(const GpuVolume& volume) {
  glBindTextureUnit(0, volume.volume_texture());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, alpha_table_.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, pyramid_buffer_.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, base_bits_.get());
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, levels_ubo_.get());
}

// One pass over `items` (threads of `local` a group), counted, and the barrier before the next.
void GpuOctreeBuilder::dispatch(std::size_t items, int local) {
  glDispatchCompute(static_cast<GLuint>(groups(items, local)), 1, 1);
  ++dispatches_;
  barrier();
}

void GpuOctreeBuilder::run_bricks(const GpuVolume& volume, glm::ivec3 box_min, glm::ivec3 box_max) {
  Programs* p = programs_[static_cast<std::size_t>(volume.kind())].get();
  const glm::ivec3 count = box_max - box_min;
  const std::size_t n = cell_count(count);
  if (n == 0) return;
  ShaderProgram& prog = p->bricks;
  prog.use();
  prog.set("dims", dims_);
  prog.set("a_min", a_min_);
  prog.set("base_level", base_level_);
  prog.set("base_size", base_size_);
  prog.set("box_min", box_min);
  prog.set("box_count", count);
  dispatch(n, kLocal);
}

void GpuOctreeBuilder::run_pyramid(int level, glm::ivec3 box_min, glm::ivec3 box_max) {
  const glm::ivec3 count = box_max - box_min;
  const std::size_t n = cell_count(count);
  if (n == 0) return;
  pyramid_.use();
  pyramid_.set("dims", dims_);
  pyramid_.set("level", level);
  pyramid_.set("box_min", box_min);
  pyramid_.set("box_count", count);
  dispatch(n, kLocal);
}

// One of the scan's two passes (block scans, then adding the scanned block totals back) over
// scan[offset .. offset + count), one group a block, the block totals at sums_offset.
void GpuOctreeBuilder::run_scan_pass(ShaderProgram& pass, int offset, int count, int sums_offset) {
  pass.use();
  pass.set("data_offset", offset);
  pass.set("sums_offset", sums_offset);
  pass.set("count", count);
  dispatch(static_cast<std::size_t>(count), kScanBlock);
}

// Exclusive scan of scan[offset .. offset + count) in place; block totals from free_offset.
void GpuOctreeBuilder::scan(int offset, int count, int free_offset) {
  const int blocks = groups(static_cast<std::size_t>(count), kScanBlock);
  run_scan_pass(scan_blocks_, offset, count, free_offset);
  if (blocks == 1) return;
  scan(free_offset, blocks, free_offset + align64(blocks));
  run_scan_pass(scan_add_, offset, count, free_offset);
}

Result<GpuBuildInfo> GpuOctreeBuilder::build(const GpuVolume& volume, const octree::AlphaLut& alpha,
                                             const octree::BuildSettings& settings, GpuOctree& out) {
  RUBBLE_PROFILE_SCOPE("octree.gpu_build");
  if (settings.rule != octree::SubdivisionRule::Exact)
    return make_error("the GPU octree builder implements the exact subdivision rule only");
  const glm::ivec3 dims = volume.dims();
  if (glm::any(glm::greaterThan(dims, glm::ivec3(1024))) || glm::any(glm::lessThan(dims, glm::ivec3(1))))
    return make_error("the GPU octree builder takes volumes of 1 to 1024 voxels a side, not ", dims.x, "x", dims.y,
                      "x", dims.z);
  const int bits = volume.kind() == VolumeKind::Scalar16 ? 16 : 8;
  if (alpha.bits() != bits)
    return make_error("the alpha table is for ", alpha.bits(), "-bit values, the volume holds ", bits, "-bit ones");
  RUBBLE_TRY([[maybe_unused]] Programs* const programs, programs_for(volume.kind()));
  const int max_level = octree::max_level_for(dims);
  const int depth = settings.depth < 0 ? max_level : std::min(settings.depth, max_level);
  dispatches_ = 0;
  threshold_ = settings.threshold;
  a_min_ = 256;
  for (int a = 0; a < 256; ++a)
    if (octree::exists_at(static_cast<std::uint64_t>(a), 1, settings.threshold)) {
      a_min_ = a;
      break;
    }
  // The table, one uint per entry (a 16-bit window's 65536 entries: 256 KiB, sent per build).
  const auto table = alpha.table();
  std::vector<std::uint32_t> entries(table.begin(), table.end());
  if (!alpha_table_ || alpha_entries_ != entries.size()) {
    alpha_table_ = create_storage_buffer(entries.size() * sizeof(std::uint32_t));
    alpha_entries_ = entries.size();
  }
  glNamedBufferSubData(alpha_table_.get(), 0, static_cast<GLsizeiptr>(entries.size() * sizeof(std::uint32_t)), entries.data());
  allocate(dims, max_level, depth);
  bind_common(volume);
  run_bricks(volume, glm::ivec3(0), grids_.back());
  bind_common(volume);
  for (int lv = base_level_ - 1; lv >= 0; --lv) run_pyramid(lv, glm::ivec3(0), grids_[static_cast<std::size_t>(lv)]);
  return emit(volume, out);
}

Result<GpuBuildInfo> GpuOctreeBuilder::update(const GpuVolume& volume, const voxel::DirtyBox& dirty, GpuOctree& out) {
  RUBBLE_PROFILE_SCOPE("octree.gpu_update");
  RUBBLE_ASSERT(pyramid_buffer_ && volume.dims() == dims_, "GpuOctreeBuilder::update: build this volume first");
  dispatches_ = 0;
  const voxel::DirtyBox box = dirty.clamped(dims_);
  if (!box.empty()) {
    bind_common(volume);
    glm::ivec3 lo = box.min / base_size_;
    glm::ivec3 hi = glm::min(ceil_div(box.max, base_size_), grids_.back());
    run_bricks(volume, lo, hi);
    for (int lv = base_level_ - 1; lv >= 0; --lv) {
      lo = lo / 2;
      hi = glm::min(ceil_div(hi, 2), grids_[static_cast<std::size_t>(lv)]);
      run_pyramid(lv, lo, hi);
    }
  }
  return emit(volume, out);
}

Result<GpuBuildInfo> GpuOctreeBuilder::emit(const GpuVolume& volume, GpuOctree& out) {
  Programs* p = programs_[static_cast<std::size_t>(volume.kind())].get();
  out.reserve(node_bound_, brick_bound_);
  bind_common(volume);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, scan_buffer_.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, out.node_buffer());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, out.brick_buffer());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 8, header_.get());
  const std::uint32_t root_cell = 0;
  glNamedBufferSubData(cells_[0].get(), 0, sizeof(root_cell), &root_cell);
  GpuBuildInfo info;
  info.dims = dims_;
  info.max_level = max_level_;
  info.depth = depth_;
  info.threshold = threshold_;
  info.node_levels = node_levels_;
  info.level_begin = {0, 1};
  const bool uses_bricks = max_level_ >= 2 && depth_ >= max_level_ - 1;
  std::size_t n = 1;
  int current = 0;
  for (int d = 0; d < node_levels_; ++d) {
    const bool brick_level = uses_bricks && d == max_level_ - 2;
    const bool last = brick_level || d + 1 >= node_levels_;
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, cells_[current].get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, cells_[1 - current].get());
    for (ShaderProgram* prog : {&p->emit_count, &p->emit_write}) {
      prog->set("dims", dims_);
      prog->set("a_min", a_min_);
      prog->set("level", d);
      prog->set("max_level", max_level_);
      prog->set("depth", depth_);
      prog->set("base_level", base_level_);
      prog->set("brick_level", brick_level ? 1 : 0);
      prog->set("node_count", static_cast<int>(n));
      prog->set("level_begin", static_cast<int>(info.level_begin[static_cast<std::size_t>(d)]));
      prog->set("next_begin", static_cast<int>(info.level_begin[static_cast<std::size_t>(d)] + n));
    }
    p->emit_count.use();
    dispatch(n + 1, kLocal);
    scan(0, static_cast<int>(n + 1), static_cast<int>(align64(n + 1)));
    const std::size_t total = read_uint(scan_buffer_.get(), n);  // the one value per level that comes back
    p->emit_write.use();
    dispatch(n, kLocal);
    if (last) {
      if (brick_level) info.brick_count = total;
      break;
    }
    RUBBLE_ASSERT(total <= max_level_nodes_, "GpuOctreeBuilder: a level has more nodes than cells");
    info.level_begin.push_back(static_cast<std::uint32_t>(info.level_begin.back() + total));
    n = total;
    current = 1 - current;
  }
  info.node_count = info.level_begin.back();
  std::uint32_t header[2] = {0, 0};
  glGetNamedBufferSubData(header_.get(), 0, sizeof(header), header);
  info.root_subdivided = header[0] != 0;
  info.root_filled = header[1] != 0;
  info.dispatches = dispatches_;
  out.set_gpu_header(dims_, max_level_, depth_, info.root_subdivided, info.root_filled);
  return info;
}

octree::Octree GpuOctreeBuilder::download(const GpuOctree& tree, const GpuBuildInfo& info) {
  octree::Octree t;
  t.dims = info.dims;
  t.max_level = info.max_level;
  t.depth = info.depth;
  t.threshold = info.threshold;
  t.rule = octree::SubdivisionRule::Exact;
  t.root_subdivided = info.root_subdivided;
  t.root_filled = info.root_filled;
  t.node_levels = info.node_levels;
  t.ready_level = info.node_levels - 1;
  t.complete = true;
  t.level_begin = info.level_begin;
  t.nodes = tree.download_nodes(info.node_count);
  t.bricks = tree.download_bricks(info.brick_count);
  return t;
}

}  // namespace rubble::render
