#pragma once

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>

#include "hycar/core/input_error.h"

namespace simrob3d {

// A run's video as it is encoded: H.264 through OpenCV's FFmpeg writer into a temporary file,
// since a run's frames would not fit in memory, moved into the run's staging directory at the
// end, so that run.mp4 appears with the run's other files or not at all.
class Mp4Stream {
 public:
  // Opens the writer for frames of `size` (even sides); InputError naming `where` when there is
  // no temporary directory or OpenCV cannot encode H.264 here.
  Mp4Stream(const hycar::InputLocation& where, cv::Size size, int fps);
  ~Mp4Stream();  // removes the temporary file of a run that did not finish
  Mp4Stream(const Mp4Stream&) = delete;
  Mp4Stream& operator=(const Mp4Stream&) = delete;

  // A BGR frame of the size the stream was opened with.
  void write(const cv::Mat& frame) { writer_.write(frame); }
  // Ends the stream and moves it to dir/run.mp4.
  void finish_into(const std::filesystem::path& dir);

 private:
  std::filesystem::path temporary_;
  cv::VideoWriter writer_;
};

// H.264 needs even frame sides.
inline int even_side(int n) {
  return n + n % 2;
}

}  // namespace simrob3d
