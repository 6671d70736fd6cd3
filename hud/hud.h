// The HUD's public header: (layout, signal values, time) -> draw primitives -> BGRA image.
//   HudModel       a layout compiled for drawing (bound signal names, slots)
//   build_frame    what to draw, as primitives (hud_primitives.h), testable without pixels
//   HudRenderer    primitives -> premultiplied BGRA layer, static parts cached (hud_raster.h)
//   composite_over the layer over the windshield area of a view image
//   NeedleFilter   optional needle damping: the HUD's only state, kept outside the render function
//   read_signals   CSV / JSON signals files (hudsnap, tests)
#pragma once

#include "dsl/dsl_desc.h"
#include "hud/hud_primitives.h"
#include "hud/hud_raster.h"
#include "hud/hud_signals_file.h"
