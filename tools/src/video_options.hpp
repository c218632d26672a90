#pragma once
// Private to the commands: the options of `--video` that `solve` and `render`
// share, so both take and check them the same way.

#include <CLI/CLI.hpp>
#include <string>

#include "cecbs/tools/video_render.hpp"

namespace cecbs::tools {

struct VideoRequest {
  std::string path;  // "" = no video
  VideoOptions options;
  double duration_s = 0.0;  // --duration, when given
  const CLI::Option* duration_option = nullptr;

  // The options with --duration applied and a progress bar when stderr is a
  // terminal and the command is not quiet.
  VideoOptions resolved(bool quiet) const;
};

// Adds --video FILE, --fps and --duration to `sub`.
void add_video_options(CLI::App& sub, VideoRequest& video);

}  // namespace cecbs::tools
