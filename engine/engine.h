// The engine's public header.
#pragma once

#include "engine/engine_controls.h"
#include "engine/engine_plugin.h"
#include "engine/engine_signals.h"
