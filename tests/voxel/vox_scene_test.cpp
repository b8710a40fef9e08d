// MagicaVoxel scenes placed as MagicaVoxel places them: every voxel of every instance of public
// scene files (tests/data/vox, not made here) lands in the world cell that an independent reader
// gives (written below from ogt_vox.h's formulas, sharing no code with the importer) and that
// vengi's golden volumes give; and the scene graph's hostile shapes (shared nodes, cycles,
// depth, duplicate voxels) are refused or counted as documented in docs/formats.md.

#include <gtest/gtest.h>
#include <zlib.h>

#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <cstdio>
#include <set>
#include <sstream>

#include "rubble/core/file.hpp"
#include "rubble/voxel/vox_io.hpp"
#include "test_support.hpp"
#include "vox_builder.hpp"

namespace rubble::voxel {
namespace {

using test::VoxBuilder;
using Cell = std::array<int, 3>;
using Cells = std::map<Cell, int>;  // MagicaVoxel world cell (z up) -> palette index

std::filesystem::path public_dir() { return std::filesystem::path(RUBBLE_SOURCE_DIR) / "tests" / "data" / "vox"; }

std::vector<std::uint8_t> bytes_of(const std::filesystem::path& p) {
  auto b = read_file_bytes(p, 1u << 26);
  EXPECT_TRUE(b) << b.error().message;
  return b ? b.value() : std::vector<std::uint8_t>{};
}

//-----------------------------------------------------------------------------
// The reference: a reader of its own, after ogt_vox.h (v0.997): _vox_make_transform_from_dict_strings,
// ogt_vox_transform_multiply (row vectors: p' = p M, the translation in row 3),
// generate_instances_for_node, ogt_vox_sample_instance_transform_global, and the placement
// ogt_vox documents and vengi's bakeOgtModel uses: floor(M (v + 0.5 - floor(size / 2))).
//-----------------------------------------------------------------------------

struct Mat {
  float m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
};

Mat multiply(const Mat& a, const Mat& b) {
  Mat r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      r.m[i][j] = 0;
      for (int k = 0; k < 4; ++k) r.m[i][j] += a.m[i][k] * b.m[k][j];
    }
  return r;
}

struct RefNode {
  int kind = 0;  // 1 group, 2 transform, 3 shape
  std::string name;
  bool hidden = false;
  int layer = 0;
  Mat transform;
  std::vector<int> children;
  int model = -1;
};

struct RefInstance {
  int model = 0;
  std::string name;
  bool hidden = false;
  Cells cells;
};

class Reference {
 public:
  explicit Reference(const std::vector<std::uint8_t>& b) : b_(b) {
    pos_ = 8;
    const std::size_t main_end = chunk_end();  // MAIN
    pos_ += 12;
    int sx = 0, sy = 0, sz = 0;
    while (pos_ < main_end) {
      const std::string id(reinterpret_cast<const char*>(&b_[pos_]), 4);
      const std::size_t next = chunk_end();
      pos_ += 12;
      if (id == "SIZE") {
        sx = i32(), sy = i32(), sz = i32();
      } else if (id == "XYZI") {
        Model m{{sx, sy, sz}, {}};
        const int n = i32();
        for (int i = 0; i < n; ++i, pos_ += 4) m.voxels[{b_[pos_], b_[pos_ + 1], b_[pos_ + 2]}] = b_[pos_ + 3];
        models_.push_back(std::move(m));
      } else if (id == "nTRN" || id == "nGRP" || id == "nSHP") {
        const int node_id = i32();
        RefNode n;
        auto attr = dict();
        n.name = attr["_name"];
        n.hidden = attr["_hidden"] == "1";
        if (id == "nTRN") {
          n.kind = 2;
          n.children = {i32()};
          i32();
          n.layer = i32();
          const int frames = i32();
          for (int f = 0; f < frames; ++f) {
            auto fr = dict();
            if (f == 0) n.transform = transform(fr);
          }
        } else if (id == "nGRP") {
          n.kind = 1;
          const int c = i32();
          for (int i = 0; i < c; ++i) n.children.push_back(i32());
        } else {
          n.kind = 3;
          i32();  // model count; the first is frame 0
          n.model = i32();
        }
        nodes_[node_id] = n;
      } else if (id == "LAYR") {
        const int layer = i32();
        if (dict()["_hidden"] == "1") hidden_layers_.insert(layer);
      }
      pos_ = next;
    }
    if (nodes_.empty()) {
      if (!models_.empty() && !models_[0].voxels.empty()) place(0, Mat{}, "", false);
    } else {
      walk(0, Mat{}, "", false);
    }
  }
  std::vector<RefInstance> instances;

 private:
  struct Model {
    std::array<int, 3> size;
    std::map<Cell, int> voxels;  // the last entry for a cell wins, as in ogt_vox
  };

  std::size_t chunk_end() {
    std::uint32_t content, children;
    std::memcpy(&content, &b_[pos_ + 4], 4);
    std::memcpy(&children, &b_[pos_ + 8], 4);
    return pos_ + 12 + content + children;
  }
  int i32() {
    std::int32_t v;
    std::memcpy(&v, &b_[pos_], 4);
    pos_ += 4;
    return v;
  }
  std::string string() {
    const int n = i32();
    std::string s(reinterpret_cast<const char*>(&b_[pos_]), static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }
  std::map<std::string, std::string> dict() {
    std::map<std::string, std::string> d;
    const int n = i32();
    for (int i = 0; i < n; ++i) {
      std::string k = string();
      d[k] = string();
    }
    return d;
  }
  // ogt_vox's _vox_make_transform_from_dict_strings.
  static Mat transform(std::map<std::string, std::string>& frame) {
    Mat t;
    if (frame.count("_r")) {
      const int bits = std::atoi(frame["_r"].c_str());
      const float axes[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
      const int row0 = bits & 3, row1 = (bits >> 2) & 3, row2 = 3 - row0 - row1;
      float rows[3][3];
      const int idx[3] = {row0, row1, row2};
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) rows[r][c] = axes[idx[r]][c] * ((bits >> (4 + r)) & 1 ? -1.0f : 1.0f);
      // "magicavoxel stores rows, we need columns": m[c][r] = row r's component c.
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) t.m[c][r] = rows[r][c];
    }
    if (frame.count("_t")) {
      std::istringstream in(frame["_t"]);
      in >> t.m[3][0] >> t.m[3][1] >> t.m[3][2];
    }
    return t;
  }
  // generate_instances_for_node, with the groups flattened as ogt_vox flattens them: the
  // instance's transform times each parent group's transform, innermost first.
  void walk(int id, const Mat& parents, const std::string& name, bool hidden) {
    const RefNode& n = nodes_.at(id);
    if (n.kind == 2) {
      const bool h = hidden || n.hidden || hidden_layers_.count(n.layer) > 0;
      walk(n.children[0], multiply(n.transform, parents), n.name, h);
    } else if (n.kind == 1) {
      for (int c : n.children) walk(c, parents, name, hidden || n.hidden);
    } else if (!models_[static_cast<std::size_t>(n.model)].voxels.empty()) {
      place(n.model, parents, name, hidden);
    }
  }
  void place(int model, const Mat& m, const std::string& name, bool hidden) {
    const Model& md = models_[static_cast<std::size_t>(model)];
    RefInstance inst{model, name, hidden, {}};
    for (const auto& [v, colour] : md.voxels) {
      float p[3];
      for (int c = 0; c < 3; ++c) p[c] = static_cast<float>(v[c]) + 0.5f - static_cast<float>(md.size[c] / 2);
      Cell w;
      for (int c = 0; c < 3; ++c)
        w[c] = static_cast<int>(std::floor(p[0] * m.m[0][c] + p[1] * m.m[1][c] + p[2] * m.m[2][c] + m.m[3][c]));
      inst.cells[w] = colour;
    }
    instances.push_back(std::move(inst));
  }

  const std::vector<std::uint8_t>& b_;
  std::size_t pos_ = 0;
  std::vector<Model> models_;
  std::map<int, RefNode> nodes_;
  std::set<int> hidden_layers_;
};

// The cells an instance occupies as the importer builds its volume (our axes, y up), turned
// back into MagicaVoxel's world: ours (x, y, z) is .vox (x, -1 - z, y).
Cells imported_cells(const VoxFile& file, const VoxPlacedModel& p) {
  glm::ivec3 low;
  const MaterialVolume v = file.placed_material(p, low);
  Cells out;
  const glm::ivec3 d = v.indices.dims();
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x)
        if (const int c = v.indices.get(x, y, z); c != 0) {
          const glm::ivec3 w = glm::ivec3(x, y, z) + low;
          out[{w.x, -1 - w.z, w.y}] = c;
        }
  return out;
}

const std::vector<std::string> kPublicScenes = {"test_multiple_model_scene.vox", "8ontop.vox", "vox_character.vox",
                                                "vox_glasses.vox", "test-transform.vox"};

TEST(VoxScenePublicFiles, EveryVoxelOfEveryInstanceLandsWhereOgtVoxPutsIt) {
  std::size_t instances = 0, turned = 0;
  for (const std::string& name : kPublicScenes) {
    SCOPED_TRACE(name);
    const auto bytes = bytes_of(public_dir() / name);
    auto file = parse_vox(bytes, name);
    ASSERT_TRUE(file) << file.error().message;
    const Reference ref(bytes);
    ASSERT_EQ(file->instances.size(), ref.instances.size());
    for (std::size_t i = 0; i < ref.instances.size(); ++i) {
      SCOPED_TRACE("instance " + std::to_string(i));
      const VoxPlacedModel& p = file->instances[i];
      const RefInstance& r = ref.instances[i];
      EXPECT_EQ(p.model, r.model);
      EXPECT_EQ(p.name, r.name);
      EXPECT_EQ(p.hidden, r.hidden);
      EXPECT_EQ(file->models[static_cast<std::size_t>(p.model)].voxel_count, r.cells.size());
      const Cells got = imported_cells(file.value(), p);
      ASSERT_EQ(got.size(), r.cells.size());
      EXPECT_TRUE(got == r.cells) << "the voxels do not land in ogt_vox's cells (colours included)";
      // info's cells_min/cells_max: the same cells' bounds.
      glm::ivec3 lo, hi;
      file.value().placed_cells(p, lo, hi);
      Cell rlo = r.cells.begin()->first, rhi = rlo;
      for (const auto& [c, colour] : r.cells)
        for (int k = 0; k < 3; ++k) rlo[k] = std::min(rlo[k], c[k]), rhi[k] = std::max(rhi[k], c[k]);
      EXPECT_EQ(lo, glm::ivec3(rlo[0], rlo[1], rlo[2]));
      EXPECT_EQ(hi, glm::ivec3(rhi[0], rhi[1], rhi[2]));
      ++instances;
      turned += p.rotation != VoxPlacedModel{}.rotation ? 1 : 0;
    }
  }
  EXPECT_EQ(instances, 104u + 72u + 16u + 1u + 20u);
  EXPECT_GT(turned, 100u) << "the files must exercise rotations";
}

// opengametools' wall pieces tile the floor: placed as MagicaVoxel places them they share no
// cell (Rubble's earlier placement, about the voxel's index point, overlapped 424).
TEST(VoxScenePublicFiles, TheWallPiecesOfTestMultipleModelSceneDoNotOverlap) {
  auto file = load_vox(public_dir() / "test_multiple_model_scene.vox");
  ASSERT_TRUE(file) << file.error().message;
  std::map<Cell, int> owners;
  std::size_t voxels = 0;
  for (const VoxPlacedModel& p : file->placed_models()) {
    for (const auto& [c, colour] : imported_cells(file.value(), p)) ++owners[c];
    voxels += file->models[static_cast<std::size_t>(p.model)].voxel_count;
  }
  std::size_t overlapping = 0;
  for (const auto& [c, n] : owners) overlapping += n > 1 ? 1 : 0;
  EXPECT_EQ(overlapping, 0u);
  EXPECT_EQ(owners.size(), voxels);
}

// vengi's golden volumes (src/modules/voxelformat/tests/*.h, written by vengi's
// AbstractFormatTest::dump from MagicaVoxel's placement): one `struct NAME_i` a model instance,
// `setVoxel(x, y, z, ...)` in vengi's axes, which are MagicaVoxel's (-x - 1, z, y) (vengi's
// bakeOgtModel).
std::vector<std::set<Cell>> golden_volumes(const std::filesystem::path& gz) {
  gzFile in = gzopen(gz.string().c_str(), "rb");
  EXPECT_NE(in, nullptr) << gz;
  std::string text;
  char buf[1 << 16];
  for (int n; in != nullptr && (n = gzread(in, buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  if (in != nullptr) gzclose(in);
  std::vector<std::set<Cell>> volumes;
  std::istringstream lines(text);
  // sscanf, not std::regex: GCC 12 under ASan warns (-Wmaybe-uninitialized) inside <regex>.
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("struct ", 0) == 0) volumes.emplace_back();
    const std::size_t at = line.find("setVoxel(");
    int gx = 0, gy = 0, gz_ = 0;
    if (at != std::string::npos && !volumes.empty() &&
        std::sscanf(line.c_str() + at, "setVoxel(%d, %d, %d,", &gx, &gy, &gz_) == 3)
      volumes.back().insert({-gx - 1, gz_, gy});
  }
  return volumes;
}

TEST(VoxScenePublicFiles, EveryInstanceMatchesVengisGoldenVolume) {
  for (const std::string stem : {"vox_glasses", "vox_character", "8ontop"}) {
    SCOPED_TRACE(stem);
    const auto golden = golden_volumes(public_dir() / (stem + ".h.gz"));
    auto file = load_vox(public_dir() / (stem + ".vox"));
    ASSERT_TRUE(file) << file.error().message;
    ASSERT_EQ(file->instances.size(), golden.size());
    std::size_t voxels = 0;
    for (std::size_t i = 0; i < golden.size(); ++i) {
      std::set<Cell> got;
      for (const auto& [c, colour] : imported_cells(file.value(), file->instances[i])) got.insert(c);
      EXPECT_TRUE(got == golden[i]) << "instance " << i << ": " << got.size() << " cells, vengi's " << golden[i].size();
      voxels += golden[i].size();
    }
    EXPECT_GE(voxels, 50u);
  }
}

//-----------------------------------------------------------------------------
// Built files: the scene graph's rules and limits
//-----------------------------------------------------------------------------

std::vector<std::uint8_t> trn(int id, int child, int layer, const std::string& t = "", const std::string& r = "",
                              bool hidden = false, const std::string& name = "") {
  std::vector<std::uint8_t> c = VoxBuilder::ints({id});
  VoxBuilder::append_int(c, (hidden ? 1 : 0) + (name.empty() ? 0 : 1));
  if (hidden) VoxBuilder::append_string(c, "_hidden"), VoxBuilder::append_string(c, "1");
  if (!name.empty()) VoxBuilder::append_string(c, "_name"), VoxBuilder::append_string(c, name);
  for (int v : {child, -1, layer, 1}) VoxBuilder::append_int(c, v);
  VoxBuilder::append_int(c, (t.empty() ? 0 : 1) + (r.empty() ? 0 : 1));
  if (!t.empty()) VoxBuilder::append_string(c, "_t"), VoxBuilder::append_string(c, t);
  if (!r.empty()) VoxBuilder::append_string(c, "_r"), VoxBuilder::append_string(c, r);
  return c;
}
std::vector<std::uint8_t> grp(int id, const std::vector<int>& children) {
  std::vector<std::uint8_t> c = VoxBuilder::ints({id, 0, static_cast<int>(children.size())});
  for (int k : children) VoxBuilder::append_int(c, k);
  return c;
}
std::vector<std::uint8_t> shp(int id, int model) { return VoxBuilder::ints({id, 0, 1, model, 0}); }

std::string error_of(const std::vector<std::uint8_t>& bytes, const VoxLimits& limits = {}) {
  auto r = parse_vox(bytes, "hostile.vox", limits);
  return r ? std::string("(parsed fine)") : r.error().message;
}

// A chain of `levels` groups, each holding `fan` transforms that all lead to the next group:
// a graph of 2 + 2 * levels nodes that names fan^levels instances.
std::vector<std::uint8_t> shared_node_bomb(int levels, int fan) {
  VoxBuilder b;
  b.size(4, 4, 4).xyzi({{0, 0, 0, 1}});
  int id = 0;
  b.chunk("nTRN", trn(id, id + 1, 0));
  ++id;
  for (int l = 0; l < levels; ++l) {
    const int group = id, next = id + 1;
    b.chunk("nGRP", grp(group, std::vector<int>(static_cast<std::size_t>(fan), next)));
    b.chunk("nTRN", trn(next, next + 1, 0, std::to_string(l) + " 0 0"));
    id += 2;
  }
  b.chunk("nSHP", shp(id, 0));
  return b.build(200);
}

TEST(VoxSceneLimits, ASharedNodeThatNamesTooManyInstancesIsRefusedBeforeItIsExpanded) {
  // 8^6 = 262144 instances from 14 nodes (the hostile file of issue 30 was 2.7 KB).
  const auto bomb = shared_node_bomb(6, 8);
  EXPECT_LT(bomb.size(), 3000u);
  const std::string e = error_of(bomb);
  EXPECT_NE(e.find("places more than 16384 instances (the import limit"), std::string::npos) << e;
  // Under the limit a shared node is placed once for each path, as ogt_vox would.
  auto fine = parse_vox(shared_node_bomb(2, 8), "fine.vox");
  ASSERT_TRUE(fine) << fine.error().message;
  EXPECT_EQ(fine->instances.size(), 64u);
  // The voxels the instances would place count too (each is a volume of its model's size).
  VoxLimits small;
  small.max_placed_voxels = 64 * 63;
  EXPECT_NE(error_of(shared_node_bomb(2, 8), small).find("hold more than 4032 voxels in all"), std::string::npos)
      << error_of(shared_node_bomb(2, 8), small);
}

TEST(VoxSceneLimits, CyclesDepthMissingAndRepeatedNodesAreRefused) {
  auto base = [] { return VoxBuilder().size(1, 1, 1).xyzi({{0, 0, 0, 1}}); };
  EXPECT_NE(error_of(base().chunk("nTRN", trn(0, 1, 0)).chunk("nGRP", grp(1, {0})).build(200))
                .find("scene node 0 contains itself (the scene graph has a cycle)"),
            std::string::npos);
  // A chain of 40 transform/group pairs: 80 nodes deep, over the limit of 64.
  VoxBuilder deep = base();
  for (int i = 0; i < 40; ++i) deep.chunk("nTRN", trn(2 * i, 2 * i + 1, 0)).chunk("nGRP", grp(2 * i + 1, {2 * i + 2}));
  deep.chunk("nTRN", trn(80, 81, 0)).chunk("nSHP", shp(81, 0));
  const std::string e = error_of(deep.build(200));
  EXPECT_NE(e.find("nests more than 64 nodes deep (the import limit)"), std::string::npos) << e;
  VoxLimits deeper;
  deeper.max_scene_depth = 100;
  EXPECT_EQ(error_of(deep.build(200), deeper), "(parsed fine)");
  EXPECT_NE(error_of(base().chunk("nTRN", trn(0, 7, 0)).build(200)).find("names child node 7, which the file does not hold"),
            std::string::npos);
  EXPECT_NE(error_of(base().chunk("nTRN", trn(0, 1, 0)).chunk("nSHP", shp(1, 0)).chunk("nSHP", shp(1, 0)).build(200))
                .find("two scene nodes have the id 1"),
            std::string::npos);
  EXPECT_NE(error_of(base().chunk("nTRN", trn(1, 2, 0)).chunk("nSHP", shp(2, 0)).build(200)).find("no root (node 0)"),
            std::string::npos);
  EXPECT_NE(error_of(base().chunk("nTRN", trn(0, 1, 0, "", "15")).chunk("nSHP", shp(1, 0)).build(200))
                .find("rotation _r \"15\", which names no rotation"),
            std::string::npos);
  EXPECT_NE(error_of(base().chunk("nTRN", trn(0, 1, 0, "1 2 99999999999")).chunk("nSHP", shp(1, 0)).build(200))
                .find("translation _t \"1 2 99999999999\"; expected three whole numbers within +-1048576"),
            std::string::npos);
  EXPECT_NE(error_of(base().chunk("nTRN", trn(0, 1, 0, "1 2")).chunk("nSHP", shp(1, 0)).build(200)).find("translation _t"),
            std::string::npos);
  // A hostile value is shown cut short, never echoed whole.
  const std::string long_t = error_of(base().chunk("nTRN", trn(0, 1, 0, std::string(100000, '7'))).chunk("nSHP", shp(1, 0)).build(200));
  EXPECT_NE(long_t.find("_t \"" + std::string(32, '7') + "...\""), std::string::npos) << long_t.substr(0, 200);
  EXPECT_LT(long_t.size(), 300u);
}

TEST(VoxScene, DuplicateVoxelsInAnXyziChunkAreCountedOnceTheLastColourKept) {
  auto file = parse_vox(VoxBuilder().size(2, 2, 2).xyzi({{0, 0, 0, 3}, {1, 1, 1, 4}, {0, 0, 0, 9}}).build(), "dup.vox");
  ASSERT_TRUE(file) << file.error().message;
  EXPECT_EQ(file->models[0].voxel_count, 2u);
  EXPECT_EQ(file->models[0].duplicate_voxels, 1u);
  EXPECT_EQ(file->models[0].indices.get(0, 0, 1), 9) << ".vox (0,0,0) is ours (0, 0, sy - 1) = (0, 0, 1)";
}

TEST(VoxScene, EmptyModelsAreDroppedAndAPackPlaysFrameZeroAlone) {
  // Model 0 empty, model 1 two voxels: the scene graph shows both, the instance list only one.
  auto file = parse_vox(VoxBuilder()
                            .size(8, 8, 8).xyzi({})
                            .size(2, 1, 1).xyzi({{0, 0, 0, 1}, {1, 0, 0, 1}})
                            .chunk("nTRN", trn(0, 1, 0)).chunk("nGRP", grp(1, {2, 4}))
                            .chunk("nTRN", trn(2, 3, 0, "100 100 100")).chunk("nSHP", shp(3, 0))
                            .chunk("nTRN", trn(4, 5, 0, "", "", false, "pair")).chunk("nSHP", shp(5, 1))
                            .build(200),
                        "empty.vox");
  ASSERT_TRUE(file) << file.error().message;
  ASSERT_EQ(file->instances.size(), 1u);
  EXPECT_EQ(file->instances[0].model, 1);
  EXPECT_EQ(file->instances[0].name, "pair");
  glm::ivec3 lo, hi;
  file->placed_cells(file->instances[0], lo, hi);
  EXPECT_EQ(lo, glm::ivec3(-1, 0, 0)) << "pivot floor(2/2) = 1 on x";
  EXPECT_EQ(hi, glm::ivec3(0, 0, 0));
  // deer.vox: four PACK frames, no scene graph: one instance, frame 0.
  auto deer = load_vox(test::testdata_dir() / "vox" / "deer.vox");
  ASSERT_TRUE(deer) << deer.error().message;
  ASSERT_EQ(deer->models.size(), 4u);
  ASSERT_EQ(deer->placed_models().size(), 1u);
  EXPECT_EQ(deer->placed_models()[0].model, 0);
}

TEST(VoxScene, HiddenComesFromTheNodeItsLayerOrAParentGroup) {
  std::vector<std::uint8_t> layer1 = VoxBuilder::ints({1, 1});
  VoxBuilder::append_string(layer1, "_hidden");
  VoxBuilder::append_string(layer1, "1");
  VoxBuilder::append_int(layer1, -1);
  auto file = parse_vox(VoxBuilder()
                            .size(1, 1, 1).xyzi({{0, 0, 0, 1}})
                            .chunk("nTRN", trn(0, 1, 0)).chunk("nGRP", grp(1, {2, 4, 6, 8}))
                            .chunk("nTRN", trn(2, 3, 0, "0 0 0", "", false, "shown")).chunk("nSHP", shp(3, 0))
                            .chunk("nTRN", trn(4, 5, 0, "1 0 0", "", true, "own")).chunk("nSHP", shp(5, 0))
                            .chunk("nTRN", trn(6, 7, 1, "2 0 0", "", false, "layer")).chunk("nSHP", shp(7, 0))
                            .chunk("nTRN", trn(8, 9, 0, "3 0 0", "", true, "group")).chunk("nGRP", grp(9, {10}))
                            .chunk("nTRN", trn(10, 11, 0, "", "", false, "inner")).chunk("nSHP", shp(11, 0))
                            .chunk("LAYR", VoxBuilder::ints({0, 0, -1})).chunk("LAYR", layer1)
                            .build(200),
                        "hidden.vox");
  ASSERT_TRUE(file) << file.error().message;
  ASSERT_EQ(file->instances.size(), 4u);
  const std::vector<std::pair<std::string, bool>> expect = {{"shown", false}, {"own", true}, {"layer", true}, {"inner", true}};
  for (std::size_t i = 0; i < expect.size(); ++i) {
    EXPECT_EQ(file->instances[i].name, expect[i].first);
    EXPECT_EQ(file->instances[i].hidden, expect[i].second) << expect[i].first;
  }
  EXPECT_EQ(file->placed_models().size(), 1u);
  glm::ivec3 lo, hi;
  file->placed_cells(file->instances[3], lo, hi);
  EXPECT_EQ(lo, glm::ivec3(3, 0, 0)) << "a group's transform moves its children";
}

}  // namespace
}  // namespace rubble::voxel
