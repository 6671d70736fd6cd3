// The HUD's public header: (layout, signal values, time) -> draw primitives -> BGRA image.
#pragma once

#include "dsl/dsl_desc.h"
