#include "cecbs/tools/video_render.hpp"

#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "cecbs/core/number_text.hpp"
#include "cecbs/formats/atomic_write.hpp"
#include "child_process.hpp"
#include "picture_marks.hpp"
#ifdef CECBS_HAVE_CAIRO
#include "video_frames.hpp"
#endif

namespace cecbs::tools {

namespace {

enum class VideoFormat { Mp4, Gif };

std::optional<VideoFormat> format_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".mp4") return VideoFormat::Mp4;
  if (ext == ".gif") return VideoFormat::Gif;
  return std::nullopt;
}

#ifdef CECBS_HAVE_CAIRO
std::string number(double v) {
  return shortest_number(v);
}

// A private folder for ffmpeg's output, removed with everything in it.
struct TemporaryFolder {
  std::filesystem::path path;
  TemporaryFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "cecbs-video-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("video: cannot make a temporary folder");
    path = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
};

// ffmpeg reads raw frames of cairo's ARGB32 (native-endian words, so B, G, R,
// A bytes on a little-endian machine) and writes `file`.
std::vector<std::string> ffmpeg_args(VideoFormat format, int width, int height, double fps,
                                     const std::string& file) {
  const char* pix_fmt = std::endian::native == std::endian::little ? "bgra" : "argb";
  std::vector<std::string> args{"ffmpeg",
                                "-hide_banner",
                                "-loglevel",
                                "error",
                                "-nostdin",
                                "-f",
                                "rawvideo",
                                "-pix_fmt",
                                pix_fmt,
                                "-video_size",
                                std::to_string(width) + "x" + std::to_string(height),
                                "-framerate",
                                number(fps),
                                "-i",
                                "pipe:0",
                                "-an"};
  if (format == VideoFormat::Mp4) {
    for (const char* a : {"-c:v", "libx264", "-preset", "veryfast", "-crf", "20", "-pix_fmt", "yuv420p",
                          "-movflags", "+faststart", "-f", "mp4"})
      args.emplace_back(a);
  } else {
    // One palette for the whole video, made from every frame.
    for (const char* a :
         {"-vf", "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse", "-loop", "0", "-f", "gif"})
      args.emplace_back(a);
  }
  args.emplace_back("-y");
  args.push_back(file);
  return args;
}

void show_progress(std::size_t done, std::size_t total) {
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(kWidth * done / total);
  std::cerr << "\rvideo [" << std::string(static_cast<std::size_t>(filled), '#')
            << std::string(static_cast<std::size_t>(kWidth - filled), '.') << "] " << (100 * done / total)
            << "% (" << done << "/" << total << " frames)" << (done == total ? "\n" : "") << std::flush;
}
#endif

}  // namespace

void VideoOptions::validate() const {
  if (!std::isfinite(fps) || fps < 1.0 || fps > 60.0)
    throw std::invalid_argument("VideoOptions: fps must be in [1, 60] (got " + format_fixed(fps, 3) + ")");
  if (duration && (!std::isfinite(*duration) || *duration <= 0.0 || *duration > 600.0))
    throw std::invalid_argument("VideoOptions: duration must be in (0, 600] seconds (got " +
                                format_fixed(*duration, 3) + ")");
}

bool video_supported() {
#ifdef CECBS_HAVE_CAIRO
  return true;
#else
  return false;
#endif
}

void check_video_output(const std::string& path) {
  if (!format_of(path)) throw std::invalid_argument("'" + path + "': a video must end in .mp4 or .gif");
  if (!video_supported())
    throw std::invalid_argument(
        "this build of cecbs has no video support: cairo was not found when it was configured "
        "(install libcairo2-dev and configure again)");
  if (!find_program("ffmpeg"))
    throw std::invalid_argument("no ffmpeg program on PATH to encode the video (install Debian's ffmpeg)");
}

double video_duration(const Solution& solution, const VideoOptions& options) {
  options.validate();
  return options.duration ? *options.duration : std::clamp(plan_end_time(solution), 1.0, 30.0);
}

std::size_t video_frame_count(const Solution& solution, const VideoOptions& options) {
  const double frames = std::round(video_duration(solution, options) * options.fps);
  return static_cast<std::size_t>(std::max(frames, 2.0));
}

#ifdef CECBS_HAVE_CAIRO
void write_video(const std::string& path, const Scenario& scenario, const Solution& solution,
                 const RenderOptions& render, const VideoOptions& options) {
  if (const auto why = plan_mismatch(scenario, solution))
    throw std::invalid_argument("render: the solution is not a plan for this scenario: " + *why);
  check_video_output(path);
  const std::size_t n = video_frame_count(solution, options);
  const VideoFormat format = *format_of(path);
  VideoFrames frames(scenario, solution, render);
  const double end = plan_end_time(solution);
  const TemporaryFolder folder;
  const std::string file = (folder.path / (format == VideoFormat::Mp4 ? "video.mp4" : "video.gif")).string();
  ChildWithInput ffmpeg(*find_program("ffmpeg"),
                        ffmpeg_args(format, frames.width(), frames.height(), options.fps, file));
  const std::size_t frame_bytes = 4 * static_cast<std::size_t>(frames.width()) * frames.height();
  for (std::size_t i = 0; i < n; ++i) {
    const double t = end * static_cast<double>(i) / static_cast<double>(n - 1);
    if (!ffmpeg.write(frames.draw(t), frame_bytes)) {  // ffmpeg stopped; finish() says why
      if (options.progress) std::cerr << '\n';
      break;
    }
    if (options.progress) show_progress(i + 1, n);
  }
  if (const int status = ffmpeg.finish(); status != 0)
    throw std::runtime_error("video: ffmpeg failed with exit status " + std::to_string(status) +
                             " writing '" + path + "'");
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof())
    throw std::runtime_error("video: cannot read back ffmpeg's output '" + file + "'");
  write_file_atomically(path, bytes);
}
#else
void write_video(const std::string& path, const Scenario& scenario, const Solution& solution,
                 const RenderOptions&, const VideoOptions& options) {
  if (const auto why = plan_mismatch(scenario, solution))
    throw std::invalid_argument("render: the solution is not a plan for this scenario: " + *why);
  options.validate();
  check_video_output(path);  // throws: no cairo
}
#endif

}  // namespace cecbs::tools
