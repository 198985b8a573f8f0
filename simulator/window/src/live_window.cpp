#include "simrob3d/window/live_window.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include "simrob3d/scenario.h"
#include "simrob3d/scene/camera_geometry.h"

namespace simrob3d {

namespace {

using Clock = std::chrono::steady_clock;
// At most one frame per refresh of the window (nanogui's loop draws at 60 Hz).
constexpr auto kFrameInterval = std::chrono::milliseconds(16);
const std::vector<double> kSpeeds = {0.25, 0.5, 1, 2, 4, 8, 16, 0};
// The observers' caption lines shown (sequencer, behaviours, estimate), and the panel's width.
constexpr std::size_t kCaptionLines = 4;
constexpr int kPanelWidth = 600;

mrpt::gui::CDisplayWindowGUI_Params window_params() {
  mrpt::gui::CDisplayWindowGUI_Params p;
  p.maximized = false;
  return p;
}

std::string speed_name(double speed) {
  if (speed == 0)
    return "as fast as it computes";
  char text[32];
  std::snprintf(text, sizeof text, "%gx", speed);
  return text;
}

}  // namespace

LiveWindow::LiveWindow(const std::string& title, bool start_paused)
    : CDisplayWindowGUI(title, 1024, 720, window_params()), paused_(start_paused) {
  background_scene = mrpt::opengl::COpenGLScene::Create();
  build_panels(std::nullopt);
  performLayout();
}

LiveWindow::LiveWindow(const std::string& title, bool start_paused, double duration)
    : CDisplayWindowGUI(title, 1024, 720, window_params()), paused_(start_paused), replay_(true) {
  background_scene = mrpt::opengl::COpenGLScene::Create();
  build_panels(duration);
  performLayout();
}

void LiveWindow::build_panels(std::optional<double> replay_duration) {
  nanogui::Window* controls = createManagedSubWindow("Run");
  controls->setPosition({8, 8});
  controls->setLayout(new nanogui::GroupLayout());
  // One label for the time and the observers' lines, of a fixed size: the layout is made once.
  status_label_ = controls->add<nanogui::Label>("waiting for the run", "sans", 15);
  status_label_->setFixedSize({kPanelWidth, static_cast<int>(kCaptionLines + 1) * 19});
  auto* buttons = controls->add<nanogui::Widget>();
  buttons->setLayout(
      new nanogui::BoxLayout(nanogui::Orientation::Horizontal, nanogui::Alignment::Middle, 0, 4));
  auto* pause = buttons->add<nanogui::Button>(paused_ ? "Run" : "Pause");
  pause->setCallback([this, pause] {
    bool now_paused;
    {
      std::lock_guard lock(mutex_);
      now_paused = !paused_;
    }
    set_paused(now_paused);
    pause->setCaption(now_paused ? "Run" : "Pause");
  });
  if (replay_duration) {
    buttons->add<nanogui::Button>("Back")->setCallback([this] {
      double now;
      {
        std::lock_guard lock(mutex_);
        now = shown_time_;
        paused_ = true;
      }
      seek(now - 1e-6);
    });
  }
  buttons->add<nanogui::Button>("Step")->setCallback([this] { step_once(); });
  if (replay_duration) {
    auto* slider = controls->add<nanogui::Slider>();
    slider->setFixedWidth(kPanelWidth);
    const double duration = *replay_duration;
    slider->setFinalCallback([this, duration](float share) { seek(share * duration); });
  }
  std::vector<std::string> names;
  for (const double s : kSpeeds)
    names.push_back(speed_name(s));
  auto* speeds = controls->add<nanogui::ComboBox>(names);
  speeds->setSelectedIndex(2);
  speeds->setCallback([this](int i) { set_speed(kSpeeds[static_cast<std::size_t>(i)]); });
  controls->add<nanogui::CheckBox>("Follow the robot", [this](bool on) { set_follow(on); })
      ->setChecked(follow_);
  if (!replay_duration)
    controls->add<nanogui::Label>("Drag an obstacle with the left button and Shift", "sans", 13);
  addLoopCallback([this] { refresh_panels(); });
}

void LiveWindow::refresh_panels() {
  std::lock_guard lock(mutex_);
  if (closing_) {
    closing_ = false;
    setVisible(false);
    return;
  }
  // The camera belongs to this thread: the run's first frame only says where it starts.
  if (start_camera_) {
    camera().setCameraPointing(start_camera_->getPointingAtX(), start_camera_->getPointingAtY(),
                               0.0f);
    camera().setZoomDistance(start_camera_->getZoomDistance());
    camera().setElevationDegrees(start_camera_->getElevationDegrees());
    camera().setAzimuthDegrees(start_camera_->getAzimuthDegrees());
    start_camera_.reset();
  }
  std::string text = status_ + (paused_ ? "   (paused)" : "") + (finished_ ? "   (run over)" : "");
  for (std::size_t i = 0; i < captions_.size() && i < kCaptionLines; ++i)
    text += "\n" + captions_[i];
  status_label_->setCaption(text);
  if (follow_ && scene_) {
    const auto pose = scene_->robot_pose();
    camera().setCameraPointing(static_cast<float>(pose.x), static_cast<float>(pose.y), 0.0f);
  }
}

void LiveWindow::attach(std::shared_ptr<RunScene> scene,
                        const std::vector<ObstacleSpec>& obstacles) {
  {
    std::lock_guard lock(background_scene_mtx);
    background_scene = scene->shared_scene();
  }
  std::lock_guard lock(mutex_);
  start_camera_ = scene->chase_camera();
  scene_ = std::move(scene);
  obstacles_.clear();
  for (const ObstacleSpec& o : obstacles) {
    obstacles_.push_back(
        {o.name,
         {o.x, o.y},
         o.shape == ObstacleShape::Circle ? o.radius : std::hypot(o.length, o.width) / 2});
  }
}

bool LiveWindow::frame_due() {
  std::lock_guard lock(mutex_);
  if (!attached_)
    return false;
  // A paused run moves only by single steps, each of which is shown.
  const auto now = Clock::now();
  if (!paused_ && now - last_frame_ < kFrameInterval)
    return false;
  last_frame_ = now;
  return true;
}

void LiveWindow::show(const CycleRecord& c, const World& world, const FrameDrawing& drawing) {
  {
    std::lock_guard lock(background_scene_mtx);
    scene_->show(c, world, drawing);
  }
  char head[96];
  std::snprintf(head, sizeof head, "t = %.1f s   cycle %d   collisions %zu",
                c.frame ? c.frame->time : 0.0, c.cycle, world.collisions().size());
  std::lock_guard lock(mutex_);
  status_ = head;
  captions_ = drawing.captions;
  shown_time_ = c.frame ? c.frame->time : 0.0;
  for (std::size_t i = 0; i < obstacles_.size() && i < world.obstacles().size(); ++i) {
    if (dragging_ != i)
      obstacles_[i].at = world.obstacle_position(i);
  }
}

void LiveWindow::pace(double sim_time) {
  std::unique_lock lock(mutex_);
  while (attached_ && paused_ && steps_ == 0 && !seek_)
    wake_.wait(lock);
  if (seek_)
    return;
  if (steps_ > 0) {
    --steps_;
    sim0_ = -1;  // the clock starts afresh when the run goes on
    return;
  }
  if (!attached_ || speed_ == 0) {
    sim0_ = -1;
    return;
  }
  const auto now = Clock::now();
  if (sim0_ < 0) {
    sim0_ = sim_time;
    wall0_ = now;
    return;
  }
  const auto due = wall0_ + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>((sim_time - sim0_) / speed_));
  // Woken early by a pause, a new speed or the window closing: the next cycle looks again.
  wake_.wait_until(lock, due, [this] { return paused_ || !attached_ || sim0_ < 0 || seek_; });
}

std::vector<ObstacleEvent> LiveWindow::take_events() {
  std::lock_guard lock(mutex_);
  return std::exchange(events_, {});
}

void LiveWindow::run_finished() {
  std::lock_guard lock(mutex_);
  finished_ = true;
}

bool LiveWindow::finished() {
  std::lock_guard lock(mutex_);
  return finished_;
}

void LiveWindow::detach() {
  std::lock_guard lock(mutex_);
  attached_ = false;
  wake_.notify_all();
}

void LiveWindow::request_close() {
  std::lock_guard lock(mutex_);
  closing_ = true;
  attached_ = false;
  wake_.notify_all();
}

void LiveWindow::set_paused(bool paused) {
  std::lock_guard lock(mutex_);
  paused_ = paused;
  sim0_ = -1;
  wake_.notify_all();
}

void LiveWindow::step_once() {
  std::lock_guard lock(mutex_);
  paused_ = true;
  ++steps_;
  wake_.notify_all();
}

void LiveWindow::set_speed(double speed) {
  std::lock_guard lock(mutex_);
  speed_ = speed;
  sim0_ = -1;
  wake_.notify_all();
}

void LiveWindow::seek(double time) {
  std::lock_guard lock(mutex_);
  seek_ = std::max(0.0, time);
  finished_ = false;
  sim0_ = -1;
  wake_.notify_all();
}

std::optional<double> LiveWindow::take_seek() {
  std::lock_guard lock(mutex_);
  return std::exchange(seek_, std::nullopt);
}

bool LiveWindow::wait_for_seek() {
  std::unique_lock lock(mutex_);
  wake_.wait(lock, [this] { return seek_ || !attached_; });
  return attached_;
}

void LiveWindow::set_follow(bool follow) {
  std::lock_guard lock(mutex_);
  follow_ = follow;
}

mrpt::math::TPose2D LiveWindow::shown_robot() {
  std::lock_guard lock(mutex_);
  return scene_ ? scene_->robot_pose() : mrpt::math::TPose2D{};
}

mrpt::opengl::CCamera LiveWindow::view_camera() const {
  mrpt::opengl::CCamera camera;
  m_background_canvas.updateCameraParams(camera);
  return camera;
}

std::optional<mrpt::math::TPoint2D> LiveWindow::floor_under(double u, double v) const {
  const nanogui::Vector2i size = this->size();
  return CameraGeometry{view_camera(), size.x(), size.y()}.floor_point(u, v);
}

bool LiveWindow::press(double u, double v) {
  const auto at = floor_under(u, v);
  std::lock_guard lock(mutex_);
  dragging_.reset();
  // A finished run's obstacles went where they went.
  if (!at || replay_)
    return false;
  double best = 0;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const double d = std::hypot(obstacles_[i].at.x - at->x, obstacles_[i].at.y - at->y);
    if (d <= obstacles_[i].reach && (!dragging_ || d < best)) {
      dragging_ = i;
      best = d;
    }
  }
  return dragging_.has_value();
}

void LiveWindow::move(double u, double v) {
  const auto at = floor_under(u, v);
  std::lock_guard lock(mutex_);
  if (dragging_ && at)
    obstacles_[*dragging_].at = *at;
}

void LiveWindow::release(double u, double v) {
  const auto at = floor_under(u, v);
  std::lock_guard lock(mutex_);
  if (!dragging_)
    return;
  if (at) {
    events_.push_back({.time = 0,
                       .obstacle = obstacles_[*dragging_].name,
                       .action = EventAction::MoveTo,
                       .x = at->x,
                       .y = at->y});
  }
  dragging_.reset();
}

bool LiveWindow::mouseButtonEvent(const nanogui::Vector2i& p, int button, bool down,
                                  int modifiers) {
  const bool shift = (modifiers & GLFW_MOD_SHIFT) != 0;
  if (button == GLFW_MOUSE_BUTTON_LEFT && shift && down && press(p.x(), p.y()))
    return true;
  if (button == GLFW_MOUSE_BUTTON_LEFT && !down) {
    bool was_dragging;
    {
      std::lock_guard lock(mutex_);
      was_dragging = dragging_.has_value();
    }
    if (was_dragging) {
      release(p.x(), p.y());
      return true;
    }
  }
  return CDisplayWindowGUI::mouseButtonEvent(p, button, down, modifiers);
}

bool LiveWindow::mouseMotionEvent(const nanogui::Vector2i& p, const nanogui::Vector2i& rel,
                                  int button, int modifiers) {
  bool dragging;
  {
    std::lock_guard lock(mutex_);
    dragging = dragging_.has_value();
  }
  if (!dragging)
    return CDisplayWindowGUI::mouseMotionEvent(p, rel, button, modifiers);
  move(p.x(), p.y());
  return true;
}

LiveSink::LiveSink(const FrameSinkContext& context, LiveWindow& window)
    : window_(window),
      scene_(std::make_shared<RunScene>(context.scenario, context.world, context.sensors)),
      cycle_time_(context.scenario.run.cycle_time) {
  window_.attach(scene_, context.world.obstacles());
}

bool LiveSink::draws(int cycle) const {
  window_.pace(cycle * cycle_time_);
  return window_.frame_due();
}

void LiveSink::add(const CycleRecord& cycle, const World& world, const FrameDrawing& drawing) {
  window_.show(cycle, world, drawing);
}

}  // namespace simrob3d
