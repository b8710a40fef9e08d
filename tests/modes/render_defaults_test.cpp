// `rubble render` with no --mode, --iso or --tf: the mode follows the file type and the iso
// value and transfer-function window follow the values the data holds, so a 16-bit scan whose
// values span 0..4000 shows something at once (it used to be black: iso at 32767, window
// 0..65535).

#include <gtest/gtest.h>


#include "ball_volume.hpp"
#include "image_checks.hpp"
#include "rubble/core/file.hpp"
#include "run_rubble.hpp"
#include "test_support.hpp"

namespace rubble {
namespace {

std::string q(const std::filesystem::path& p) { return test::shell_quoted(p); }


TEST(RenderDefaults, A16BitScanSpanning0To4000ShowsWithTheDefaults) {
  const auto dir = test::scratch_dir("render-defaults16");
  const std::string file = q(test::write_ball16(dir)) + " --dims 32 32 32 --bits 16 --size 64x48";
  // No --mode: a .raw is drawn in volume mode.
  const CommandRun volume = run_headless("render " + file + " --out " + q(dir / "volume.png"));
  ASSERT_EQ(volume.exit_code, 0) << volume.output;
  EXPECT_TRUE(has(volume, "in volume mode")) << volume.output;
  EXPECT_TRUE(has(volume, "values 0..4000: iso 2000, transfer function over that range")) << volume.output;
  EXPECT_GT(test::drawn_fraction(dir / "volume.png"), 0.05) << volume.output;
  // Iso mode with the default iso value (the middle of 0..4000) draws the ball's surface.
  const CommandRun iso = run_headless("render " + file + " --mode iso --out " + q(dir / "iso.png"));
  ASSERT_EQ(iso.exit_code, 0) << iso.output;
  EXPECT_GT(test::drawn_fraction(dir / "iso.png"), 0.02) << iso.output;
  std::filesystem::remove_all(dir);
}

TEST(RenderDefaults, TheModeFollowsTheFileType) {
  const auto dir = test::scratch_dir("render-defaults-mode");
  const CommandRun vox = run_headless("render " + q(test::testdata_dir() / "vox" / "teapot.vox") +
                                      " --size 64x48 --out " + q(dir / "vox.png"));
  ASSERT_EQ(vox.exit_code, 0) << vox.output;
  EXPECT_TRUE(has(vox, "in solid mode")) << vox.output;
  EXPECT_GT(test::drawn_fraction(dir / "vox.png"), 0.05) << vox.output;
  const CommandRun brain = run_headless("render " + q(test::testdata_dir() / "raw" / "mni152_gm_197x233x189_u8.raw.gz") +
                                        " --size 64x48 --out " + q(dir / "brain.png"));
  ASSERT_EQ(brain.exit_code, 0) << brain.output;
  EXPECT_TRUE(has(brain, "in volume mode")) << brain.output;
  EXPECT_GT(test::drawn_fraction(dir / "brain.png"), 0.05) << brain.output;
  // An explicit mode the file cannot show is still refused, naming the way out.
  const CommandRun solid = run_headless("render " + q(test::testdata_dir() / "raw" / "mni152_gm_197x233x189_u8.raw.gz") +
                                        " --mode solid --out /dev/null");
  EXPECT_EQ(solid.exit_code, 1) << solid.output;
  EXPECT_TRUE(has(solid, "use --mode volume or iso")) << solid.output;
  std::filesystem::remove_all(dir);
}

// The CPU ray caster draws volume and iso modes too, matching the GPU's image (same sampling
// and shading), so the study's CPU/GPU comparison holds in every mode.
TEST(RenderDefaults, TheCpuRayCasterDrawsVolumeAndIsoLikeTheGpu) {
  const auto dir = test::scratch_dir("render-cpu-scalar");
  const std::string file = q(test::write_ball16(dir)) + " --dims 32 32 32 --bits 16 --size 96x72";
  for (const char* mode : {"volume", "iso"}) {
    const std::string m(mode);
    const CommandRun gpu = run_headless("render " + file + " --mode " + m + " --out " + q(dir / (m + "-gpu.png")));
    ASSERT_EQ(gpu.exit_code, 0) << gpu.output;
    const CommandRun cpu = run_headless("render " + file + " --mode " + m + " --renderer cpu --out " + q(dir / (m + "-cpu.png")));
    ASSERT_EQ(cpu.exit_code, 0) << cpu.output;
    EXPECT_TRUE(has(cpu, "CPU wall time")) << cpu.output;
    auto a = render::read_png(dir / (m + "-gpu.png"));
    auto b = render::read_png(dir / (m + "-cpu.png"));
    ASSERT_TRUE(a && b);
    EXPECT_GT(test::drawn_fraction(b.value()), 0.02) << m;
    const render::ImageDifference d = render::compare_images(a.value(), b.value());
    EXPECT_LT(d.rmse, 6.0) << m;
    EXPECT_LT(d.differing_fraction, 0.02) << m;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rubble
