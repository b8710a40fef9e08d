// Scene files and replay files: JSON read into a Scene, every value checked where it is read
// so that a message can name its JSON path.
//
// [SECTION] Object sources (vox, raw, generators)
// [SECTION] Scenes
// [SECTION] Replays

#include "scenes/scene_file.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>
#include <nlohmann/json.hpp>

#include "rubble/core/file.hpp"
#include "rubble/voxel/json_parse.hpp"
#include "rubble/voxel/procedural.hpp"
#include "rubble/voxel/raw_io.hpp"
#include "rubble/voxel/transfer_function.hpp"
#include "rubble/voxel/vox_io.hpp"
#include "scenes/scene_generators.hpp"

namespace rubble::scenes {
namespace {

using nlohmann::json;

// Checked values are read with JsonReader (rubble/voxel/json_parse.hpp).
using Reader = voxel::JsonReader;
using voxel::parse_json_text;
using voxel::json_read::join;
using voxel::json_read::shown;

// A file named by the scene at `path`.`key`: absolute, else next to the scene file, else in
// the data dir.
Result<std::filesystem::path> named_file(const Reader& r, const json& obj, const std::string& path,
                                         std::string_view key, const ScenePaths& paths) {
  RUBBLE_TRY(const std::string name, r.string(obj, path, key));
  if (name.empty()) return r.fail(Reader::child(path, key), "expected a file name, got an empty string");
  const std::filesystem::path f(name);
  if (f.is_absolute()) {
    if (!std::filesystem::is_regular_file(f)) return r.fail(Reader::child(path, key), "'", name, "' not found");
    return f;
  }
  for (const std::filesystem::path& dir : {paths.scene_dir, paths.data_dir})
    if (!dir.empty() && std::filesystem::is_regular_file(dir / f)) return dir / f;
  // The one error where the test data's folder matters, so the hint to move it is here.
  const bool no_data = !paths.data_dir.empty() && !std::filesystem::is_directory(paths.data_dir);
  return r.fail(Reader::child(path, key), "'", name, "' not found (looked in ", paths.scene_dir.string(), " and ",
                paths.data_dir.string(), no_data ? ", which does not exist" : "",
                "; the test data's folder is set with --data or $RUBBLE_DATA)");
}

//-----------------------------------------------------------------------------
// [SECTION] Object sources (vox, raw, generators)
//-----------------------------------------------------------------------------

// A scalar volume as a solid object: solid where the value is at least `iso`, coloured by the
// transfer function (its colour, opaque, at each value).
voxel::MaterialVolume solid_from_scalar(const voxel::ScalarVolume& scalar, double iso, const voxel::TransferFunction& tf,
                                        const std::string& name) {
  voxel::MaterialVolume m;
  m.name = name;
  m.indices = voxel::Volume8::create(voxel::dims_of(scalar)).value();
  m.palette.size = 256;
  const auto colours = tf.to_rgba8();
  // Palette index 0 is empty: the 256 transfer-function entries share indices 1..255.
  const auto index_for = [](int tf_index) { return static_cast<std::uint8_t>(1 + tf_index * 254 / 255); };
  for (int i = 0; i < 256; ++i) {
    voxel::Rgba8 c = colours[static_cast<std::size_t>(i)];
    c.a = 255;
    m.palette.colours[index_for(i)] = c;
  }
  auto out = m.indices.mutable_data();
  std::visit(
      [&](const auto& vol) {
        using T = typename std::decay_t<decltype(vol)>::value_type;
        const auto in = vol.data();
        for (std::size_t i = 0; i < in.size(); ++i) {
          if (static_cast<double>(in[i]) < iso) continue;
          const int tf_index = sizeof(T) == 1 ? static_cast<int>(in[i]) : static_cast<int>(tf.index_of(static_cast<std::uint16_t>(in[i])));
          out[i] = index_for(tf_index);
        }
      },
      scalar);
  return m;
}

// A file's own error, with the JSON path that named the file.
Error at_path(const Reader& r, const std::string& path, const Error& e) { return r.fail(path, e.message); }

Result<voxel::TransferFunction> source_tf(const Reader& r, const json& src, const std::string& path, const ScenePaths& paths,
                                          voxel::IntensityWindow window) {
  if (!r.find(src, "tf")) {
    auto ramp = voxel::TransferFunction::ramp();
    return voxel::TransferFunction::from_points(ramp.points(), window);
  }
  RUBBLE_TRY(const auto file, named_file(r, src, path, "tf", paths));
  auto tf = voxel::load_transfer_function(file);
  if (!tf) return at_path(r, Reader::child(path, "tf"), tf.error());
  return voxel::TransferFunction::from_points(tf->points(), window);
}

// A generated object of `dims` must fit what is left of the scene's voxel budget.
Result<void> within_budget(const Reader& r, const std::string& path, glm::ivec3 dims, const SceneLimits& limits) {
  const std::uint64_t voxels = static_cast<std::uint64_t>(dims.x) * dims.y * dims.z;
  if (voxels > limits.max_voxels)
    return r.fail(path, "a volume of ", voxels, " voxels is over what is left of the scene's limit (", limits.max_voxels, ")");
  return success();
}

Result<voxel::MaterialVolume> load_source(const Reader& r, const json& src, const std::string& path,
                                          const ScenePaths& paths, const std::string& name, const SceneLimits& limits) {
  if (!src.is_object()) return r.fail(path, "expected an object with one of vox, vox_scene, raw or generator, got ", shown(src));
  const int kinds = (r.find(src, "vox") ? 1 : 0) + (r.find(src, "raw") ? 1 : 0) + (r.find(src, "generator") ? 1 : 0);
  if (kinds != 1) return r.fail(path, "expected exactly one of vox, raw or generator, got ", shown(src));

  if (r.find(src, "vox")) {
    RUBBLE_TRY_VOID(r.only_keys(src, path, {"vox", "model"}));
    RUBBLE_TRY(const auto file, named_file(r, src, path, "vox", paths));
    auto loaded = voxel::load_vox(file);
    if (!loaded) return at_path(r, Reader::child(path, "vox"), loaded.error());
    const voxel::VoxFile& vox = loaded.value();
    RUBBLE_TRY(const int model, r.integer(src, path, "model", 0, 1 << 20, 0));
    if (static_cast<std::size_t>(model) >= vox.models.size())
      return r.fail(Reader::child(path, "model"), "model ", model, " does not exist (", file.string(), " holds ",
                    vox.models.size(), ")");
    voxel::MaterialVolume m = vox.material(static_cast<std::size_t>(model), name);
    m.name = name;
    return m;
  }

  if (r.find(src, "raw")) {
    RUBBLE_TRY_VOID(r.only_keys(src, path, {"raw", "dims", "bits", "endian", "iso", "tf"}));
    RUBBLE_TRY(const auto file, named_file(r, src, path, "raw", paths));
    voxel::RawFormat format;
    RUBBLE_TRY(format.dims, r.dims(src, path, "dims", 4096));
    RUBBLE_TRY(format.bits, r.integer(src, path, "bits", 8, 16));
    if (format.bits != 8 && format.bits != 16) return r.fail(Reader::child(path, "bits"), "expected 8 or 16, got ", format.bits);
    RUBBLE_TRY(const std::string endian, r.string(src, path, "endian", std::string("little")));
    if (endian != "little" && endian != "big")
      return r.fail(Reader::child(path, "endian"), "expected \"little\" or \"big\", got \"", endian, "\"");
    format.endian = endian == "big" ? voxel::Endian::Big : voxel::Endian::Little;
    const double range = format.bits == 8 ? 255.0 : 65535.0;
    RUBBLE_TRY(const double iso, r.number(src, path, "iso", 0.0, range));
    RUBBLE_TRY_VOID(within_budget(r, Reader::child(path, "dims"), format.dims, limits));
    auto scalar_loaded = voxel::load_raw(file, format);
    if (!scalar_loaded) return at_path(r, Reader::child(path, "raw"), scalar_loaded.error());
    const voxel::ScalarVolume& scalar = scalar_loaded.value();
    RUBBLE_TRY(const auto tf, source_tf(r, src, path, paths, {0.0f, static_cast<float>(range)}));
    return solid_from_scalar(scalar, iso, tf, name);
  }

  RUBBLE_TRY(const std::string generator, r.string(src, path, "generator"));
  const std::string gpath = Reader::child(path, "generator");
  if (generator == "brick_wall") {
    RUBBLE_TRY_VOID(r.only_keys(src, path, {"generator", "dims"}));
    RUBBLE_TRY(const glm::ivec3 dims, r.dims(src, path, "dims", limits.max_generated_axis));
    RUBBLE_TRY_VOID(within_budget(r, Reader::child(path, "dims"), dims, limits));
    return brick_wall(dims, name);
  }
  if (generator == "box") {
    RUBBLE_TRY_VOID(r.only_keys(src, path, {"generator", "dims"}));
    RUBBLE_TRY(const glm::ivec3 dims, r.dims(src, path, "dims", limits.max_generated_axis));
    RUBBLE_TRY_VOID(within_budget(r, Reader::child(path, "dims"), dims, limits));
    return solid_box(dims, name);
  }
  if (generator == "crate") {
    RUBBLE_TRY_VOID(r.only_keys(src, path, {"generator", "size"}));
    RUBBLE_TRY(const int size, r.integer(src, path, "size", 2, limits.max_generated_axis));
    RUBBLE_TRY_VOID(within_budget(r, Reader::child(path, "size"), glm::ivec3(size), limits));
    return crate(size, name);
  }
  if (generator == "barrel") {
    RUBBLE_TRY_VOID(r.only_keys(src, path, {"generator", "size", "height", "hollow"}));
    RUBBLE_TRY(const int size, r.integer(src, path, "size", 4, limits.max_generated_axis));
    RUBBLE_TRY(const int height, r.integer(src, path, "height", 4, limits.max_generated_axis, size + size / 2));
    RUBBLE_TRY_VOID(within_budget(r, Reader::child(path, "size"), glm::ivec3(size, height, size), limits));
    RUBBLE_TRY(const bool hollow, r.boolean(src, path, "hollow", false));
    return barrel(size, height, hollow, name);
  }
  if (generator == "building") {
    RUBBLE_TRY_VOID(r.only_keys(src, path, {"generator", "dims", "wall", "storey"}));
    RUBBLE_TRY(const glm::ivec3 dims, r.dims(src, path, "dims", limits.max_generated_axis));
    if (glm::any(glm::lessThan(dims, glm::ivec3(8)))) return r.fail(Reader::child(path, "dims"), "each side at least 8 voxels");
    RUBBLE_TRY(const int wall, r.integer(src, path, "wall", 1, 64, 3));
    RUBBLE_TRY(const int storey, r.integer(src, path, "storey", 4, 1024, 24));
    RUBBLE_TRY_VOID(within_budget(r, Reader::child(path, "dims"), dims, limits));
    return building(dims, wall, storey, name);
  }
  // The 2011 study's data sets, as procedural analogues: scalar volumes made solid at `iso`.
  const std::vector<std::string_view> study = {"nucleon", "fuel", "bonsai"};
  if (std::find(study.begin(), study.end(), generator) != study.end()) {
    RUBBLE_TRY_VOID(r.only_keys(src, path, {"generator", "size", "iso", "tf"}));
    RUBBLE_TRY(const int size, r.integer(src, path, "size", 4, limits.max_generated_axis, generator == "bonsai" ? 128 : 64));
    RUBBLE_TRY_VOID(within_budget(r, Reader::child(path, "size"), glm::ivec3(size), limits));
    RUBBLE_TRY(const double iso, r.number(src, path, "iso", 0.0, 255.0, 64.0));
    RUBBLE_TRY(const auto tf, source_tf(r, src, path, paths, {0.0f, 255.0f}));
    const voxel::ScalarVolume scalar = generator == "nucleon" ? voxel::make_nucleon(size)
                                       : generator == "fuel"  ? voxel::make_fuel(size)
                                                              : voxel::make_bonsai(size);
    return solid_from_scalar(scalar, iso, tf, name);
  }
  return r.fail(gpath, "unknown generator \"", generator,
                "\" (known: brick_wall, box, crate, barrel, building, nucleon, fuel, bonsai)");
}

//-----------------------------------------------------------------------------
// [SECTION] Scenes
//-----------------------------------------------------------------------------

// Whether the objects of a MagicaVoxel scene graph fit a scene, counted before any is made: at
// most `max_objects` instances, of at most `max_voxels` voxel cells in all (each instance gets
// its model's whole box).
Result<void> check_vox_scene_fits(const voxel::VoxFile& vox, std::size_t max_objects, std::uint64_t max_voxels) {
  const std::vector<voxel::VoxPlacedModel> placed = vox.placed_models();
  if (placed.size() > max_objects)
    return make_error("the scene graph shows ", placed.size(), " instances, more than the ", max_objects,
                      " objects a scene may hold");
  std::uint64_t cells = 0;
  for (const voxel::VoxPlacedModel& p : placed) {
    const glm::ivec3 d = vox.models[static_cast<std::size_t>(p.model)].vox_size;
    cells += static_cast<std::uint64_t>(d.x) * static_cast<std::uint64_t>(d.y) * static_cast<std::uint64_t>(d.z);
    if (cells > max_voxels)
      return make_error("its instances hold more than ", max_voxels, " voxel cells, the limit of a scene");
  }
  return success();
}

// One object per model of a MagicaVoxel scene graph, placed as the file places them, the low
// corner of them all at `at`. kind "auto": walls for the models that reach the lowest level
// (they stand on the ground), props for the rest.
std::vector<SceneObject> vox_scene_objects(const voxel::VoxFile& vox, const std::string& name, const std::string& kind,
                                           const SceneObject& like) {
  struct Placed {
    voxel::MaterialVolume volume;
    glm::ivec3 low;
  };
  std::vector<Placed> placed;
  glm::ivec3 lo(std::numeric_limits<int>::max());
  int i = 0;
  for (const voxel::VoxPlacedModel& p : vox.placed_models()) {
    Placed m;
    m.volume = vox.placed_material(p, m.low);
    m.volume.name = name + "/" + (p.name.empty() ? "model " + std::to_string(p.model) : p.name) + " " + std::to_string(i++);
    lo = glm::min(lo, m.low);
    placed.push_back(std::move(m));
  }
  std::vector<SceneObject> out;
  for (Placed& m : placed) {
    SceneObject o = like;
    if (kind == "auto") o.kind = m.low.y == lo.y ? ObjectKind::Wall : ObjectKind::Prop;
    o.position = like.position + glm::dvec3(m.low - lo) * static_cast<double>(like.voxel_size);
    o.volume = std::move(m.volume);
    out.push_back(std::move(o));
  }
  return out;
}

// A wall's `anchored`: true (its bottom layer holds it up, the default) or the voxel box
// {"min": [x, y, z], "max": [x, y, z]} (half-open) that does.
Result<voxel::DirtyBox> parse_anchor(const Reader& r, const json& v, const std::string& path) {
  constexpr const char* kExpected = "expected true (the bottom layer holds the wall up) or {\"min\": [x, y, z], "
                                    "\"max\": [x, y, z]} (the voxels that do)";
  if (v.is_boolean()) {
    if (v.get<bool>()) return voxel::DirtyBox{};
    return r.fail(path, "a wall that nothing holds up would fall whole: use kind \"prop\" for that");
  }
  if (!v.is_object()) return r.fail(path, kExpected, ", got ", shown(v));
  RUBBLE_TRY_VOID(r.only_keys(v, path, {"min", "max"}));
  RUBBLE_TRY(const glm::dvec3 lo, r.vec3(v, path, "min", 1e6));
  RUBBLE_TRY(const glm::dvec3 hi, r.vec3(v, path, "max", 1e6));
  const voxel::DirtyBox box{glm::ivec3(lo), glm::ivec3(hi)};
  if (glm::dvec3(box.min) != lo || glm::dvec3(box.max) != hi)
    return r.fail(path, "min and max are voxel coordinates: whole numbers");
  if (box.empty()) return r.fail(path, "the anchor box is empty (max must exceed min on every axis)");
  return box;
}

Result<std::vector<SceneObject>> parse_object(const Reader& r, const json& o, const std::string& path,
                                              const ScenePaths& paths, const SceneLimits& limits) {
  RUBBLE_TRY_VOID(r.only_keys(o, path, {"name", "kind", "source", "voxel_size_m", "position_m", "yaw_deg",
                                        "density_kg_m3", "velocity_mps", "anchored"}));
  SceneObject obj;
  RUBBLE_TRY(const std::string name, r.string(o, path, "name"));
  RUBBLE_TRY(const std::string kind, r.string(o, path, "kind"));
  RUBBLE_TRY(const json* source, r.required(o, path, "source"));
  const bool vox_scene = source->is_object() && r.find(*source, "vox_scene");
  if (kind == "prop") {
    obj.kind = ObjectKind::Prop;
  } else if (kind == "wall") {
    obj.kind = ObjectKind::Wall;
  } else if (kind == "static") {
    obj.kind = ObjectKind::Static;
  } else if (!(vox_scene && kind == "auto")) {
    return r.fail(Reader::child(path, "kind"),
                  "expected \"prop\" (moves), \"wall\" (breaks, never moves) or \"static\" (never moves or breaks)",
                  vox_scene ? " or \"auto\" (walls for what stands on the ground)" : "", ", got \"", kind, "\"");
  }
  if (const json* anchored = r.find(o, "anchored")) {
    if (kind != "wall")
      return r.fail(Reader::child(path, "anchored"), "only walls are anchored (this object is a ", kind, ")");
    RUBBLE_TRY(obj.anchor, parse_anchor(r, *anchored, Reader::child(path, "anchored")));
  }
  RUBBLE_TRY(const double voxel_size, r.number(o, path, "voxel_size_m", 1e-3, 10.0));
  obj.voxel_size = static_cast<float>(voxel_size);
  RUBBLE_TRY(obj.position, r.vec3(o, path, "position_m", 1e5));
  RUBBLE_TRY(obj.yaw_degrees, r.number(o, path, "yaw_deg", -3600.0, 3600.0, 0.0));
  RUBBLE_TRY(const double density, r.number(o, path, "density_kg_m3", 1.0, 1e5, 1000.0));
  obj.density = static_cast<float>(density);
  if (r.find(o, "velocity_mps")) {
    if (kind != "prop" && kind != "auto")
      return r.fail(Reader::child(path, "velocity_mps"), "only props move (this object is a ", kind, ")");
    RUBBLE_TRY(const glm::dvec3 v, r.vec3(o, path, "velocity_mps", 1000.0));
    obj.velocity = glm::vec3(v);
  }
  const std::string spath = Reader::child(path, "source");
  if (vox_scene) {
    RUBBLE_TRY_VOID(r.only_keys(*source, spath, {"vox_scene"}));
    RUBBLE_TRY(const auto file, named_file(r, *source, spath, "vox_scene", paths));
    auto vox = voxel::load_vox(file);
    if (!vox) return at_path(r, Reader::child(spath, "vox_scene"), vox.error());
    if (auto fits = check_vox_scene_fits(vox.value(), static_cast<std::size_t>(limits.max_objects), limits.max_voxels); !fits)
      return r.fail(Reader::child(spath, "vox_scene"), fits.error().message);
    std::vector<SceneObject> objects = vox_scene_objects(vox.value(), name, kind, obj);
    if (objects.empty()) return r.fail(Reader::child(spath, "vox_scene"), "the scene graph shows no model (every instance hidden or of an empty model)");
    return objects;
  }
  RUBBLE_TRY(obj.volume, load_source(r, *source, spath, paths, name, limits));
  const glm::ivec3 dims = obj.volume.indices.dims();
  if (!obj.anchor.empty() && obj.anchor.clamped(dims).empty())
    return r.fail(Reader::child(path, "anchored"), "the anchor box lies outside the object's ", dims.x, "x", dims.y,
                  "x", dims.z, " voxels");
  std::vector<SceneObject> one;
  one.push_back(std::move(obj));
  return one;
}

Result<SceneCamera> parse_camera(const Reader& r, const json& c, const std::string& path) {
  RUBBLE_TRY_VOID(r.only_keys(c, path, {"target", "azimuth_deg", "elevation_deg", "distance_m", "radius_m"}));
  SceneCamera cam;
  RUBBLE_TRY(const glm::dvec3 target, r.vec3(c, path, "target", 1e5));
  cam.target = glm::vec3(target);
  RUBBLE_TRY(const double az, r.number(c, path, "azimuth_deg", -3600.0, 3600.0));
  RUBBLE_TRY(const double el, r.number(c, path, "elevation_deg", -89.0, 89.0));
  RUBBLE_TRY(const double radius, r.number(c, path, "radius_m", 0.01, 1e4, 3.0));
  RUBBLE_TRY(const double distance, r.number(c, path, "distance_m", 0.01, 1e5));
  cam.azimuth_degrees = static_cast<float>(az);
  cam.elevation_degrees = static_cast<float>(el);
  cam.radius = static_cast<float>(radius);
  cam.distance = static_cast<float>(distance / radius);  // SceneCamera keeps it in radii
  return cam;
}

Result<SceneSettings> parse_settings(const Reader& r, const json& s, const std::string& path) {
  RUBBLE_TRY_VOID(r.only_keys(s, path, {"octree", "physics"}));
  SceneSettings out;
  if (const json* o = r.find(s, "octree")) {
    const std::string p = Reader::child(path, "octree");
    RUBBLE_TRY_VOID(r.only_keys(*o, p, {"threshold", "max_depth", "build", "workers"}));
    RUBBLE_TRY(const double threshold, r.number(*o, p, "threshold", 0.0, 1.0, 0.0));
    out.octree_threshold = static_cast<float>(threshold);
    RUBBLE_TRY(out.octree_max_depth, r.integer(*o, p, "max_depth", -1, 16, -1));
    RUBBLE_TRY(const std::string build, r.string(*o, p, "build", std::string("pool")));
    if (build == "main_thread" || build == "octants")
      return r.fail(Reader::child(p, "build"), "\"", build, "\" is measured by bench octree but not run by the game loop yet; "
                    "use \"pool\" or \"dedicated_thread\"");
    if (build != "pool" && build != "dedicated_thread")
      return r.fail(Reader::child(p, "build"), "expected \"pool\" or \"dedicated_thread\", got \"", build, "\"");
    out.octree_dedicated_thread = build == "dedicated_thread";
    RUBBLE_TRY(out.octree_workers, r.integer(*o, p, "workers", 0, 256, 0));
  }
  if (const json* ph = r.find(s, "physics")) {
    const std::string p = Reader::child(path, "physics");
    RUBBLE_TRY_VOID(r.only_keys(*ph, p, {"rate_hz", "solver_iterations"}));
    RUBBLE_TRY(const int rate, r.integer(*ph, p, "rate_hz", 60, 960, 240));
    if (rate % 60 != 0) return r.fail(Reader::child(p, "rate_hz"), "expected a multiple of the 60 Hz game step, got ", rate);
    out.physics_substeps = rate / 60;
    RUBBLE_TRY(out.solver_iterations, r.integer(*ph, p, "solver_iterations", 1, 100, 10));
  }
  return out;
}

}  // namespace

Result<Scene> parse_scene(std::string_view text, std::string_view source, const ScenePaths& paths,
                          const SceneLimits& limits) {
  RUBBLE_TRY(const json doc, parse_json_text(text, source));
  const Reader r(source);
  RUBBLE_TRY_VOID(r.only_keys(doc, "", {"name", "description", "duration_s", "camera", "replay", "ground",
                                        "projectile", "settings", "objects"}));
  Scene s;
  RUBBLE_TRY(s.name, r.string(doc, "", "name"));
  RUBBLE_TRY(s.description, r.string(doc, "", "description", std::string()));
  RUBBLE_TRY(s.duration_s, r.number(doc, "", "duration_s", 1.0 / 60.0, 3600.0, s.duration_s));
  RUBBLE_TRY(s.ground, r.boolean(doc, "", "ground", true));
  RUBBLE_TRY(const json* camera, r.required(doc, "", "camera"));
  RUBBLE_TRY(s.camera, parse_camera(r, *camera, "camera"));
  if (const json* p = r.find(doc, "projectile")) {
    RUBBLE_TRY_VOID(r.only_keys(*p, "projectile", {"radius_m", "mass_kg", "crater_radius_m", "penetration_m"}));
    RUBBLE_TRY(const double radius, r.number(*p, "projectile", "radius_m", 1e-3, 1.0, s.projectile_radius));
    RUBBLE_TRY(const double mass, r.number(*p, "projectile", "mass_kg", 1e-4, 100.0, s.projectile_mass));
    RUBBLE_TRY(const double crater, r.number(*p, "projectile", "crater_radius_m", 0.0, 10.0, s.damage_radius));
    RUBBLE_TRY(const double penetration, r.number(*p, "projectile", "penetration_m", 0.0, 10.0, s.penetration));
    s.projectile_radius = static_cast<float>(radius);
    s.projectile_mass = static_cast<float>(mass);
    s.damage_radius = static_cast<float>(crater);
    s.penetration = static_cast<float>(penetration);
  }
  if (const json* settings = r.find(doc, "settings")) {
    RUBBLE_TRY(s.settings, parse_settings(r, *settings, "settings"));
  }
  RUBBLE_TRY(const json* objects, r.required(doc, "", "objects"));
  if (!objects->is_array()) return r.fail("objects", "expected an array of objects, got ", shown(*objects));
  if (objects->size() > static_cast<std::size_t>(limits.max_objects))
    return r.fail("objects", "at most ", limits.max_objects, " objects, got ", objects->size());
  std::set<std::string> names;
  std::uint64_t voxels = 0;
  for (std::size_t i = 0; i < objects->size(); ++i) {
    const std::string path = "objects[" + std::to_string(i) + "]";
    SceneLimits left = limits;
    left.max_voxels = limits.max_voxels - voxels;
    RUBBLE_TRY(std::vector<SceneObject> made, parse_object(r, (*objects)[i], path, paths, left));
    for (SceneObject& o : made) {
      if (!names.insert(o.volume.name).second) return r.fail(path + ".name", "\"", o.volume.name, "\" names two objects");
      voxels += o.volume.indices.voxel_count();
      if (voxels > limits.max_voxels)
        return r.fail(path, "the scene's objects hold ", voxels, " voxels, over the limit of ", limits.max_voxels);
      s.objects.push_back(std::move(o));
    }
    if (s.objects.size() > static_cast<std::size_t>(limits.max_objects))
      return r.fail(path, "at most ", limits.max_objects, " objects, got ", s.objects.size());
  }
  if (r.find(doc, "replay")) {
    RUBBLE_TRY(const auto replay, named_file(r, doc, "", "replay", paths));
    RUBBLE_TRY_VOID(load_replay(replay, s));
  }
  return s;
}

Result<Scene> load_vox_scene(const std::filesystem::path& path, float voxel_size) {
  RUBBLE_TRY(const voxel::VoxFile vox, voxel::load_vox(path));
  Scene s;
  s.name = path.stem().string();
  s.description = "every model of " + path.filename().string() + " as the file places it";
  SceneObject like;
  like.voxel_size = voxel_size;
  const SceneLimits limits;
  if (auto fits = check_vox_scene_fits(vox, static_cast<std::size_t>(limits.max_objects), limits.max_voxels); !fits)
    return make_error(path.string(), ": ", fits.error().message);
  s.objects = vox_scene_objects(vox, s.name, "auto", like);
  if (s.objects.empty()) return make_error(path.string(), ": the scene graph shows no model (every instance hidden or of an empty model)");
  // On the ground, centred on the origin in x and z, the camera on the middle of it all.
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
  for (const SceneObject& o : s.objects) {
    lo = glm::min(lo, o.position);
    hi = glm::max(hi, o.position + glm::dvec3(o.volume.indices.dims()) * static_cast<double>(voxel_size));
  }
  const glm::dvec3 shift(-0.5 * (lo.x + hi.x), -lo.y, -0.5 * (lo.z + hi.z));
  for (SceneObject& o : s.objects) o.position += shift;
  const glm::dvec3 size = hi - lo;
  s.camera.target = glm::vec3(0.0f, static_cast<float>(0.4 * size.y), 0.0f);
  s.camera.radius = std::max(0.5f, static_cast<float>(0.5 * glm::length(size)));
  s.camera.distance = 2.2f;
  return s;
}

Result<Scene> load_scene_file(const std::filesystem::path& path, const std::filesystem::path& data_dir) {
  RUBBLE_TRY(const auto bytes, read_file_bytes(path, 16u << 20));
  const std::string text(bytes.begin(), bytes.end());
  return parse_scene(text, path.string(), {path.parent_path(), data_dir});
}

//-----------------------------------------------------------------------------
// [SECTION] Replays
//-----------------------------------------------------------------------------

// A 64-bit hash written as 16 hex digits (a checkpoint's).
static Result<std::uint64_t> parse_hash(const Reader& r, const json& obj, const std::string& path, std::string_view key) {
  RUBBLE_TRY(const std::string hex, r.string(obj, path, key));
  const std::string p = Reader::child(path, key);
  if (hex.empty() || hex.size() > 16 || hex.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
    return r.fail(p, "expected a hash of 1 to 16 hex digits, got \"", hex, "\"");
  return std::stoull(hex, nullptr, 16);
}

Result<void> parse_replay(std::string_view text, std::string_view source, Scene& scene) {
  Scene events;  // only its event lists; moved into `scene` once the whole file is good
  double tick_hz = 0.0;
  std::int64_t last_tick = -1, last_tick_played = 0;
  std::vector<std::size_t> clip_lines;  // the line of each clip, for the checks once all are read
  std::size_t line_no = 0, begin = 0;
  bool header = false;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    const std::string where = std::string(source) + ":" + std::to_string(line_no);
    RUBBLE_TRY(const json j, parse_json_text(line, where));
    const Reader r(where);
    if (!header) {
      if (!j.is_object() || !j.contains("rubble_replay"))
        return r.fail("(header)", "the first line must be the header {\"rubble_replay\": 1, \"tick_hz\": 60, ...}, got ",
                      shown(j));
      RUBBLE_TRY_VOID(r.only_keys(j, "", {"rubble_replay", "scene", "seed", "tick_hz", "ticks", "build", "scene_hash",
                                          "strategy", "octree_budget"}));
      RUBBLE_TRY(const int version, r.integer(j, "", "rubble_replay", 1, 1 << 20));
      if (version != 1) return r.fail("rubble_replay", "version ", version, " is not supported (this build reads 1)");
      RUBBLE_TRY(tick_hz, r.number(j, "", "tick_hz", 1.0, 10000.0));
      ReplayHeader& h = events.replay;
      h.tick_hz = tick_hz;
      RUBBLE_TRY(h.scene, r.string(j, "", "scene", std::string()));
      RUBBLE_TRY(h.seed, r.unsigned64(j, "", "seed", 0));
      RUBBLE_TRY(h.ticks, r.integer64(j, "", "ticks", 0, kMaxReplayTicks, 0));
      RUBBLE_TRY(h.build, r.string(j, "", "build", std::string()));
      RUBBLE_TRY(h.scene_hash, r.string(j, "", "scene_hash", std::string()));
      RUBBLE_TRY(h.strategy, r.string(j, "", "strategy", std::string()));
      const std::vector<std::string_view> strategies(kRebuildStrategyNames.begin(), kRebuildStrategyNames.end());
      if (!h.strategy.empty() && std::find(strategies.begin(), strategies.end(), h.strategy) == strategies.end())
        return r.fail("strategy", "\"", h.strategy, "\" is not a rebuild strategy (known: ", join(strategies), ")");
      // The replay's last tick: events and checks after it would be dropped unread.
      last_tick_played = h.ticks > 0 ? h.ticks : std::llround(scene.duration_s * tick_hz);
      RUBBLE_TRY(const int budget, r.integer(j, "", "octree_budget", 0, 1 << 24, 0));
      h.octree_budget = static_cast<std::uint32_t>(budget);
      header = true;
      continue;
    }
    RUBBLE_TRY(const std::int64_t tick, r.integer64(j, "", "tick", 0, kMaxReplayTicks));
    if (tick < last_tick) return r.fail("tick", "events must be in tick order: ", tick, " after ", last_tick);
    // A check is taken at the end of its tick; an event at tick T runs at the start of tick T + 1.
    const bool check_line = j.is_object() && j.contains("check");
    if (check_line ? tick > last_tick_played : tick >= last_tick_played)
      return r.fail("tick", check_line ? "a check at tick " : "an event at tick ", tick,
                    check_line ? " lies after" : " lies at or after", " the replay's last tick, ", last_tick_played,
                    events.replay.ticks > 0 ? " (the header's ticks)" : " (the scene's duration_s; the header has no ticks)",
                    check_line ? ": it would never be compared"
                               : ": it would never run (an event at tick T runs at the start of tick T + 1)");
    last_tick = tick;
    // tick * step, as the game counts its time (steps * step): tick / tick_hz is one ulp later
    // for 9 % of ticks (23, 31, 46, ...), which ran such an event a tick late, or never at the end.
    const double t = static_cast<double>(tick) * (1.0 / tick_hz);
    if (!j.is_object() || j.size() != 2)
      return r.fail("(event)", "expected {\"tick\": N, KIND: {...}} with one of fire, blast, carve, clip, camera, check; got ",
                    shown(j));
    if (const json* fire = r.find(j, "fire")) {
      RUBBLE_TRY_VOID(r.only_keys(*fire, "fire", {"from", "to", "speed"}));
      RUBBLE_TRY(const glm::dvec3 from, r.vec3(*fire, "fire", "from", 1e5));
      RUBBLE_TRY(const glm::dvec3 to, r.vec3(*fire, "fire", "to", 1e5));
      RUBBLE_TRY(const double speed, r.number(*fire, "fire", "speed", 0.1, 1e4));
      if (glm::length(to - from) < 1e-6) return r.fail("fire.to", "must differ from fire.from");
      events.shots.push_back({t, from, glm::vec3(glm::normalize(to - from) * speed), to, speed});
    } else if (const json* blast = r.find(j, "blast")) {
      RUBBLE_TRY_VOID(r.only_keys(*blast, "blast", {"at", "radius", "impulse"}));
      ScriptedBlast b;
      b.time_s = t;
      RUBBLE_TRY(b.point, r.vec3(*blast, "blast", "at", 1e5));
      RUBBLE_TRY(const double radius, r.number(*blast, "blast", "radius", 1e-3, 100.0));
      RUBBLE_TRY(const double impulse, r.number(*blast, "blast", "impulse", 0.0, 1e6, b.impulse));
      b.radius = static_cast<float>(radius);
      b.impulse = static_cast<float>(impulse);
      events.blasts.push_back(b);
    } else if (const json* carve = r.find(j, "carve")) {
      RUBBLE_TRY_VOID(r.only_keys(*carve, "carve", {"at", "radius"}));
      ScriptedCarve c;
      c.time_s = t;
      RUBBLE_TRY(c.point, r.vec3(*carve, "carve", "at", 1e5));
      RUBBLE_TRY(const double radius, r.number(*carve, "carve", "radius", 1e-3, 100.0));
      c.radius = static_cast<float>(radius);
      events.carves.push_back(c);
    } else if (const json* clip = r.find(j, "clip")) {
      RUBBLE_TRY_VOID(r.only_keys(*clip, "clip", {"object", "axis", "percent"}));
      ScriptedClip c;
      c.time_s = t;
      RUBBLE_TRY(c.object, r.string(*clip, "clip", "object"));
      RUBBLE_TRY(const std::string axis, r.string(*clip, "clip", "axis"));
      if (axis != "x" && axis != "y" && axis != "z")
        return r.fail("clip.axis", "expected \"x\", \"y\" or \"z\", got \"", axis, "\"");
      c.axis = axis[0] - 'x';
      RUBBLE_TRY(const double percent, r.number(*clip, "clip", "percent", 0.0, 100.0));
      c.percent = static_cast<float>(percent);
      events.clips.push_back(c);
      clip_lines.push_back(line_no);
    } else if (const json* camera = r.find(j, "camera")) {
      RUBBLE_TRY(const SceneCamera cam, parse_camera(r, *camera, "camera"));
      events.camera_moves.push_back({t, cam});
    } else if (const json* check = r.find(j, "check")) {
      RUBBLE_TRY_VOID(r.only_keys(*check, "check", {"state", "physics", "volumes", "octrees"}));
      ReplayCheck c;
      c.tick = tick;
      RUBBLE_TRY(c.state, parse_hash(r, *check, "check", "state"));
      RUBBLE_TRY(c.physics, parse_hash(r, *check, "check", "physics"));
      RUBBLE_TRY(c.volumes, parse_hash(r, *check, "check", "volumes"));
      RUBBLE_TRY(c.octrees, parse_hash(r, *check, "check", "octrees"));
      events.checks.push_back(c);
    } else {
      return r.fail("(event)", "expected one of fire, blast, carve, clip, camera, check beside \"tick\", got ", shown(j));
    }
  }
  if (!header) return make_error(source, ": empty replay (the first line is the header {\"rubble_replay\": 1, ...})");
  // Clips name objects: they must be the scene's (its static ones: the study's deformation
  // of a viewed volume; walls and props break by carves, shots and blasts).
  events.objects.swap(scene.objects);
  const bool physics = events.needs_physics();
  events.objects.swap(scene.objects);
  for (std::size_t i = 0; i < events.clips.size(); ++i) {
    const ScriptedClip& c = events.clips[i];
    if (const std::string problem = scene.clip_problem(c.object, physics); !problem.empty())
      return make_error(source, ":", clip_lines[i], ": clip at tick ", c.time_s * tick_hz, ": ", problem);
  }
  scene.shots = std::move(events.shots);
  scene.blasts = std::move(events.blasts);
  scene.carves = std::move(events.carves);
  scene.clips = std::move(events.clips);
  scene.camera_moves = std::move(events.camera_moves);
  scene.checks = std::move(events.checks);
  scene.replay = std::move(events.replay);
  return success();
}

Result<void> load_replay(const std::filesystem::path& path, Scene& scene) {
  RUBBLE_TRY(const auto bytes, read_file_bytes(path, 64u << 20));
  return parse_replay(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path.string(), scene);
}

}  // namespace rubble::scenes
