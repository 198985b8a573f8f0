// lib/libsimrob3d_view.so: the entry points simrob3d::view_module() looks up.
// live_window.h first: nanogui brings GL headers of its own, which must come before MRPT's.
#include "simrob3d/scene/video_3d.h"
#include "simrob3d/view_module.h"
#include "simrob3d/window/live_window.h"
#include "simrob3d/window/window_session.h"

extern "C" int simrob3d_view_module_version() {
  return simrob3d::kViewModuleVersion;
}

extern "C" const simrob3d::ViewModule* simrob3d_view_module() {
  static const simrob3d::ViewModule module{
      .make_video_3d = simrob3d::make_video_3d,
      .run_in_window = simrob3d::run_in_window,
      .view_replay = simrob3d::view_replay,
  };
  return &module;
}
