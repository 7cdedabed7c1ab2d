// `stsopt animate`: the frame times and their interpolated states, and the GIF itself, read
// back by a parse of its bytes of our own (its logical screen and its image descriptors), not
// by what gnuplot says it wrote.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_harness.h"
#include "stsopt/figures.h"

namespace stsopt::testing {
namespace {

// A GIF's logical screen size and its frames, from the block structure of GIF89a: the header,
// the logical screen descriptor (with its global colour table), then extension blocks (0x21)
// and images (0x2C) up to the trailer (0x3B), each made of length-prefixed sub-blocks.
struct GifLayout {
  bool valid = false;
  int width = 0, height = 0;
  int images = 0, graphic_controls = 0;
};

GifLayout ParseGif(const std::string& bytes) {
  GifLayout gif;
  const auto byte = [&](size_t i) { return static_cast<uint8_t>(bytes.at(i)); };
  const auto word = [&](size_t i) { return byte(i) | (byte(i + 1) << 8); };
  try {
    if (bytes.compare(0, 6, "GIF89a") != 0) return gif;
    gif.width = word(6);
    gif.height = word(8);
    size_t at = 13;
    if (byte(10) & 0x80) at += 3u * (1u << ((byte(10) & 0x07) + 1));
    const auto skip_sub_blocks = [&](size_t i) {
      while (byte(i) != 0) i += 1 + byte(i);
      return i + 1;
    };
    for (;;) {
      const uint8_t kind = byte(at);
      if (kind == 0x3B) break;
      if (kind == 0x21) {
        if (byte(at + 1) == 0xF9) ++gif.graphic_controls;
        at = skip_sub_blocks(at + 2);
      } else if (kind == 0x2C) {
        ++gif.images;
        const uint8_t flags = byte(at + 9);
        at += 10;
        if (flags & 0x80) at += 3u * (1u << ((flags & 0x07) + 1));
        at = skip_sub_blocks(at + 1);  // after the LZW minimum code size
      } else {
        return gif;
      }
    }
    gif.valid = true;
  } catch (const std::out_of_range&) {
    gif.valid = false;
  }
  return gif;
}

TrajectoryPoint Point(double t, double x_p, double y_p, double l, double theta) {
  TrajectoryPoint p;
  p.t = t;
  p.x_p = x_p;
  p.y_p = y_p;
  p.l = l;
  p.theta = theta;
  p.dx_p = 2 * x_p;
  p.dy_p = -y_p;
  p.dl = l + 1;
  p.dtheta = theta - 1;
  return p;
}

TEST(AnimationFrames, AtATrajectoryPointTheStateIsThatPointsAndBetweenItIsLinearInTime) {
  const std::vector<TrajectoryPoint> trajectory{Point(0.0, 0.1, 0.3, 0.35, 0.0),
                                                Point(0.37, 0.23, 0.21, 0.3, -0.02),
                                                Point(1.1, 0.71, 0.24, 0.31, 0.03)};
  for (const TrajectoryPoint& p : trajectory) {
    const CraneState s = StateAtTime(trajectory, p.t);
    EXPECT_EQ(s.t, p.t);
    EXPECT_EQ(s.x_p, p.x_p);
    EXPECT_EQ(s.y_p, p.y_p);
    EXPECT_EQ(s.l, p.l);
    EXPECT_EQ(s.theta, p.theta);
    EXPECT_EQ(s.dx_p, p.dx_p);
    EXPECT_EQ(s.dy_p, p.dy_p);
    EXPECT_EQ(s.dl, p.dl);
    EXPECT_EQ(s.dtheta, p.dtheta);
  }
  // A third of the way from the second point to the third: the values computed by hand.
  const double t = 0.37 + (1.1 - 0.37) / 3;
  const CraneState s = StateAtTime(trajectory, t);
  EXPECT_DOUBLE_EQ(s.t, t);
  EXPECT_NEAR(s.x_p, 0.23 + (0.71 - 0.23) / 3, 1e-15);
  EXPECT_NEAR(s.y_p, 0.21 + (0.24 - 0.21) / 3, 1e-15);
  EXPECT_NEAR(s.l, 0.3 + (0.31 - 0.3) / 3, 1e-15);
  EXPECT_NEAR(s.theta, -0.02 + (0.03 + 0.02) / 3, 1e-15);
  EXPECT_NEAR(s.dx_p, 0.46 + (1.42 - 0.46) / 3, 1e-15);
  EXPECT_NEAR(s.dtheta, -1.02 + (-0.97 + 1.02) / 3, 1e-15);
  // Outside the trajectory's times: its ends.
  EXPECT_EQ(StateAtTime(trajectory, -1.0).x_p, 0.1);
  EXPECT_EQ(StateAtTime(trajectory, 5.0).x_p, 0.71);
}

TEST(AnimationFrames, TheFrameCountFollowsFpsAndSpeedUpToTheCap) {
  AnimationOptions options;  // 20 fps: 0.05 s of playback per frame
  AnimationTiming timing = AnimationTimingFor(2.95, options);
  EXPECT_EQ(timing.delay_centiseconds, 5);
  EXPECT_EQ(timing.frames, 60);  // 2.95 s / 0.05 s = 59 steps, both ends drawn
  EXPECT_NEAR(timing.speed, 1.0, 1e-12);
  EXPECT_FALSE(timing.capped);

  options.speed = 0.5;
  timing = AnimationTimingFor(2.95, options);
  EXPECT_EQ(timing.frames, 119);
  EXPECT_NEAR(timing.speed, 0.5, 1e-12);

  // A 45 s crane move at speed 1 would take 901 frames: capped, it plays at 45 / (599 * 0.05).
  options.speed = 1.0;
  timing = AnimationTimingFor(45.0, options);
  EXPECT_TRUE(timing.capped);
  EXPECT_EQ(timing.frames, kMaxAnimationFrames);
  EXPECT_NEAR(timing.speed, 45.0 / (599 * 0.05), 1e-12);

  options.fps = 30;  // a 3.33 cs delay is not a GIF's: 3 cs, i.e. 33.3 fps
  timing = AnimationTimingFor(3.0, options);
  EXPECT_EQ(timing.delay_centiseconds, 3);
  EXPECT_EQ(timing.frames, 101);
}

class AnimateCli : public CliTest {
 protected:
  // The paper at N = 20 into root/solve (outside the working folder, so that bad input can be
  // seen to write nothing there); its final time.
  double SolvePaper() {
    const Result solve = Run({"solve", "paper", "--phases", "spatial", "--intervals", "20",
                              "--no-figures", "--no-verify", "--quiet", "--out", Solved()});
    EXPECT_EQ(solve.exit_code, 0) << solve.err;
    Solution solution;
    std::string error;
    EXPECT_TRUE(ReadSolution(Solved(), &solution, &error)) << error;
    return solution.final_time;
  }
  std::string Solved() const { return (root_ / "solve").string(); }
};

TEST_F(AnimateCli, TheGifHasTheSizeAskedForAndOneFramePerSampledTime) {
  const double final_time = SolvePaper();
  ASSERT_GT(final_time, 0.5);
  const std::string gif_path = (work_ / "slides" / "move.gif").string();
  const Result result =
      Run({"animate", Solved(), "--out", gif_path, "--size", "640x360", "--fps", "25"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string bytes = ReadFile(gif_path);
  ASSERT_EQ(bytes.compare(0, 6, "GIF89a"), 0);
  const GifLayout gif = ParseGif(bytes);
  ASSERT_TRUE(gif.valid);
  EXPECT_EQ(gif.width, 640);
  EXPECT_EQ(gif.height, 360);
  // 25 fps: a frame every 0.04 s of the move at speed 1, both ends drawn.
  const int frames = static_cast<int>(std::lround(final_time / 0.04)) + 1;
  EXPECT_EQ(gif.images, frames);
  EXPECT_EQ(gif.graphic_controls, frames);
  EXPECT_NE(result.out.find(std::to_string(frames) + " frames at 25 fps"), std::string::npos)
      << result.out;
  // Only the GIF is left behind: no temporary file beside it.
  EXPECT_EQ(FilesWritten(), std::vector<std::string>{"slides/move.gif"});

  // Speed 2 halves the frames.
  const Result faster = Run({"animate", Solved(), "--out", gif_path, "--speed", "2", "--quiet"});
  ASSERT_EQ(faster.exit_code, 0) << faster.err;
  EXPECT_EQ(faster.out, "");
  EXPECT_EQ(ParseGif(ReadFile(gif_path)).images,
            static_cast<int>(std::lround(final_time / (2 * 0.05))) + 1);
}

TEST_F(AnimateCli, BadInputExitsTwoNamingTheOptionAndWritesNothing) {
  SolvePaper();
  const std::string gif = (work_ / "move.gif").string();
  fs::create_directory(root_ / "empty");
  ExpectBadInput(Run({"animate", (root_ / "empty").string(), "--out", gif}), {"solution.json"},
                 work_);
  ExpectBadInput(Run({"animate", Solved(), "--out", gif, "--fps", "0"}), {"--fps"}, work_);
  ExpectBadInput(Run({"animate", Solved(), "--out", gif, "--speed", "10"}), {"--speed"}, work_);
  ExpectBadInput(Run({"animate", Solved(), "--out", gif, "--size", "640by360"}), {"--size"},
                 work_);
  ExpectBadInput(Run({"animate", Solved(), "--out", (work_ / "move.png").string()}), {"--out"},
                 work_);
  ExpectBadInput(Run({"animate", Solved()}), {"--out"}, work_);
}

TEST_F(AnimateCli, ASweepsAlphaFolderAnimatesAndTheSweepsOwnFolderNamesOne) {
  const std::string sweep = (root_ / "sweep").string();
  const Result pareto = Run({"pareto", "paper", "--phases", "spatial", "--intervals", "20",
                             "--alphas", "0.3", "--no-figures", "--no-verify", "--out", sweep});
  ASSERT_EQ(pareto.exit_code, 0) << pareto.err;
  const std::string alpha_folder = sweep + "/alpha-0.30";
  Solution solution;
  std::string error;
  ASSERT_TRUE(ReadSolution(alpha_folder, &solution, &error)) << error;
  const std::string gif = (work_ / "move.gif").string();
  ExpectBadInput(Run({"animate", sweep, "--out", gif}), {"alpha-*/", alpha_folder}, work_);

  const Result result = Run({"animate", alpha_folder, "--out", gif, "--quiet"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const GifLayout layout = ParseGif(ReadFile(gif));
  ASSERT_TRUE(layout.valid);
  EXPECT_EQ(layout.width, 960);  // the default size
  EXPECT_EQ(layout.height, 540);
  EXPECT_EQ(layout.images, static_cast<int>(std::lround(solution.final_time / 0.05)) + 1);
}

}  // namespace
}  // namespace stsopt::testing
