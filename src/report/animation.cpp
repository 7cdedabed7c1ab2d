// The animated GIF of one move (`stsopt animate`): one gnuplot script, its data inline, one
// `plot` per frame on gnuplot's "gif animate" terminal, drawn in a temporary folder and then
// written into place atomically.
#include <stdlib.h>  // mkdtemp

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <system_error>

#include "report/gnuplot_figure.h"
#include "stsopt/figures.h"
#include "stsopt/io.h"
#include "util/format.h"
#include "util/run_process.h"

namespace stsopt {
namespace {

namespace fs = std::filesystem;
using util::Format;

bool Fail(std::string* error, const std::string& message) {
  if (error != nullptr) *error = message;
  return false;
}

// What the scene spans, in m: x left to right, heights above the ground.
struct Scene {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  double trolley_width = 0, trolley_height = 0, point_radius = 0;
};

double TrolleyX(const CraneState& s) { return s.x_p - s.l * std::sin(s.theta); }

Scene SceneFor(const Solution& solution) {
  const Scenario& scenario = solution.scenario;
  const double h = scenario.rail_height;
  const double half_width = scenario.container ? scenario.container->width / 2 : 0.0;
  double lo = std::min(scenario.start.x, scenario.end.x);
  double hi = std::max(scenario.start.x, scenario.end.x);
  for (const TrajectoryPoint& p : solution.trajectory) {
    const double x_t = p.x_p - p.l * std::sin(p.theta);
    lo = std::min({lo, p.x_p - half_width, x_t});
    hi = std::max({hi, p.x_p + half_width, x_t});
  }
  Scene scene;
  const double span = std::max(hi - lo, h);
  scene.trolley_width = std::max(0.05 * span, 1.2 * 2 * half_width);
  scene.trolley_height = 0.03 * span;
  scene.point_radius = 0.012 * span;
  const double margin = 0.05 * span + scene.trolley_width / 2;
  scene.x_min = lo - margin;
  scene.x_max = hi + margin;
  scene.y_min = -0.03 * span;
  scene.y_max = h + scene.trolley_height + 0.05 * span;
  return scene;
}

// The fixed part: terminal, axes, the stacks, their footprint, the ground, the rail and the
// path's data.
std::string ScenePreamble(const Solution& solution, const Scene& scene,
                          const AnimationOptions& options, const AnimationTiming& timing,
                          const std::string& output) {
  const Scenario& scenario = solution.scenario;
  const double h = scenario.rail_height;
  std::string text = Format(
      "# stsopt animate: %s, alpha %s, %d frames\n"
      "set terminal gif animate optimize delay %d loop 0 size %d,%d font \"DejaVu Sans,11\"\n"
      "set output \"%s\"\n"
      "set encoding utf8\n"
      "set grid lc rgb \"#e0e0e0\"\n"
      "set xrange [%.10g:%.10g]\nset yrange [%.10g:%.10g]\n"
      "set xlabel \"position x [m]\"\nset ylabel \"height above ground h - y [m]\"\n"
      "set key below nobox samplen 2\n",
      scenario.name.c_str(), AlphaLabel(scenario.alpha).c_str(), timing.frames,
      timing.delay_centiseconds, options.width, options.height, output.c_str(), scene.x_min,
      scene.x_max, scene.y_min, scene.y_max);
  int id = 1;
  for (const Stack& stack : scenario.stacks) {
    text += Format("set object %d rectangle from %.10g,0 to %.10g,%.10g fillcolor rgb "
                   "\"#c9c9c9\" fillstyle solid 1.0 border lc rgb \"#7a7a7a\" behind\n",
                   id++, stack.from, stack.to, stack.height);
  }
  text += Format("set arrow 1 from %.10g,0 to %.10g,0 nohead lw 3 lc rgb \"#6b4f2a\" back\n",
                 scene.x_min, scene.x_max);
  text += Format("set arrow 2 from %.10g,%.10g to %.10g,%.10g nohead lw 4 lc rgb \"#333333\" "
                 "back\n", scene.x_min, h, scene.x_max, h);
  std::vector<std::array<double, 2>> path;
  for (const TrajectoryPoint& p : solution.trajectory) path.push_back({p.x_p, h - p.y_p});
  text += report::DataBlock("path", path);
  if (scenario.container) {
    // The step profile the payload point has to clear, every stack widened by w/2: one line,
    // down to the ground only where the widened stacks leave a gap.
    std::vector<std::array<double, 2>> steps{{scene.x_min, 0}};
    for (const Stack& stack : scenario.FootprintStacks()) {
      if (stack.from > steps.back()[0]) {
        steps.push_back({steps.back()[0], 0});
        steps.push_back({stack.from, 0});
      }
      steps.push_back({stack.from, stack.height});
      steps.push_back({stack.to, stack.height});
    }
    steps.push_back({steps.back()[0], 0});
    steps.push_back({scene.x_max, 0});
    text += report::DataBlock("footprint", steps);
  }
  return text;
}

// One frame: the trolley, the rope, the payload, the path up to it and the title.
std::string Frame(const Solution& solution, const Scene& scene, const CraneState& state,
                  size_t last_point, bool footprint) {
  const Scenario& scenario = solution.scenario;
  const double h = scenario.rail_height;
  const double x_t = TrolleyX(state);
  const double y = h - state.y_p;
  std::string text = Format("set title \"%s, alpha = %s: t = %.2f s of %.2f s\"\n",
                            scenario.name.c_str(), AlphaLabel(scenario.alpha).c_str(), state.t,
                            solution.final_time);
  text += Format("set object 900 rectangle from %.10g,%.10g to %.10g,%.10g fillcolor rgb "
                 "\"#0072B2\" fillstyle solid 1.0 border lc rgb \"#003f63\" front\n",
                 x_t - scene.trolley_width / 2, h, x_t + scene.trolley_width / 2,
                 h + scene.trolley_height);
  text += Format("set arrow 900 from %.10g,%.10g to %.10g,%.10g nohead lw 1.5 lc rgb "
                 "\"#000000\" back\n", x_t, h, state.x_p, y);
  if (scenario.container) {
    const double w = scenario.container->width / 2;
    text += Format("set object 901 rectangle from %.10g,%.10g to %.10g,%.10g fillcolor rgb "
                   "\"#E69F00\" fillstyle solid 0.85 border lc rgb \"#7a5200\" front\n",
                   state.x_p - w, y, state.x_p + w, y + scenario.container->height);
  } else {
    text += Format("set object 901 circle at %.10g,%.10g size %.10g fillcolor rgb \"#E69F00\" "
                   "fillstyle solid 1.0 border lc rgb \"#7a5200\" front\n",
                   state.x_p, y, scene.point_radius);
  }
  // The path between the last trajectory point passed and the payload now.
  const TrajectoryPoint& passed = solution.trajectory[last_point];
  if (passed.t < state.t) {
    text += Format("set arrow 901 from %.10g,%.10g to %.10g,%.10g nohead lw 2 lc rgb "
                   "\"#009E73\" back\n", passed.x_p, h - passed.y_p, state.x_p, y);
  } else {
    text += "unset arrow 901\n";
  }
  text += Format("plot $path every ::0::%zu using 1:2 with lines lw 2 lc rgb \"#009E73\" "
                 "title \"payload path so far\"",
                 last_point);
  if (footprint)
    text += ", \\\n     $footprint using 1:2 with lines lw 1.5 dt 2 lc rgb \"#D55E00\" "
            "title \"stacks widened by the container\"";
  return text + "\n";
}

// gnuplot's gif terminal reports "<n> frames in animation sequence" on standard error; any
// other line there is a warning, and fails the animation as it fails a figure.
std::string Warnings(const std::string& error_output) {
  static const std::regex frames_line("^[0-9]+ frames in animation sequence$");
  std::istringstream lines(error_output);
  std::string warnings;
  for (std::string line; std::getline(lines, line);)
    if (!line.empty() && !std::regex_match(line, frames_line)) warnings += line + "\n";
  return warnings;
}

// The index of the last trajectory point at or before t.
size_t LastPointAtOrBefore(const std::vector<TrajectoryPoint>& trajectory, double t) {
  const auto after = std::upper_bound(
      trajectory.begin(), trajectory.end(), t,
      [](double time, const TrajectoryPoint& p) { return time < p.t; });
  return after == trajectory.begin() ? 0 : static_cast<size_t>(after - trajectory.begin()) - 1;
}

}  // namespace

bool AnimationOptions::IsValid(std::string* error) const {
  if (fps < 1 || fps > 50) return Fail(error, Format("fps: %d is not in 1..50", fps));
  if (!(speed >= 0.25 && speed <= 4.0))
    return Fail(error, "speed: " + util::ExactNumber(speed) + " is not in 0.25..4");
  if (width < 200 || width > 4000 || height < 200 || height > 4000)
    return Fail(error, Format("size: %dx%d is not within 200..4000 pixels each way", width,
                              height));
  if (gnuplot.empty()) return Fail(error, "gnuplot: the program name is empty");
  return true;
}

AnimationTiming AnimationTimingFor(double duration, const AnimationOptions& options) {
  AnimationTiming timing;
  timing.delay_centiseconds = static_cast<int>(std::lround(100.0 / options.fps));
  const double frame_seconds = timing.delay_centiseconds / 100.0;  // of playback
  // Both ends are frames; the steps between them as close to the speed asked as a whole count
  // allows.
  const double steps = std::max(1.0, std::round(duration / (options.speed * frame_seconds)));
  timing.capped = steps + 1 > kMaxAnimationFrames;
  timing.frames = timing.capped ? kMaxAnimationFrames : static_cast<int>(steps) + 1;
  timing.speed = duration / ((timing.frames - 1) * frame_seconds);
  return timing;
}

CraneState StateAtTime(const std::vector<TrajectoryPoint>& trajectory, double t) {
  CraneState state;
  if (trajectory.empty()) return state;
  const size_t i = LastPointAtOrBefore(trajectory, t);
  const TrajectoryPoint& a = trajectory[i];
  const bool at_point = i + 1 == trajectory.size() || t <= a.t;
  const TrajectoryPoint& b = at_point ? a : trajectory[i + 1];
  // (1 - w) a + w b: exactly a at w = 0, exactly b at w = 1.
  const double w = at_point || b.t <= a.t ? 0.0 : (t - a.t) / (b.t - a.t);
  const auto mix = [w](double from, double to) { return (1 - w) * from + w * to; };
  state.t = at_point ? a.t : t;
  state.x_p = mix(a.x_p, b.x_p);
  state.dx_p = mix(a.dx_p, b.dx_p);
  state.y_p = mix(a.y_p, b.y_p);
  state.dy_p = mix(a.dy_p, b.dy_p);
  state.l = mix(a.l, b.l);
  state.dl = mix(a.dl, b.dl);
  state.theta = mix(a.theta, b.theta);
  state.dtheta = mix(a.dtheta, b.dtheta);
  return state;
}

bool DrawAnimation(const std::string& path, const Solution& solution,
                   const AnimationOptions& options, AnimationTiming* timing,
                   std::string* error) {
  if (!options.IsValid(error)) return false;
  if (solution.trajectory.size() < 2) return Fail(error, "the solution has no trajectory");
  const AnimationTiming frames = AnimationTimingFor(solution.final_time, options);
  const Scene scene = SceneFor(solution);

  std::string script = ScenePreamble(solution, scene, options, frames, "animation.gif");
  for (int i = 0; i < frames.frames; ++i) {
    // The last frame at the final time itself, not at a rounding of it.
    const double t = i + 1 == frames.frames
                         ? solution.trajectory.back().t
                         : solution.final_time * i / (frames.frames - 1);
    const CraneState state = StateAtTime(solution.trajectory, t);
    script += Frame(solution, scene, state, LastPointAtOrBefore(solution.trajectory, t),
                    solution.scenario.container.has_value());
  }

  std::string pattern = (fs::temp_directory_path() / "stsopt-animate-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr)
    return Fail(error, "cannot create a temporary folder for the animation in " +
                           fs::temp_directory_path().string());
  const fs::path work = pattern;
  struct RemoveOnExit {
    fs::path folder;
    ~RemoveOnExit() {
      std::error_code ignored;
      fs::remove_all(folder, ignored);
    }
  } cleanup{work};
  {
    std::ofstream out(work / "animation.gp", std::ios::binary);
    out << script;
    if (!out.flush()) return Fail(error, "cannot write " + (work / "animation.gp").string());
  }
  const util::ProcessResult run =
      util::RunProcess({options.gnuplot, "animation.gp"}, work.string());
  const std::string warnings = Warnings(run.error_output);
  if (!run.started || run.exit_code != 0 || !warnings.empty())
    return Fail(error, Format("gnuplot failed on the animation (exit code %d): %s",
                              run.exit_code, (run.started ? warnings : run.error_output).c_str()));
  std::ifstream gif(work / "animation.gif", std::ios::binary);
  std::ostringstream bytes;
  bytes << gif.rdbuf();
  if (!gif || bytes.str().empty()) return Fail(error, "gnuplot wrote no animation");
  const fs::path target(path);
  if (target.has_parent_path() &&
      !CreateOutputDirectory(target.parent_path().string(), error))
    return false;
  if (!WriteFileAtomically(path, bytes.str(), error)) return false;
  if (timing != nullptr) *timing = frames;
  return true;
}

}  // namespace stsopt
