# rubble::ui: Dear ImGui glue (Debian's libimgui 1.86 with its SDL2 and OpenGL3 back-ends) and
# the game's reusable panels: frame costs against the budget, message screens, the viewer's
# octree and rendering panels.
find_package(SDL2 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

rubble_add_module(ui
  SOURCES imgui_layer.cpp frame_costs_panel.cpp message_screen.cpp widget_rects.cpp octree_panel.cpp
          render_panel.cpp background_drag.cpp transfer_function_panel.cpp animation_panel.cpp
  DEPENDS rubble::core rubble::render
  PRIVATE_DEPENDS PkgConfig::IMGUI SDL2::SDL2 ${CMAKE_DL_LIBS})
target_include_directories(rubble_ui SYSTEM PRIVATE ${SDL2_INCLUDE_DIRS} ${RUBBLE_IMGUI_INCLUDE_DIR})
