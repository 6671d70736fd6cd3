// `hudsim play`: the trainee's real-time window. The main thread owns SDL (window, events, devices)
// and the headless OpenGL 3.3 core context (EGL, as `hudsim run --frames`); it draws the scene and
// the HUD from the physics thread's snapshots (play_session.h) at up to --fps frames a second,
// exactly as `hudsim run --frames` composes them (tools/scene_view.h, hud/scene/scene_compose.h),
// and copies the frame onto the window's surface. Keys of its own (never bound in a controls file):
//   Return start / play again     P pause     R restart     C next camera, F1 cabin, F2 chase, F3 top
//   Escape / closing the window   quit (a running attempt ends and writes its report)
// With --input-script the session starts at once, the script drives the devices and the camera,
// and play exits after the end screen's first frame. Exit codes as `hudsim run`: 0 success, 1
// breakdown / goal missed / time limit, 2 bad input or no display / GL context, 3 numerical failure.
#pragma once

#include "tools/play/play_session.h"

namespace hudsim::play {

int run_play(const PlayOptions& options);

}  // namespace hudsim::play
