#include "modes/info_command.hpp"

#include <iostream>
#include <memory>

#include "modes/commands.hpp"
#include "runtime/json_file.hpp"
#include "cli/options.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rubble/core/log.hpp"
#include "rubble/voxel/volume_stats.hpp"
#include "rubble/voxel/vox_io.hpp"

namespace rubble::modes {
namespace {

using nlohmann::json;

std::string percent(std::uint64_t part, std::uint64_t whole) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << (whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0) << " %";
  return out.str();
}

json cell_json(glm::ivec3 c) { return json::array({c.x, c.y, c.z}); }

// A .vox file as JSON and as text, its instances as the import places them.
Result<Description> describe_vox(const std::filesystem::path& path) {
  RUBBLE_TRY(const voxel::VoxFile file, voxel::load_vox(path));
  json j;
  j["file"] = path.string();
  j["format"] = "vox";
  j["version"] = file.version;
  j["has_palette"] = file.has_palette;
  j["chunks"] = file.chunk_counts;
  j["pack_models"] = file.pack_models;
  j["layers"] = file.layer_count;
  j["scene_nodes"] = file.scene.size();
  json models = json::array();
  std::ostringstream text;
  text << "file:       " << path.string() << "\n"
       << "format:     MagicaVoxel .vox, version " << file.version << "\n"
       << "chunks:    ";
  for (const auto& [id, n] : file.chunk_counts) text << " " << id << " x" << n;
  text << "\npalette:    " << (file.has_palette ? "own (RGBA chunk)" : "MagicaVoxel default (no RGBA chunk)")
       << "\nmodels:     " << file.models.size();
  if (file.pack_models > 0)
    text << " (PACK: animation frames)" << (file.scene.empty() ? ", played as frame 0 (`view --animate` plays them all)" : "");
  text << "\n";
  for (std::size_t i = 0; i < file.models.size(); ++i) {
    const voxel::VoxModel& m = file.models[i];
    const voxel::VolumeStats s = voxel::compute_stats(m.indices);
    models.push_back({{"size", {m.vox_size.x, m.vox_size.y, m.vox_size.z}},
                      {"dims", {m.indices.dims().x, m.indices.dims().y, m.indices.dims().z}},
                      {"voxels", m.voxel_count},
                      {"duplicate_voxels", m.duplicate_voxels},
                      {"nonempty", s.nonzero},
                      {"distinct_colour_indices", s.distinct_nonzero},
                      {"index_range", {s.nonzero ? s.min : 0, s.max}}});
    text << "  model " << i << ":  " << voxel::dims_string(m.vox_size) << " (.vox x,y,z) = "
         << voxel::dims_string(m.indices.dims()) << " (ours, y up), 8-bit palette indices, "
         << m.voxel_count << " voxels (" << percent(s.nonzero, s.voxels) << " of the box), "
         << s.distinct_nonzero << " palette indices in use";
    if (m.duplicate_voxels > 0) text << ", " << m.duplicate_voxels << " XYZI entries repeat a filled cell (last colour kept)";
    if (m.voxel_count == 0) text << " (empty: dropped)";
    text << "\n";
  }
  j["models"] = models;

  // Which palette entries the voxels use, most used first.
  std::array<std::uint64_t, 256> uses{};
  for (const voxel::VoxModel& m : file.models)
    for (std::uint8_t v : m.indices.data()) ++uses[v];
  std::vector<int> used;
  for (int i = 1; i < 256; ++i)
    if (uses[static_cast<std::size_t>(i)] > 0) used.push_back(i);
  std::stable_sort(used.begin(), used.end(), [&](int a, int b) { return uses[a] > uses[b]; });
  json palette_used = json::array();
  std::uint64_t total = 0;
  for (int i : used) total += uses[static_cast<std::size_t>(i)];
  text << "colours:    " << used.size() << " palette entries in use; most used:";
  for (std::size_t k = 0; k < used.size(); ++k) {
    const voxel::Rgba8 c = file.palette.colours[static_cast<std::size_t>(used[k])];
    char hex[16];
    std::snprintf(hex, sizeof hex, "#%02x%02x%02x%02x", c.r, c.g, c.b, c.a);
    palette_used.push_back({{"index", used[k]}, {"rgba", hex}, {"voxels", uses[static_cast<std::size_t>(used[k])]}});
    if (k < 6) text << " " << used[k] << "=" << hex << " (" << percent(uses[static_cast<std::size_t>(used[k])], total) << ")";
  }
  text << "\n";
  j["palette_used"] = palette_used;
  if (!file.scene.empty() || file.layer_count > 0) {
    int transforms = 0, groups = 0, shapes = 0;
    for (const auto& n : file.scene) {
      transforms += n.kind == voxel::VoxSceneNode::Kind::Transform;
      groups += n.kind == voxel::VoxSceneNode::Kind::Group;
      shapes += n.kind == voxel::VoxSceneNode::Kind::Shape;
    }
    text << "scene:      " << transforms << " transforms, " << groups << " groups, " << shapes
         << " shapes, " << file.layer_count << " layers (models kept separate)\n";
  }
  // The instances in the scene walk's order, in MagicaVoxel's own cells (z up).
  json instances = json::array();
  std::size_t hidden = 0;
  constexpr std::size_t kListed = 24;  // in the text; --json lists every one
  for (std::size_t i = 0; i < file.instances.size(); ++i) {
    const voxel::VoxPlacedModel& p = file.instances[i];
    glm::ivec3 lo, hi;
    file.placed_cells(p, lo, hi);
    const std::uint64_t voxels = file.models[static_cast<std::size_t>(p.model)].voxel_count;
    instances.push_back({{"name", p.name}, {"model", p.model}, {"hidden", p.hidden}, {"voxels", voxels},
                         {"cells_min", cell_json(lo)}, {"cells_max", cell_json(hi)}});
    hidden += p.hidden ? 1 : 0;
    if (i < kListed)
      text << "  instance " << i << ": model " << p.model << (p.name.empty() ? "" : " \"" + p.name + "\"")
           << (p.hidden ? " (hidden)" : "") << ", " << voxels << " voxels in cells (" << lo.x << "," << lo.y << ","
           << lo.z << ")..(" << hi.x << "," << hi.y << "," << hi.z << ")\n";
  }
  if (file.instances.size() > kListed) text << "  ... " << file.instances.size() - kListed << " more (--json lists all)\n";
  text << "instances:  " << file.instances.size() << " (" << hidden
       << " hidden), cells in MagicaVoxel's axes (z up), before Rubble's axis change and centring\n";
  j["instances"] = instances;
  return Description{std::move(j), text.str()};
}

Result<Description> describe_raw(const std::filesystem::path& path, const scenes::RawOverrides& raw) {
  RUBBLE_TRY(const voxel::RawFormat format, scenes::raw_format_for(path, raw));
  RUBBLE_TRY(const voxel::ScalarVolume volume, voxel::load_raw(path, format));
  const voxel::VolumeStats s = voxel::compute_stats(volume);
  const glm::ivec3 d = voxel::dims_of(volume);
  // As load_raw read it (it refused a format wrong about the compression), not by the name.
  const bool gz = format.compression != voxel::Compression::None && voxel::has_gzip_magic(path);
  json j{{"file", path.string()},
           {"format", "raw"},
           {"bits", format.bits},
           {"endian", format.endian == voxel::Endian::Little ? "little" : "big"},
           {"gzip", gz},
           {"dims", {d.x, d.y, d.z}},
           {"spacing", {format.spacing.x, format.spacing.y, format.spacing.z}},
           {"voxels", s.voxels},
           {"nonzero", s.nonzero},
           {"value_range", {s.min, s.max}},
           {"distinct_nonzero_values", s.distinct_nonzero}};
  std::ostringstream text;
  text << "file:       " << path.string() << "\n"
       << "format:     raw, " << format.bits << "-bit unsigned"
       << (format.bits == 16 ? (format.endian == voxel::Endian::Little ? ", little endian" : ", big endian") : "")
       << (gz ? ", gzip-compressed" : "") << "\n"
       << "dimensions: " << voxel::dims_string(d) << ", spacing " << format.spacing.x << " x "
       << format.spacing.y << " x " << format.spacing.z << "\n"
       << "voxels:     " << s.voxels << ", non-zero " << s.nonzero << " (" << percent(s.nonzero, s.voxels) << ")\n"
       << "values:     " << s.min << ".." << s.max << ", " << s.distinct_nonzero << " distinct non-zero\n";
  return Description{std::move(j), text.str()};
}

}  // namespace

Result<Description> describe_volume_file(const std::filesystem::path& path, const scenes::RawOverrides& raw) {
  if (scenes::is_vox_path(path)) return describe_vox(path);
  return describe_raw(path, raw);
}

int run_info(const std::vector<std::string>& files, const scenes::RawOverrides& raw, bool json_out) {
  int failures = 0;
  json all = json::array();  // --json on several files: one array, in the order given
  for (const std::string& f : files) {
    auto d = describe_volume_file(f, raw);
    if (!d) {
      log_error("rubble info: ", d.error().message);
      ++failures;
      continue;
    }
    if (!json_out)
      std::cout << d.value().text << (files.size() > 1 ? "\n" : "");
    else if (files.size() == 1)
      std::cout << runtime::json_text(d.value().data);
    else
      all.push_back(std::move(d).value().data);
  }
  if (json_out && files.size() > 1) std::cout << runtime::json_text(all);
  return failures == 0 ? 0 : 1;
}

void register_info_command(CLI::App& app) {
  struct Options {
    std::vector<std::string> files;
    cli::RawOptions raw;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* info = app.add_subcommand("info", "Print what a volume file (.vox, .raw, .raw.gz) holds");
  info->add_option("files", opt->files, "Volume files")->required()->check(CLI::ExistingFile);
  cli::add_raw_options(info, opt->raw);
  info->add_flag("--json", opt->json, "Print JSON instead of text");
  info->callback([opt, info] {
    if (auto ok = cli::check_options_apply(*info, opt->files); !ok) {
      log_error("rubble info: ", ok.error().message);
      cli::exit_code() = 1;
      return;
    }
    cli::exit_code() = run_info(opt->files, opt->raw.overrides(), opt->json);
  });
}

}  // namespace rubble::modes
