#include "video_options.hpp"

#include <unistd.h>

#include "option_checks.hpp"

namespace cecbs::tools {

VideoOptions VideoRequest::resolved(bool quiet) const {
  VideoOptions out = options;
  if (duration_option && duration_option->count() > 0) out.duration = duration_s;
  out.progress = !quiet && ::isatty(STDERR_FILENO) == 1;
  return out;
}

void add_video_options(CLI::App& sub, VideoRequest& video) {
  sub.add_option("--video", video.path, "Write a video of the plan (.mp4 or .gif; needs ffmpeg)")
      ->check(output_path_check());
  sub.add_option("--fps", video.options.fps, "Video frames per second")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 60.0));
  video.duration_option =
      sub.add_option("--duration", video.duration_s,
                     "Video length in seconds (default: the plan at one time unit a second, within 1-30 s)")
          ->check(CLI::Range(1e-3, 600.0));
}

}  // namespace cecbs::tools
