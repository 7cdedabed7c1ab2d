#include "animate_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "cli_common.h"
#include "stsopt/figures.h"
#include "stsopt/io.h"

namespace stsopt::cli {
namespace {

namespace fs = std::filesystem;

// "960x540" into width and height; false when it is not two whole numbers joined by x.
bool ParseSize(const std::string& text, int* width, int* height) {
  int consumed = 0;
  return std::sscanf(text.c_str(), "%dx%d%n", width, height, &consumed) == 2 &&
         consumed == static_cast<int>(text.size());
}

// A sweep's folder holds no solution.json of its own: the first of its alpha-*/ folders that
// does, to name in the message; "" when there is none.
std::string FirstAlphaFolder(const std::string& directory) {
  std::error_code ignored;
  std::vector<std::string> folders;
  for (const fs::directory_entry& entry : fs::directory_iterator(directory, ignored)) {
    if (entry.is_directory(ignored) && entry.path().filename().string().rfind("alpha-", 0) == 0 &&
        fs::exists(SolutionJsonPath(entry.path().string()), ignored))
      folders.push_back(entry.path().string());
  }
  return folders.empty() ? "" : *std::min_element(folders.begin(), folders.end());
}

}  // namespace

CLI::App* AddAnimateCommand(CLI::App* app, AnimateArguments* args) {
  CLI::App* command = app->add_subcommand(
      "animate",
      "Draw the move in DIR/solution.json (a solve's folder, or a sweep's alpha-*/ folder) as "
      "an animated GIF with gnuplot: the stacks, the rail, the trolley, the rope, the "
      "container and the path so far, at frames spaced uniformly in time. At most " +
          std::to_string(kMaxAnimationFrames) +
          " frames: a longer move plays faster than --speed, and the output says so. Exits 2 "
          "on bad input, 5 when the GIF cannot be drawn or written.");
  command->add_option("directory", args->directory, "Folder holding solution.json")->required();
  command->add_option("--out", args->out, "The GIF to write (replaced atomically)")->required();
  command->add_option("--fps", args->fps,
                      "Frames per second of playback, 1..50 (GIF frame delays are whole "
                      "hundredths of a second)")
      ->capture_default_str();
  command->add_option("--speed", args->speed,
                      "Playback speed, 0.25..4: 2 shows a 40 s move in 20 s")
      ->capture_default_str();
  command->add_option("--size", args->size, "Width x height in pixels, each 200..4000")
      ->capture_default_str();
  command->add_flag("--quiet", args->quiet, "Print nothing on success");
  return command;
}

int RunAnimate(const AnimateArguments& args) {
  AnimationOptions options;
  options.fps = args.fps;
  options.speed = args.speed;
  if (!ParseSize(args.size, &options.width, &options.height))
    return Fail(kExitBadInput, "--size: '" + args.size + "' is not WIDTHxHEIGHT, e.g. 960x540");
  std::string error;
  if (!options.IsValid(&error)) return Fail(kExitBadInput, "--" + error);
  const fs::path out(args.out);
  if (out.extension() != ".gif")
    return Fail(kExitBadInput, "--out: '" + args.out + "' does not end in .gif");
  std::error_code ignored;
  if (fs::is_directory(out, ignored))
    return Fail(kExitBadInput, "--out: '" + args.out + "' is a folder");
  Solution solution;
  if (!ReadSolution(args.directory, &solution, &error)) {
    const std::string alpha_folder = FirstAlphaFolder(args.directory);
    if (!alpha_folder.empty())
      error += "; a sweep's folder: animate one of its alpha-*/ folders, e.g. " + alpha_folder;
    return Fail(kExitBadInput, error);
  }

  AnimationTiming timing;
  if (!DrawAnimation(args.out, solution, options, &timing, &error))
    return Fail(kExitOutputFailed, error);
  if (!args.quiet) {
    std::printf("stsopt animate: %s: %d frames at %d fps, %.2f s of playback for the %.2f s "
                "move (speed %.3g)\n",
                args.out.c_str(), timing.frames, 100 / timing.delay_centiseconds,
                (timing.frames - 1) * timing.delay_centiseconds / 100.0, solution.final_time,
                timing.speed);
    if (timing.capped)
      std::printf("stsopt animate: capped at %d frames, so it plays at speed %.3g rather than "
                  "%.3g\n", kMaxAnimationFrames, timing.speed, args.speed);
  }
  return kExitSolved;
}

}  // namespace stsopt::cli
