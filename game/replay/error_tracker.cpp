#include "replay/error_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "runtime/renderer.hpp"
#include "rubble/octree/alpha_lut.hpp"
#include "rubble/octree/build.hpp"
#include "rubble/octree/inspect.hpp"

namespace rubble::replay {
namespace {

bool at_zero(const ErrorPoint& p) { return p.octree_error == 0.0 && p.image_rmse == 0.0; }

// RMSE (8-bit units, RGB) over the pixels where either image differs from the background.
double masked_rmse(const render::Image& a, const render::Image& b, const render::Image& background) {
  double sum = 0.0;
  std::size_t pixels = 0;
  for (std::size_t i = 0; i + 3 < a.rgba.size(); i += 4) {
    const bool in_a = a.rgba[i] != background.rgba[i] || a.rgba[i + 1] != background.rgba[i + 1] ||
                      a.rgba[i + 2] != background.rgba[i + 2];
    const bool in_b = b.rgba[i] != background.rgba[i] || b.rgba[i + 1] != background.rgba[i + 1] ||
                      b.rgba[i + 2] != background.rgba[i + 2];
    if (!in_a && !in_b) continue;
    ++pixels;
    for (std::size_t c = 0; c < 3; ++c) {
      const double d = static_cast<double>(a.rgba[i + c]) - static_cast<double>(b.rgba[i + c]);
      sum += d * d;
    }
  }
  return pixels == 0 ? 0.0 : std::sqrt(sum / (3.0 * static_cast<double>(pixels)));
}

}  // namespace

ErrorTracker::~ErrorTracker() = default;

const ErrorTracker::Reference& ErrorTracker::reference(runtime::Game& game, runtime::ObjectId id, const voxel::MaterialVolume& v) {
  Reference& r = references_[id.key()];
  if (r.version == v.indices.version() && !r.solid.empty()) return r;
  r.version = v.indices.version();
  r.solid.assign(v.indices.data().begin(), v.indices.data().end());
  for (auto& s : r.solid) s = s != 0 ? 1 : 0;
  if (settings_.images && game.renderer() != nullptr) {
    const octree::Octree tree = octree::build_octree(v.indices, octree::AlphaLut::solid8(), {});
    r.volume = std::make_unique<render::GpuVolume>(render::GpuVolume::from_material(v));
    r.octree = std::make_unique<render::GpuOctree>();
    r.octree->upload(tree);
  }
  return r;
}

ErrorPoint ErrorTracker::measure(runtime::Game& game, Open& o, const voxel::MaterialVolume& v) {
  ErrorPoint p;
  p.frames = static_cast<int>(o.points.size());
  p.ms = o.ms;
  const Reference& ref = reference(game, o.object, v);
  const auto shown = game.octrees().shown(o.object);
  if (shown && shown->dims == v.indices.dims()) {
    const auto drawn = octree::drawn_voxels(*shown);
    std::uint64_t wrong = 0;
    for (std::size_t i = 0; i < drawn.size(); ++i) wrong += drawn[i] != ref.solid[i] ? 1 : 0;
    p.octree_error = static_cast<double>(wrong) / static_cast<double>(drawn.size());
  } else {
    p.octree_error = 1.0;  // nothing (or another size) shown yet
  }
  p.alpha_mae = p.octree_error;  // solid voxels: alpha is 0 or 1, so the mean error is the misclassified share
  runtime::Renderer* r = game.renderer();
  const auto model = game.objects().model(o.object);
  const runtime::GpuObject* g = r != nullptr ? r->objects().find(o.object) : nullptr;
  if (settings_.images && r != nullptr && model && ref.volume) {
    r->lines().clear();
    auto draw = [&](std::span<const render::RenderObject> objects) {
      (void)r->draw(game.camera, objects);
      return r->read_image();
    };
    const render::Image background = draw({});
    const render::RenderObject reference_object{ref.volume.get(), ref.octree.get(), *model};
    const render::Image want = draw(std::span(&reference_object, 1));
    render::Image got = background;
    if (g != nullptr) {
      const render::RenderObject shown_object{&g->volume, &g->octree, *model, g->draw_level};
      got = draw(std::span(&shown_object, 1));
    }
    p.image_rmse = masked_rmse(got, want, background);
    p.psnr_db = p.image_rmse > 0.0 ? 20.0 * std::log10(255.0 / p.image_rmse) : 99.0;
  } else {
    p.psnr_db = 99.0;
  }
  return p;
}

void ErrorTracker::after_frame(runtime::Game& game, double frame_ms) {
  for (Open& o : open_) o.ms += frame_ms;
  auto close = [&](std::size_t i) {
    closed_at_zero_.push_back(!open_[i].points.empty() && at_zero(open_[i].points.back()));
    closed_.push_back(std::move(open_[i].points));
    open_.erase(open_.begin() + static_cast<std::ptrdiff_t>(i));
  };
  for (const runtime::ObjectEvent& e : game.frame_events()) {
    if (e.kind == runtime::ObjectEvent::Kind::Created) continue;
    for (std::size_t i = 0; i < open_.size(); ++i)
      if (open_[i].object == e.object) {
        close(i);  // a newer edit starts the object's next curve
        break;
      }
    if (e.kind == runtime::ObjectEvent::Kind::Destroyed) {
      references_.erase(e.object.key());
      continue;
    }
    const voxel::MaterialVolume* v = game.objects().volume(e.object);
    if (v == nullptr || v->indices.voxel_count() < settings_.min_voxels || open_.size() >= settings_.max_tracked) continue;
    open_.push_back({e.object, {}, 0.0});
  }
  for (std::size_t i = 0; i < open_.size();) {
    const voxel::MaterialVolume* v = game.objects().volume(open_[i].object);
    if (v == nullptr) {
      close(i);
      continue;
    }
    const ErrorPoint p = measure(game, open_[i], *v);
    open_[i].points.push_back(p);
    if (at_zero(p) || static_cast<int>(open_[i].points.size()) >= settings_.max_frames) {
      close(i);
      continue;
    }
    ++i;
  }
}

ErrorCurve ErrorTracker::curve(const std::string& strategy) const {
  ErrorCurve c;
  c.strategy = strategy;
  std::vector<const std::vector<ErrorPoint>*> all;
  std::vector<bool> zero_after;
  for (std::size_t i = 0; i < closed_.size(); ++i) {
    all.push_back(&closed_[i]);
    zero_after.push_back(closed_at_zero_[i]);
  }
  for (const Open& o : open_) {
    all.push_back(&o.points);
    zero_after.push_back(false);
  }
  c.deformations = all.size();
  std::size_t longest = 0;
  for (const auto* pts : all) longest = std::max(longest, pts->size());
  for (std::size_t f = 0; f < longest; ++f) {
    ErrorPoint mean;
    mean.frames = static_cast<int>(f);
    std::size_t n = 0, timed = 0;
    for (std::size_t i = 0; i < all.size(); ++i) {
      const auto& pts = *all[i];
      if (f < pts.size()) {
        const ErrorPoint& p = pts[f];
        mean.ms += p.ms;
        mean.image_rmse += p.image_rmse;
        mean.octree_error += p.octree_error;
        mean.alpha_mae += p.alpha_mae;
        mean.psnr_db += p.psnr_db;
        ++n;
        ++timed;
      } else if (zero_after[i]) {
        mean.psnr_db += 99.0;  // it reached zero and stays there
        ++n;
      }
    }
    if (n == 0) break;  // only curves cut short by a newer edit went on: nothing to average
    mean.image_rmse /= static_cast<double>(n);
    mean.octree_error /= static_cast<double>(n);
    mean.alpha_mae /= static_cast<double>(n);
    mean.psnr_db /= static_cast<double>(n);
    mean.ms = timed > 0 ? mean.ms / static_cast<double>(timed) : 0.0;
    c.points.push_back(mean);
  }
  return c;
}

}  // namespace rubble::replay
