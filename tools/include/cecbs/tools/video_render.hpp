#pragma once
// A video of a plan (`--video FILE.mp4|FILE.gif`): frames drawn with cairo and
// encoded by the ffmpeg program, run as a child process that reads raw frames
// on its standard input (no shell: its arguments are passed as they are).
//
// Each frame shows the bounds, the obstacles, every agent's path (its colour,
// agent_colour and agent_dash of svg_render.hpp), its goal as a dashed outline,
// its start and goal markers (a square and a cross, as in the SVG), and its
// body at the frame's time -- a disk, or a polygon turned to its heading --
// positioned as Trajectory::position_at and heading_at say, with its name
// beside it and a dashed ring round it while it stands still; with
// AtGoal::Vanish an arrived body is no longer drawn. A line above the map gives
// the title (RenderOptions::title, as in the SVG) and the time shown; a legend
// of the marks and a scale bar sit below it. RenderOptions::show_names,
// show_markers, show_waits, show_legend and show_scale_bar drop each. The map
// spans RenderOptions::scale_px pixels along its longer side.
//
// Time: frame i of n shows t = T i / (n - 1), where T is the latest schedule
// time, so the first frame is the start and the last the end of the plan;
// n = max(2, round(duration * fps)).
//
// MP4 is H.264 (yuv420p, what every player reads); GIF uses a palette made
// from the frames. The file is encoded into a private temporary folder, then
// written to `path` with write_file_atomically (cecbs/formats/atomic_write.hpp),
// by the same rules as every other output.

#include <cstddef>
#include <optional>
#include <string>

#include "cecbs/core/scenario.hpp"
#include "cecbs/core/solution.hpp"
#include "cecbs/tools/svg_render.hpp"

namespace cecbs::tools {

struct VideoOptions {
  // Frames per second of video [1/s], in [1, 60]. Default 25: smooth motion at
  // a few kilobytes a frame.
  double fps = 25.0;
  // Length of the video [s], in (0, 600]. Unset: the plan at real time (one
  // time unit a second), clamped to [1, 30] s so that a long plan still gives
  // a short file and a very short one can still be seen.
  std::optional<double> duration;
  // Draw a progress bar on stderr while encoding (the commands set it when
  // stderr is a terminal and --quiet is not given).
  bool progress = false;

  // Throws std::invalid_argument naming the bad value.
  void validate() const;
};

// True when this build can draw frames (cairo was found when it was configured).
bool video_supported();

// Throws std::invalid_argument, before any work, when `path` cannot be written
// as a video: its extension is not .mp4 or .gif (case-insensitive), this build
// has no cairo, or no `ffmpeg` program is on PATH. The messages say which.
void check_video_output(const std::string& path);

// The length [s] and frame count of the video of `solution` under `options`.
double video_duration(const Solution& solution, const VideoOptions& options);
std::size_t video_frame_count(const Solution& solution, const VideoOptions& options);

// Writes the video. Throws std::invalid_argument for bad options, a plan for
// another scenario (plan_mismatch of svg_render.hpp), or a path
// check_video_output refuses, std::runtime_error if ffmpeg fails (with its exit
// status; its own messages go to stderr) or the file cannot be written, and
// what render_svg throws for a malformed plan.
void write_video(const std::string& path, const Scenario& scenario, const Solution& solution,
                 const RenderOptions& render, const VideoOptions& options);

}  // namespace cecbs::tools
