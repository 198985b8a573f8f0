#include "hycar/experiment/localization_plot.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "hycar/core/atomic_file.h"

namespace hycar::experiment {

std::vector<double> read_position_errors(const std::filesystem::path& cycles_csv) {
  std::ifstream in(cycles_csv);
  std::string line;
  if (!std::getline(in, line))
    return {};
  // The header names the columns; the harness writes no quoted fields.
  int column = -1, index = 0;
  std::istringstream header(line);
  for (std::string name; std::getline(header, name, ','); ++index) {
    if (name == "err_xy")
      column = index;
  }
  std::vector<double> errors;
  if (column < 0)
    return errors;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string field;
    for (int i = 0; i <= column && std::getline(row, field, ','); ++i) {
    }
    errors.push_back(std::strtod(field.c_str(), nullptr));
  }
  return errors;
}

void draw_localization_errors(const std::filesystem::path& png,
                              const std::vector<std::vector<double>>& errors_per_run,
                              double correct_xy) {
  constexpr int kWidth = 1000, kHeight = 480, kLeft = 70, kRight = 20, kTop = 30, kBottom = 50;
  constexpr double kLo = 1e-3, kHi = 3.0;
  cv::Mat img(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  std::size_t cycles = 1;
  for (const auto& run : errors_per_run)
    cycles = std::max(cycles, run.size());
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  auto px = [&](std::size_t cycle, double error) {
    const double e = std::clamp(error, kLo, kHi);
    const double u = std::log(e / kLo) / std::log(kHi / kLo);
    return cv::Point(kLeft + static_cast<int>(plot_w * static_cast<double>(cycle) / cycles),
                     kTop + static_cast<int>(plot_h * (1 - u)));
  };
  const cv::Scalar grey(200, 200, 200), black(0, 0, 0);
  for (double e : {0.001, 0.01, 0.1, 1.0}) {
    cv::line(img, px(0, e), px(cycles, e), grey, 1);
    char label[16];
    std::snprintf(label, sizeof label, "%g m", e);
    cv::putText(img, label, px(0, e) + cv::Point(-62, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1,
                cv::LINE_AA);
  }
  cv::line(img, px(0, correct_xy), px(cycles, correct_xy), cv::Scalar(0, 160, 0), 1, cv::LINE_AA);
  // Distinct hues per run so that one seed can be followed across the plot.
  for (std::size_t r = 0; r < errors_per_run.size(); ++r) {
    cv::Mat hsv(1, 1, CV_8UC3,
                cv::Scalar(static_cast<int>(170 * r / errors_per_run.size()), 200, 200));
    cv::Mat bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
    std::vector<cv::Point> pts;
    for (std::size_t i = 0; i < errors_per_run[r].size(); ++i)
      pts.push_back(px(i, errors_per_run[r][i]));
    cv::polylines(img, pts, false, cv::Scalar(c[0], c[1], c[2]), 1, cv::LINE_AA);
  }
  cv::rectangle(img, cv::Point(kLeft, kTop), cv::Point(kWidth - kRight, kHeight - kBottom), black,
                1);
  char caption[160];
  std::snprintf(caption, sizeof caption,
                "position error per cycle, %zu runs (log scale); green: correct = %.0f cm",
                errors_per_run.size(), correct_xy * 100);
  cv::putText(img, caption, cv::Point(kLeft, 20), cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1,
              cv::LINE_AA);
  char axis[64];
  std::snprintf(axis, sizeof axis, "cycle (0 to %zu)", cycles);
  cv::putText(img, axis, cv::Point(kWidth / 2 - 60, kHeight - 15), cv::FONT_HERSHEY_SIMPLEX, 0.5,
              black, 1, cv::LINE_AA);
  write_atomically_via_path(png, [&](const std::filesystem::path& tmp) {
    if (!cv::imwrite(tmp.string(), img))
      throw std::runtime_error("PNG encoder failed");
  });
}

}  // namespace hycar::experiment
