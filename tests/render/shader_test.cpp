// Shader sources: #include expansion with #line mapping, and compile errors that name the
// file, the line and the driver's message.

#include <gtest/gtest.h>

#include "render_support.hpp"
#include "rubble/core/file.hpp"
#include "rubble/render/shader_program.hpp"
#include "rubble/render/shader_source.hpp"
#include "test_support.hpp"

namespace rubble::test {
namespace {

TEST(ShaderSource, IncludesAreExpandedOnceWithDefinesAfterVersion) {
  const auto dir = scratch_dir("shader-include");
  ASSERT_TRUE(write_file_text(dir / "common.glsl", "float helper() { return 1.0; }\n").ok());
  ASSERT_TRUE(write_file_text(dir / "main.frag",
                              "#version 450 core\n#include \"common.glsl\"\n#include \"common.glsl\"\nvoid main() {}\n")
                  .ok());
  auto src = render::load_shader_source(dir / "main.frag", {"USE_OCTREE 1"});
  ASSERT_TRUE(src.ok()) << src.error().message;
  EXPECT_EQ(src->text.find("#version 450 core\n#define USE_OCTREE 1\n"), 0u);
  const auto first = src->text.find("float helper()");
  ASSERT_NE(first, std::string::npos);
  EXPECT_EQ(src->text.find("float helper()", first + 1), std::string::npos) << "included twice";
  ASSERT_EQ(src->files.size(), 2u);
  EXPECT_EQ(src->files[1], "common.glsl");
}

TEST(ShaderSource, MissingIncludeNamesFileAndLine) {
  const auto dir = scratch_dir("shader-missing");
  ASSERT_TRUE(write_file_text(dir / "main.frag", "#version 450 core\n\n#include \"nope.glsl\"\n").ok());
  auto src = render::load_shader_source(dir / "main.frag");
  ASSERT_FALSE(src.ok());
  EXPECT_NE(src.error().message.find("main.frag:3"), std::string::npos) << src.error().message;
}

TEST(ShaderSource, MapsMesaAndNvidiaLogsToFiles) {
  const std::vector<std::string> files = {"solid.frag", "ray_common.glsl"};
  EXPECT_EQ(render::map_shader_log("1:12(3): error: `x' undeclared\n", files),
            "ray_common.glsl:12: error: `x' undeclared\n");
  EXPECT_EQ(render::map_shader_log("0(7) : error C1008: undefined variable\n", files),
            "solid.frag:7: error C1008: undefined variable\n");
}

TEST(ShaderProgram, CompileErrorNamesIncludedFileLineAndDriverMessage) {
  gl();
  const auto dir = scratch_dir("shader-error");
  ASSERT_TRUE(write_file_text(dir / "bad.glsl", "// a helper\nfloat broken() { return undeclared_thing; }\n").ok());
  ASSERT_TRUE(write_file_text(dir / "bad.frag",
                              "#version 450 core\n#include \"bad.glsl\"\nout vec4 c;\nvoid main() { c = vec4(broken()); }\n")
                  .ok());
  auto p = render::ShaderProgram::build((render::shader_dir() / "proxy_box.vert").string(), (dir / "bad.frag").string());
  ASSERT_FALSE(p.ok());
  const std::string& m = p.error().message;
  EXPECT_NE(m.find("bad.glsl:2:"), std::string::npos) << m;
  EXPECT_NE(m.find("undeclared_thing"), std::string::npos) << m;
}

TEST(ShaderProgram, EveryRayCasterVariantBuilds) {
  for (auto mode : {render::RenderMode::Solid, render::RenderMode::Volume, render::RenderMode::Isosurface})
    for (auto traversal : {render::Traversal::BruteForce, render::Traversal::Octree}) {
      auto ok = caster().prepare(mode, traversal);
      EXPECT_TRUE(ok.ok()) << render::render_mode_name(mode) << "/" << render::traversal_name(traversal) << ": "
                           << (ok ? "" : ok.error().message);
    }
  // The frozen baseline of bench render (solid only).
  auto v1 = caster().prepare(render::RenderMode::Solid, render::Traversal::OctreeV1);
  EXPECT_TRUE(v1.ok()) << (v1 ? "" : v1.error().message);
}

TEST(GlContext, ReportsRendererAndTimingMethod) {
  EXPECT_FALSE(gl().renderer().empty());
  EXPECT_NE(gl().version().find("4.5"), std::string::npos) << gl().version();
}

}  // namespace
}  // namespace rubble::test
