#include "simrob3d/mp4_stream.h"

#include <unistd.h>

#include <atomic>
#include <string>
#include <system_error>

namespace simrob3d {
namespace fs = std::filesystem;

namespace {

// A temporary name no other run of this or another process uses, with the .mp4 extension the
// writer picks its container by. InputError naming `where` when there is no temporary directory.
fs::path temporary_name(const hycar::InputLocation& where) {
  static std::atomic<unsigned> next{0};
  std::error_code ec;
  const fs::path dir = fs::temp_directory_path(ec);
  if (ec)
    throw hycar::InputError(where, "no temporary directory for the video: " + ec.message());
  return dir /
         ("hycar-video-" + std::to_string(::getpid()) + "-" + std::to_string(next++) + ".mp4");
}

}  // namespace

Mp4Stream::Mp4Stream(const hycar::InputLocation& where, cv::Size size, int fps)
    : temporary_(temporary_name(where)) {
  writer_.open(temporary_.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'),
               fps, size);
  if (!writer_.isOpened()) {
    throw hycar::InputError(
        where, "OpenCV's FFmpeg writer cannot encode H.264 video into " + temporary_.string());
  }
}

Mp4Stream::~Mp4Stream() {
  writer_.release();
  std::error_code ignored;
  fs::remove(temporary_, ignored);
}

void Mp4Stream::finish_into(const fs::path& dir) {
  writer_.release();
  const fs::path target = dir / "run.mp4";
  std::error_code ec;
  fs::rename(temporary_, target, ec);
  if (!ec)
    return;
  // The temporary directory may be on another file system than the run's.
  fs::copy_file(temporary_, target, fs::copy_options::overwrite_existing, ec);
  if (ec)
    throw hycar::InputError({.file = target.string()}, "cannot write output: " + ec.message());
  fs::remove(temporary_, ec);
}

}  // namespace simrob3d
