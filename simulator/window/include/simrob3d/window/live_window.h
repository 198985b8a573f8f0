#pragma once

#include <mrpt/gui/CDisplayWindowGUI.h>

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "simrob3d/frame_sink.h"
#include "simrob3d/scene/run_scene.h"
#include "simrob3d/world.h"

namespace simrob3d {

// The live window of a run (hycar run --view), on MRPT's CDisplayWindowGUI: the RunScene with
// MRPT's orbit, pan and zoom camera, follow-the-robot, pause, single step and speeds from 0.25x
// to 16x or as fast as it computes, a panel with the run's time and the observers' lines
// (sequencer, behaviours, localizer), and obstacles dragged with the mouse. Each drag is handed
// to the simulator as a move_to event, which it schedules at that cycle and writes into the
// run's config.ini, so the run repeats byte for byte without the window.
//
// Threads: the window lives on the thread that made it (GLFW's main thread), where nanogui's
// loop draws it; the run calls it from its own thread through the LiveSink. The window must
// outlive the run.
class LiveWindow final : public mrpt::gui::CDisplayWindowGUI {
 public:
  explicit LiveWindow(const std::string& title, bool start_paused = false);
  // The same over a finished run of `duration` seconds (hycar view): Back and a time slider
  // instead of obstacle drags.
  LiveWindow(const std::string& title, bool start_paused, double duration);

  // --- From the run's thread ---
  // The run's scene, once, before its first frame.
  void attach(std::shared_ptr<RunScene> scene, const std::vector<ObstacleSpec>& obstacles);
  // Whether this cycle gets a frame: every cycle while paused or stepping, else at most one per
  // screen refresh.
  bool frame_due();
  void show(const CycleRecord& cycle, const World& world, const FrameDrawing& drawing);
  // Waits while paused (a step lets one cycle through) and keeps simulated time at the chosen
  // speed against the wall clock.
  void pace(double sim_time);
  std::vector<ObstacleEvent> take_events();
  // The run is over: the window shows its last frame until closed.
  void run_finished();
  // The window was closed: the run goes on as fast as it computes, unseen.
  void detach();
  // Closes the window from any thread (the run failed): its loop closes it at the next turn.
  void request_close();
  // A replay's: the time the person asked to jump to, if any since the last call; and waiting
  // for one (or the window's closing) at the end of the run. False once the window is closed.
  std::optional<double> take_seek();
  bool wait_for_seek();

  // --- From the window's thread: the mouse handlers' and buttons' own entry points, public
  // so that tests can script them ---
  // Starts dragging the obstacle under pixel (u, v), if any; true when one was picked.
  bool press(double u, double v);
  void move(double u, double v);
  // Drops it there: a move_to event for the run.
  void release(double u, double v);
  void set_paused(bool paused);
  void step_once();
  // Simulated seconds per wall second; 0: as fast as it computes.
  void set_speed(double speed);
  void set_follow(bool follow);
  // A replay: show the run from `time` on (Back, the slider).
  void seek(double time);
  // Where the robot is being shown, and the camera the window draws with.
  mrpt::math::TPose2D shown_robot();
  mrpt::opengl::CCamera view_camera() const;
  // The run has ended and its last frame is shown.
  bool finished();

 protected:
  bool mouseButtonEvent(const nanogui::Vector2i& p, int button, bool down, int modifiers) override;
  bool mouseMotionEvent(const nanogui::Vector2i& p, const nanogui::Vector2i& rel, int button,
                        int modifiers) override;

 private:
  void build_panels(std::optional<double> replay_duration);
  void refresh_panels();
  std::optional<mrpt::math::TPoint2D> floor_under(double u, double v) const;

  std::mutex mutex_;  // everything below but the widgets
  std::condition_variable wake_;
  std::shared_ptr<RunScene> scene_;
  struct Obstacle {
    std::string name;
    mrpt::math::TPoint2D at;
    double reach;  // picked within this of its centre
  };
  std::vector<Obstacle> obstacles_;
  std::optional<std::size_t> dragging_;
  std::vector<ObstacleEvent> events_;
  bool paused_ = false, attached_ = true, finished_ = false, follow_ = true, closing_ = false;
  int steps_ = 0;
  double speed_ = 1.0;
  // Pacing anchor: the wall time simulated time sim0_ was shown at.
  std::chrono::steady_clock::time_point wall0_;
  double sim0_ = -1;
  std::chrono::steady_clock::time_point last_frame_;
  std::string status_;
  std::vector<std::string> captions_;
  std::optional<mrpt::opengl::CCamera> start_camera_;  // applied on the window's thread
  double shown_time_ = 0;
  std::optional<double> seek_;
  bool replay_ = false;

  nanogui::Label* status_label_ = nullptr;
};

// The run's side of a LiveWindow: a FrameSink that shows, paces and hands over the drags.
class LiveSink final : public FrameSink {
 public:
  LiveSink(const FrameSinkContext& context, LiveWindow& window);
  bool draws(int cycle) const override;
  void add(const CycleRecord& cycle, const World& world, const FrameDrawing& drawing) override;
  void finish_into(const std::filesystem::path&) override { window_.run_finished(); }
  std::vector<ObstacleEvent> take_events() override { return window_.take_events(); }

 private:
  LiveWindow& window_;  // outlives the run (LiveWindow's contract)
  std::shared_ptr<RunScene> scene_;
  double cycle_time_;
};

}  // namespace simrob3d
