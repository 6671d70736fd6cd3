// The 3D scene view's public header (DESIGN.md section 4: "Scene render + HUD render"): the yard,
// the machine and the sand drawn with OpenGL 3.3 core, headless on Mesa's software rasteriser or
// on a GPU; the HUD (hud/hud.h, an OpenCV image) composited over the windshield area.
//   GlContext       the OpenGL context (headless EGL, surfaceless)           scene_gl_context.h
//   SceneDesc       what there is to draw; SceneFrame what moved             scene_types.h
//   load_scene_mesh body meshes with their materials' colours (assimp)      scene_mesh.h
//   SceneCamera     cabin, chase and top cameras                             scene_camera.h
//   SceneRenderer   one frame -> cv::Mat (BGR), 4x MSAA, shadows, fog        scene_renderer.h
//   compose_view    scene image + HUD layer -> the frame the trainee sees    scene_compose.h
#pragma once

#include "hud/scene/scene_camera.h"
#include "hud/scene/scene_compose.h"
#include "hud/scene/scene_gl_context.h"
#include "hud/scene/scene_mesh.h"
#include "hud/scene/scene_renderer.h"
#include "hud/scene/scene_types.h"
