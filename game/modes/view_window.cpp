#include "modes/view_window.hpp"

#include <SDL.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "modes/input_script_player.hpp"
#include "runtime/json_file.hpp"
#include "rubble/core/clock.hpp"
#include "rubble/core/log.hpp"
#include "rubble/render/camera.hpp"
#include "rubble/render/cpu_ray_caster.hpp"
#include "rubble/render/debug_lines.hpp"
#include "rubble/render/gl_context.hpp"
#include "rubble/render/gpu_octree.hpp"
#include "rubble/render/gpu_volume.hpp"
#include "rubble/render/ray_caster.hpp"
#include "rubble/render/render_target.hpp"
#include "rubble/ui/animation_panel.hpp"
#include "rubble/ui/background_drag.hpp"
#include "rubble/ui/imgui_layer.hpp"
#include "rubble/ui/transfer_function_panel.hpp"
#include "rubble/octree/rotation.hpp"
#include "modes/play_hud.hpp"
#include "modes/view_animation.hpp"
#include "modes/view_octree.hpp"
#include "modes/view_panel_build.hpp"
#include "modes/view_state.hpp"

namespace rubble::modes {
namespace {

constexpr const char* kModeNames[3] = {"solid", "volume", "iso"};
constexpr render::RenderMode kModes[3] = {render::RenderMode::Solid, render::RenderMode::Volume,
                                          render::RenderMode::Isosurface};
// The progressive render-octree build gets what is left of a 60 Hz frame after drawing, at
// most this much, so that a clip move keeps the window responsive (the study's main-thread mode).
constexpr double kBuildSliceMs = 8.0;

// The viewer's GL side and the state its panels edit.
class Viewer {
 public:
  Viewer(ViewSetup setup, std::unique_ptr<render::GlContext> context, std::unique_ptr<ui::ImGuiLayer> imgui,
         render::RayCaster caster, render::DebugLines lines)
      : s_(std::move(setup)),
        context_(std::move(context)),
        imgui_(std::move(imgui)),
        caster_(std::move(caster)),
        lines_(std::move(lines)),
        target_(s_.width, s_.height) {}

  Result<void> start();
  Result<void> frame(std::vector<std::string>& screenshots);
  bool running() const { return running_; }
  ui::ImGuiLayer& imgui() { return *imgui_; }
  nlohmann::json state(std::uint64_t frames, const std::vector<std::string>& shots) const;

 private:
  void poll_events();
  void draw_panels();
  void rebuild_panel_octree();
  void show_panel_octree();
  void finish_panel_octree(PanelOctree built);
  void save_or_load_panel_octree(bool save);
  void start_animation();
  void rebuild_animation_octrees();
  void show_animation_frame(int frame);
  void play_animation(const ui::AnimationPanelRequest& asked, double elapsed_ms);
  void adopt_animation_tree();
  void use_render_tree(std::shared_ptr<const octree::Octree> tree);
  bool hits_volume(float px, float py) const;
  runtime::ObjectInspection inspection() const;
  void measure_rotation_adaptation();
  void draw_on_cpu(render::RenderSettings rs, int ready_level);
  void init_transfer_function_panel();
  void apply_transfer_function(const voxel::TransferFunction& tf);
  void save_or_load_transfer_function(bool save);
  void restart_render_build();
  void reupload_volume();
  void refresh_wires();
  void advance_render_build(std::int64_t deadline);
  glm::mat4 model() const {
    return render::object_model(shown_.dims(), shown_.spacing(), {panel_.rotation_x, panel_.rotation_y, 0.0f});
  }
  render::Camera camera() const {
    const float radius = 0.5f * glm::length(glm::vec3(shown_.dims()) * shown_.spacing());
    return render::Camera::orbit(glm::vec3(0.0f), radius, 35.0f, 20.0f, 2.2f * radius);
  }
  // What a frame's render octree is built from, as the render octree of the frame shown.
  std::shared_ptr<const voxel::Volume8> frame_mask(const scenes::LoadedVolume& frame) const {
    return render_mask(clipped_along_x(frame, panel_.clip_percent), kModes[panel_.mode], s_.tf, iso_normalised());
  }
  float iso_normalised() const {
    const bool wide = shown_.scalar && voxel::bit_depth(*shown_.scalar) == 16;
    return panel_.iso / (wide ? 65535.0f : 255.0f);
  }

  ViewSetup s_;
  std::unique_ptr<render::GlContext> context_;
  std::unique_ptr<ui::ImGuiLayer> imgui_;
  render::RayCaster caster_;
  render::DebugLines lines_;
  render::RenderTarget target_;
  scenes::LoadedVolume shown_;  // the volume after the clip
  octree::AlphaLut lut_ = octree::AlphaLut::solid8();
  render::GpuVolume gpu_volume_;
  render::GpuOctree gpu_tree_;
  std::unique_ptr<octree::ProgressiveBuild> render_build_;
  std::shared_ptr<const octree::Octree> render_tree_;  // the newest level published and uploaded
  PanelOctree panel_tree_;
  PanelOctreeBuilder panel_builder_;
  ui::OctreePanelState octree_;
  ui::RenderPanelState panel_;
  ui::TransferFunctionPanelState tf_panel_;
  ui::WidgetRects widgets_;
  std::uint64_t panel_builds_ = 0, render_builds_ = 0;
  ui::BackgroundDrag drag_;
  bool running_ = true;
  double last_frame_ms_ = 0.0;
  // The animation, when there are several frames.
  std::optional<ViewAnimation> anim_;
  ui::AnimationPanelState anim_panel_;
  double anim_carry_ms_ = 0.0;
  std::int64_t last_frame_start_ = 0;
  std::uint64_t frames_shown_ = 0;  // frame changes, played or stepped
  // The inspector (I, or a click on the volume) and what it reports.
  bool inspector_open_ = false;
  std::uint64_t volume_version_ = 0;  // changes of the volume shown: clips, animation frames
  std::uint64_t build_version_ = 0, tree_version_ = 0;  // what the render build and tree are of
  std::int64_t build_started_ns_ = 0;
  double last_build_ms_ = 0.0;        // the last render build, from its start to its last level
  mutable std::uint64_t counted_version_ = ~0ull, counted_builds_ = 0, filled_ = 0;  // the inspector's count
};

Result<void> Viewer::start() {
  const int mode = static_cast<int>(std::find(std::begin(kModeNames), std::end(kModeNames), s_.mode) - kModeNames);
  panel_.mode = std::clamp(mode, 0, 2);
  panel_.mode_available[0] = s_.volume.material.has_value();
  panel_.mode_available[1] = panel_.mode_available[2] = s_.volume.scalar.has_value();
  panel_.iso = static_cast<float>(s_.iso);
  panel_.iso_lo = static_cast<float>(s_.value_min);
  panel_.iso_hi = static_cast<float>(std::max(s_.value_max, s_.value_min + 1));
  octree_.max_depth = octree::max_level_for(s_.volume.dims());
  octree_.depth = s_.depth < 0 ? octree_.max_depth : std::min(s_.depth, octree_.max_depth);
  const auto names = view_builder_names();
  const auto named = std::find(names.begin(), names.end(), s_.builder);
  octree_.builder = named == names.end() ? 4 : static_cast<int>(named - names.begin());
  lut_ = view_alpha_lut(s_.volume, s_.tf);
  shown_ = s_.volume;
  init_transfer_function_panel();
  reupload_volume();
  if (auto ok = caster_.prepare(kModes[panel_.mode], render::Traversal::Octree); !ok) return ok.error();
  restart_render_build();
  std::snprintf(octree_.file, sizeof octree_.file, "%s", (std::filesystem::path(s_.out) / "octree.rbo").string().c_str());
  if (s_.animation.size() > 1) start_animation();
  if (s_.octree_only) {
    panel_tree_ = std::move(*s_.octree_only);
    s_.octree_only.reset();
    show_panel_octree();
    return success();
  }
  if (s_.octree_file.empty()) {
    // The first tree at once, whatever the mode: the window opens with a readout.
    panel_builder_.start(PanelBuildMode::AtOnce, std::make_shared<const scenes::LoadedVolume>(shown_),
                         std::make_shared<const octree::AlphaLut>(lut_), octree_.builder, octree_.depth, octree_.threshold);
    if (auto built = panel_builder_.poll(0)) finish_panel_octree(std::move(*built));
    return success();
  }
  RUBBLE_TRY(panel_tree_, load_panel_octree(s_.octree_file, shown_, lut_));
  show_panel_octree();
  std::printf("octree: loaded %s in %.2f ms: depth %d, %zu nodes, %zu bytes\n", s_.octree_file.c_str(),
              panel_tree_.build_ms, panel_tree_.depth, panel_tree_.nodes, panel_tree_.bytes);
  return success();
}

void Viewer::init_transfer_function_panel() {
  tf_panel_.points = s_.tf.points();
  tf_panel_.table = s_.tf.table();
  // The histogram over the table's range (the window for 16-bit data), log counts so that the
  // few bright voxels show beside the many dark ones.
  std::array<double, 64> counts{};
  const auto bin_of = [&](std::uint32_t v) {
    const std::size_t entry = shown_.scalar && voxel::bit_depth(*shown_.scalar) == 16
                                  ? s_.tf.index_of(static_cast<std::uint16_t>(v))
                                  : std::min<std::uint32_t>(v, 255);
    return entry / 4;
  };
  if (s_.volume.material) {
    for (std::uint8_t v : s_.volume.material->indices.data()) counts[bin_of(v)] += 1.0;
  } else {
    std::visit([&](const auto& vol) { for (auto v : vol.data()) counts[bin_of(v)] += 1.0; }, *s_.volume.scalar);
  }
  for (std::size_t i = 0; i < counts.size(); ++i) tf_panel_.histogram[i] = static_cast<float>(std::log1p(counts[i]));
}

// A new table: the GPU's lookup texture, the octrees' alpha, and both octrees again (what the
// volume mode shows, and what the panel's tree holds, depend on it).
void Viewer::apply_transfer_function(const voxel::TransferFunction& tf) {
  s_.tf = tf;
  tf_panel_.table = tf.table();
  if (!shown_.material) gpu_volume_.set_transfer_function(tf);
  lut_ = view_alpha_lut(shown_, tf);
  restart_render_build();
  rebuild_animation_octrees();
  if (octree_.rebuild_on_change) rebuild_panel_octree();
}

void Viewer::save_or_load_transfer_function(bool save) {
  const std::string name = tf_panel_.name;
  // A bare name, so that a typed path never writes outside the folder.
  const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
  });
  if (!plain) {
    tf_panel_.note = "a name of letters, digits, - and _";
    return;
  }
  const std::filesystem::path path = std::filesystem::path(s_.tf_dir) / (name + ".json");
  if (save) {
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    const auto ok = voxel::save_transfer_function(path, s_.tf);
    tf_panel_.note = ok.ok() ? "saved " + path.string() : ok.error().message;
  } else {
    auto tf = voxel::load_transfer_function(path);
    if (!tf) {
      tf_panel_.note = tf.error().message;
    } else {
      tf_panel_.points = tf->points();
      apply_transfer_function(tf.value());
      tf_panel_.note = "loaded " + path.string();
    }
  }
  std::printf("transfer function: %s\n", tf_panel_.note.c_str());
}

// The study's alternative to a rebuild on rotation: how far rotated leaf centres are from the
// octree of the rotated volume, at the panel's depth and threshold.
void Viewer::measure_rotation_adaptation() {
  const octree::BuildSettings settings{octree_.depth, octree_.threshold, octree::SubdivisionRule::Exact};
  const auto measure = [&](const auto& vol) {
    return octree::measure_rotation(vol, lut_, settings, panel_.rotation_y, {0.0f, 1.0f, 0.0f});
  };
  const octree::RotationError e =
      shown_.material ? measure(shown_.material->indices) : std::visit(measure, *shown_.scalar);
  panel_.rotation_measured = true;
  panel_.measured_angle = panel_.rotation_y;
  panel_.gap_fraction = e.gap_fraction;
  panel_.overlap_fraction = e.overlap_fraction;
  panel_.rotate_ms = e.rotate_ms;
  panel_.rebuild_ms = e.rebuild_ms;
  std::printf("rotation adaptation at %.0f deg: gap %.2f%%, overlap %.2f%% (%zu leaves rotated in %.2f ms; rebuild %.2f ms)\n",
              static_cast<double>(panel_.rotation_y), 100.0 * e.gap_fraction, 100.0 * e.overlap_fraction, e.leaves,
              e.rotate_ms, e.rebuild_ms);
}

// The study's CPU ray caster over the same render octree (its image then written into the
// target, so the wire-frames and the UI go over it as over the GPU's).
void Viewer::draw_on_cpu(render::RenderSettings rs, int ready_level) {
  rs.draw_level = std::min(rs.draw_level, ready_level);
  render::Image image;
  if (shown_.material) {
    const render::CpuRenderObject object{&*shown_.material, render_tree_.get(), model()};
    image = render::cpu_render_solid(camera(), s_.width, s_.height, {&object, 1}, rs);
  } else {
    const render::CpuScalarObject object{&*shown_.scalar, &s_.tf, render_tree_.get(), model()};
    image = render::cpu_render_scalar(camera(), s_.width, s_.height, {&object, 1}, rs);
  }
  target_.bind_and_clear(rs.background);
  target_.write_color(image);
}

void Viewer::show_panel_octree() {
  octree_.built_with = panel_tree_.builder;
  octree_.build_ms = panel_tree_.build_ms;
  octree_.nodes = panel_tree_.nodes;
  octree_.bytes = panel_tree_.bytes;
  octree_.built_depth = panel_tree_.depth;
  octree_.build_frames = panel_tree_.frames;
}

// Only Rubble's trees have a file format; the study's pointer trees are for timing. A file
// made from other data (another volume, clip or transfer function) is refused on load.
void Viewer::save_or_load_panel_octree(bool save) {
  const std::filesystem::path path(octree_.file);
  if (save) {
    if (!panel_tree_.tree) {
      octree_.note = "the study's trees have no file format: pick rubble or rubble-octants";
      return;
    }
    std::error_code ec;
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
    const auto ok = octree::save_octree(path, *panel_tree_.tree, octree_source(shown_, lut_));
    octree_.note = ok.ok() ? "saved " + path.string() : ok.error().message;
  } else {
    auto loaded = load_panel_octree(path.string(), shown_, lut_);
    if (loaded) {
      panel_tree_ = std::move(loaded.value());
      show_panel_octree();
      char ms[32];
      std::snprintf(ms, sizeof ms, "%.2f ms", panel_tree_.build_ms);
      octree_.note = "loaded " + path.string() + " in " + ms;
    } else {
      octree_.note = loaded.error().message;
    }
  }
  std::printf("octree: %s\n", octree_.note.c_str());
}

void Viewer::start_animation() {
  anim_.emplace(std::move(s_.animation));
  anim_panel_.frames = static_cast<int>(anim_->size());
  anim_panel_.fps = s_.fps;
  if (!s_.frame_octrees.empty()) {
    anim_->set_masks([this](const scenes::LoadedVolume& f) { return frame_mask(f); });
    if (auto n = anim_->load(s_.frame_octrees); n) {
      anim_panel_.octrees_from = "loaded from " + s_.frame_octrees;
      std::printf("animation: %d octrees loaded from %s\n", n.value(), s_.frame_octrees.c_str());
      return;
    } else {
      anim_panel_.note = n.error().message;
      std::printf("animation: %s; building them instead\n", n.error().message.c_str());
    }
  }
  rebuild_animation_octrees();
}

// After a change of what the frames' trees hold (mode, transfer function, iso value, clip).
void Viewer::rebuild_animation_octrees() {
  if (!anim_) return;
  anim_->set_masks([this](const scenes::LoadedVolume& f) { return frame_mask(f); });
  anim_->build_ahead(static_cast<std::size_t>(anim_panel_.current));
  anim_panel_.octrees_from = "built on the pool";
}

void Viewer::show_animation_frame(int frame) {
  anim_panel_.current = frame;
  ++frames_shown_;
  ++volume_version_;
  s_.volume = anim_->frame(static_cast<std::size_t>(frame));
  shown_ = clipped_along_x(s_.volume, panel_.clip_percent);
  reupload_volume();
  if (anim_->tree(static_cast<std::size_t>(frame)))
    adopt_animation_tree();
  else
    restart_render_build();  // not built yet: progressively, as after an edit
  // Stepping rebuilds the panel's tree for the new frame; while playing it would cost a build a frame.
  if (!anim_panel_.playing && octree_.rebuild_on_change) rebuild_panel_octree();
}

void Viewer::play_animation(const ui::AnimationPanelRequest& asked, double elapsed_ms) {
  if (!anim_) return;
  anim_->poll();
  int next = anim_panel_.current;
  if (anim_panel_.playing)
    next = next_animation_frame(anim_panel_.current, anim_panel_.frames, anim_panel_.fps, elapsed_ms, anim_carry_ms_);
  else
    anim_carry_ms_ = 0.0;
  if (asked.frame_changed || next != anim_panel_.current) show_animation_frame(next);
  adopt_animation_tree();
  if (asked.save || asked.load) {
    const std::filesystem::path dir = std::filesystem::path(s_.out) / "animation";
    auto n = asked.save ? anim_->save(dir) : anim_->load(dir);
    if (n && asked.load) anim_panel_.octrees_from = "loaded from " + dir.string();
    anim_panel_.note = n ? str(asked.save ? "saved " : "loaded ", n.value(), " in ", dir.string()) : n.error().message;
    std::printf("animation: %s\n", anim_panel_.note.c_str());
    if (n && asked.load) adopt_animation_tree();
  }
  anim_panel_.octrees_ready = anim_->ready();
}

// The current frame's own tree, once built or loaded, replaces a progressive build of it.
void Viewer::adopt_animation_tree() {
  auto tree = anim_->tree(static_cast<std::size_t>(anim_panel_.current));
  if (!tree || tree == render_tree_) return;
  if (render_build_) render_build_->cancel();
  render_build_.reset();
  use_render_tree(std::move(tree));
  tree_version_ = volume_version_;
}

void Viewer::use_render_tree(std::shared_ptr<const octree::Octree> tree) {
  render_tree_ = std::move(tree);
  gpu_tree_.upload(*render_tree_);
  panel_.levels = octree::max_level_for(shown_.dims()) + 1;
  panel_.ready_level = render_tree_->complete ? panel_.levels - 1 : render_tree_->ready_level;
}

void Viewer::reupload_volume() {
  gpu_volume_ = shown_.material ? render::GpuVolume::from_material(*shown_.material)
                                : render::GpuVolume::from_scalar(*shown_.scalar, s_.tf);
}

void Viewer::rebuild_panel_octree() {
  panel_builder_.start(static_cast<PanelBuildMode>(octree_.build_mode), std::make_shared<const scenes::LoadedVolume>(shown_),
                       std::make_shared<const octree::AlphaLut>(lut_), octree_.builder, octree_.depth, octree_.threshold);
  octree_.building = panel_builder_.busy();
}

void Viewer::finish_panel_octree(PanelOctree built) {
  panel_tree_ = std::move(built);
  ++panel_builds_;
  show_panel_octree();
  octree_.building = panel_builder_.busy();
  std::printf("octree: %s (%s), depth %d, threshold %.3f: %.2f ms, %zu nodes, %zu bytes\n", panel_tree_.builder.c_str(),
              panel_build_mode_name(static_cast<PanelBuildMode>(octree_.build_mode)), panel_tree_.depth,
              static_cast<double>(octree_.threshold), panel_tree_.build_ms, panel_tree_.nodes, panel_tree_.bytes);
}

// A deformation or a mode change interrupts the running build and starts again (the study's
// rule); the last published tree stays on screen until the new one has its first level.
void Viewer::restart_render_build() {
  if (render_build_) render_build_->cancel();
  render_build_ = start_render_build(render_mask(shown_, kModes[panel_.mode], s_.tf, iso_normalised()));
  ++render_builds_;
  build_version_ = volume_version_;
  build_started_ns_ = now_ns();
  panel_.levels = octree::max_level_for(shown_.dims()) + 1;
}

void Viewer::advance_render_build(std::int64_t deadline) {
  if (!render_build_) return;
  const bool done = render_build_->run_until(deadline);
  auto latest = render_build_->latest();
  if (latest && latest != render_tree_) {
    use_render_tree(std::move(latest));
    tree_version_ = build_version_;
  }
  if (done) {
    last_build_ms_ = ns_to_ms(now_ns() - build_started_ns_);
    render_build_.reset();
  }
}

void Viewer::refresh_wires() {
  lines_.clear();
  octree_.wire_boxes = octree_.show_level ? add_panel_level(lines_, panel_tree_, octree_.level, model()) : 0;
}

void Viewer::poll_events() {
  SDL_Event e;
  while (SDL_PollEvent(&e)) {
    imgui_->process_event(&e);
    if (e.type == SDL_QUIT) running_ = false;
    if (e.type == SDL_KEYDOWN && !imgui_->wants_keyboard() && e.key.keysym.sym == SDLK_ESCAPE) running_ = false;
    if (e.type == SDL_KEYDOWN && !imgui_->wants_keyboard() && e.key.keysym.sym == SDLK_i) inspector_open_ = !inspector_open_;
  }
}

void Viewer::draw_panels() {
  imgui_->begin_frame();
  float dx = 0.0f, dy = 0.0f;
  drag_.update(dx, dy);
  // Half a degree a pixel: a drag across the window turns the volume about once.
  panel_.rotation_y = std::clamp(panel_.rotation_y + 0.5f * dx, -180.0f, 180.0f);
  panel_.rotation_x = std::clamp(panel_.rotation_x + 0.5f * dy, -180.0f, 180.0f);
  // A click on the volume opens the inspector, one beside it closes it.
  if (drag_.clicked) {
    const ImVec2 at = ImGui::GetIO().MousePos;
    inspector_open_ = hits_volume(at.x, at.y);
  }
  if (inspector_open_) inspector_panel(inspection(), true);
  const ui::OctreePanelRequest asked = ui::octree_panel(octree_, view_builder_names(), &widgets_);
  panel_.frame_ms = last_frame_ms_;
  const ui::RenderPanelChanges changed = ui::render_panel(panel_, &widgets_);
  if (changed.clip) {
    ++volume_version_;
    shown_ = clipped_along_x(s_.volume, panel_.clip_percent);
    reupload_volume();
  }
  if (changed.mode) (void)caster_.prepare(kModes[panel_.mode], render::Traversal::Octree);
  if (changed.clip || changed.mode || changed.iso) {
    restart_render_build();
    rebuild_animation_octrees();
  }
  // A clip changes what the panel's octree holds too, when it rebuilds on change.
  if (asked.build || (changed.clip && octree_.rebuild_on_change)) rebuild_panel_octree();
  if (asked.save || asked.load) save_or_load_panel_octree(asked.save);
  // Palette-indexed models have no transfer function to edit.
  const ui::TransferFunctionPanelRequest tf =
      shown_.material ? ui::TransferFunctionPanelRequest{} : ui::transfer_function_panel(tf_panel_, &widgets_);
  if (tf.changed) {
    // The panel keeps points strictly increasing; from_points checks them all the same.
    if (auto made = voxel::TransferFunction::from_points(tf_panel_.points, s_.tf.window()))
      apply_transfer_function(made.value());
    else
      tf_panel_.note = made.error().message;
  }
  if (tf.save || tf.load) save_or_load_transfer_function(tf.save);
  if (changed.measure_rotation) measure_rotation_adaptation();
  if (anim_) {
    const ui::AnimationPanelRequest played = ui::animation_panel(anim_panel_, &widgets_);
    const std::int64_t now = now_ns();
    play_animation(played, last_frame_start_ == 0 ? 0.0 : ns_to_ms(now - last_frame_start_));
    last_frame_start_ = now;
  }
}

Result<void> Viewer::frame(std::vector<std::string>& screenshots) {
  const std::int64_t start = now_ns();
  poll_events();
  draw_panels();
  refresh_wires();
  render::RenderSettings rs;
  rs.mode = kModes[panel_.mode];
  rs.traversal = render::Traversal::Octree;
  rs.iso_value = iso_normalised();
  // The panel's maximum depth is what the study's renderer drew to: coarser, blockier.
  rs.draw_level = octree_.depth;
  if (render_tree_) {
    const render::RenderObject object{&gpu_volume_, &gpu_tree_, model(),
                                      render_tree_->complete ? 1 << 20 : render_tree_->ready_level};
    if (panel_.cpu)
      draw_on_cpu(rs, object.draw_level);
    else
      RUBBLE_TRY_VOID(caster_.render(target_, camera(), {&object, 1}, rs));
    if (lines_.line_count() > 0) lines_.draw(target_, camera());
  } else {
    target_.bind_and_clear(rs.background);
  }
  target_.blit_to_default(s_.width, s_.height);
  imgui_->end_frame();
  for (const std::string& name : screenshots) {
    const std::filesystem::path png = std::filesystem::path(s_.out) / name;
    RUBBLE_TRY_VOID(runtime::write_png_file(png, context_->read_window()));
    std::printf("wrote %s\n", png.string().c_str());
  }
  context_->swap();
  // What is left of the 16.67 ms frame goes to the progressive build, at most kBuildSliceMs and
  // at least 1 ms (so that it ends on a renderer slower than the budget).
  const double left_ms = std::clamp(16.67 - ns_to_ms(now_ns() - start), 1.0, kBuildSliceMs);
  const std::int64_t deadline = now_ns() + static_cast<std::int64_t>(left_ms * 1e6);
  advance_render_build(deadline);
  // The panel's frame-time build gets what the render build left (at least one unit).
  if (auto built = panel_builder_.poll(std::max(deadline, now_ns()))) finish_panel_octree(std::move(*built));
  last_frame_ms_ = ns_to_ms(now_ns() - start);
  return success();
}


// Whether the ray through window pixel (px, py) meets the volume's box.
bool Viewer::hits_volume(float px, float py) const {
  const render::Ray ray = render::pixel_ray(camera(), s_.width, s_.height, static_cast<int>(px), static_cast<int>(py));
  const glm::mat4 to_voxels = glm::inverse(model());
  const glm::vec3 o(to_voxels * glm::vec4(ray.origin, 1.0f));
  const glm::vec3 d(to_voxels * glm::vec4(ray.direction, 0.0f));
  const glm::vec3 hi(shown_.dims());
  float t0 = 0.0f, t1 = 1e30f;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12f) {
      if (o[a] < 0.0f || o[a] > hi[a]) return false;
      continue;
    }
    float ta = (0.0f - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1;
}

runtime::ObjectInspection Viewer::inspection() const {
  runtime::ObjectInspection o;
  o.name = std::filesystem::path(s_.file).filename().string();
  if (anim_) o.name += str(" frame ", anim_panel_.current);
  o.kind = "volume";
  o.dims = shown_.dims();
  o.voxel_size_m = shown_.spacing().x;
  o.spacing_unit = "units";
  // The voxels that hold something for the octree (alpha > 0), counted again only after a change.
  if (counted_version_ != volume_version_ || counted_builds_ != render_builds_) {
    counted_version_ = volume_version_;
    counted_builds_ = render_builds_;
    filled_ = 0;
    const auto count = [&](const auto& vol) {
      for (auto v : vol.data()) filled_ += lut_(v) > 0 ? 1 : 0;
    };
    if (shown_.material)
      count(shown_.material->indices);
    else
      std::visit(count, *shown_.scalar);
  }
  o.voxels = filled_;
  o.volume_version = volume_version_;
  if (render_tree_) {
    o.has_octree = true;
    o.depth = render_tree_->depth;
    o.ready_level = render_tree_->complete ? render_tree_->depth : render_tree_->ready_level;
    o.complete = render_tree_->complete;
    o.octree_version = tree_version_;
    o.nodes = render_tree_->nodes.size();
    o.bricks = render_tree_->bricks.size();
    o.bytes = render_tree_->bytes();
  }
  o.last_build_ms = last_build_ms_;
  o.builds = render_builds_;
  o.builds_in_flight = (render_build_ ? 1u : 0u) + (anim_ ? anim_->size() - static_cast<std::size_t>(anim_->ready()) : 0u);
  return o;
}

nlohmann::json Viewer::state(std::uint64_t frames, const std::vector<std::string>& shots) const {
  ViewStateReport r;
  r.file = s_.file;
  const glm::ivec3 d = s_.volume.dims();
  r.dims[0] = d.x;
  r.dims[1] = d.y;
  r.dims[2] = d.z;
  r.bits = s_.volume.scalar ? voxel::bit_depth(*s_.volume.scalar) : 8;
  r.value_min = s_.value_min;
  r.value_max = s_.value_max;
  r.builder = view_builder_names()[static_cast<std::size_t>(octree_.builder)];
  r.mode = kModeNames[panel_.mode];
  r.frames = frames;
  r.panel_builds = panel_builds_;
  r.render_builds = render_builds_;
  r.screenshots = shots;
  if (anim_) {
    r.animation = &anim_panel_;
    r.frames_shown = frames_shown_;
    r.octrees_built = anim_->built();
  }
  nlohmann::json j = view_state_json(r, octree_, panel_, tf_panel_, widgets_);
  j["inspector"] = {{"open", inspector_open_},
                    {"object", inspector_open_ ? inspection_json(inspection()) : nullptr}};
  return j;
}

}  // namespace

int run_view_window(ViewSetup setup) {
  auto fail = [](const std::string& message) {
    log_error("rubble view: ", message);
    return 1;
  };
  auto context = render::GlContext::create(
      {.width = setup.width, .height = setup.height, .headless = false, .title = "Rubble view: " + setup.file});
  if (!context) return fail(context.error().message);
  auto imgui = ui::ImGuiLayer::create(*context.value());
  if (!imgui) return fail(imgui.error().message);
  auto caster = render::RayCaster::create();
  if (!caster) return fail(caster.error().message);
  auto lines = render::DebugLines::create();
  if (!lines) return fail(lines.error().message);
  std::optional<InputScriptPlayer> player;
  if (setup.script) {
    auto p = InputScriptPlayer::create(std::move(*setup.script), context.value()->sdl_window());
    if (!p) return fail(p.error().message);
    player.emplace(std::move(p.value()));
  }
  const std::string out = setup.out;
  const int frame_limit = setup.frames;
  Viewer viewer(std::move(setup), std::move(context.value()), std::move(imgui.value()), std::move(caster.value()),
                std::move(lines.value()));
  if (auto ok = viewer.start(); !ok) return fail(ok.error().message);
  std::printf("controls: the Octree panel (left) builds, the Rendering panel (right) draws; left drag rotates, Esc quits\n");
  std::vector<std::string> shots, all_shots;
  std::uint64_t frames = 0;
  while (viewer.running() && (frame_limit < 0 || frames < static_cast<std::uint64_t>(frame_limit))) {
    shots.clear();
    if (player) player->push(frames, &viewer.imgui(), shots);
    if (auto ok = viewer.frame(shots); !ok) return fail(ok.error().message);
    all_shots.insert(all_shots.end(), shots.begin(), shots.end());
    ++frames;
  }
  // A scripted or limited run leaves the viewer's state for whoever drove it.
  if (player || frame_limit >= 0) {
    const std::filesystem::path json = std::filesystem::path(out) / "view_state.json";
    if (auto ok = runtime::write_json_file(json, viewer.state(frames, all_shots)); !ok) return fail(ok.error().message);
    std::printf("wrote %s\n", json.string().c_str());
  }
  return 0;
}

}  // namespace rubble::modes
