#pragma once
// `rubble view`'s window: one volume ray cast from its octree, the octree panel (generate,
// depth, threshold, builder, wire-frames of a level, the build readout) and the rendering panel
// (solid / volume / iso, iso value, clip percentage along x, rotation). A left drag on the
// volume rotates it; Esc quits. "Save .rbo" writes the panel's octree to out/octree.rbo and
// "Load .rbo" reads it back. With several frames (a .raw sequence or an animated .vox), the
// Animation panel plays, pauses and steps them (view_animation.hpp). With an input script it
// plays the script, writes its screenshots under `out` and, at the end, the viewer's state as
// view_state.json.

#include <optional>
#include <string>
#include <vector>

#include "cli/input_script.hpp"
#include "modes/view_octree.hpp"
#include "scenes/volume_files.hpp"

namespace rubble::modes {

struct ViewSetup {
  std::string file;
  scenes::LoadedVolume volume;
  voxel::TransferFunction tf;
  double iso = 0.0;                      // data units
  std::uint32_t value_min = 0, value_max = 255;
  std::string mode;                      // solid, volume, iso
  int depth = -1;                        // -1: the volume's full depth
  std::string builder = "rubble";
  std::string octree_file;               // start with this saved octree as the panel's (.rbo)
  std::optional<PanelOctree> octree_only;  // --octree without FILE: the tree, `volume` its voxels
  // An animation (more than one frame): `volume` is frames[0]; the Animation panel plays them.
  std::vector<scenes::LoadedVolume> animation;
  float fps = 8.0f;
  std::string frame_octrees;             // start with the frames' octrees from this folder
  int width = 800, height = 500;
  std::optional<cli::InputScript> script;
  int frames = -1;                       // -1: until the window closes
  std::string out = "out/view";
  std::string tf_dir = "assets/tf";      // where the editor saves and loads NAME.json
};

int run_view_window(ViewSetup setup);

}  // namespace rubble::modes
