// The engine's public header: entity-component registry, systems and the fixed-step scheduler,
// the clock, the signal bus, controls and input sources, recording and replay, the physics plugin
// interface, and the Simulation that ties them together.
#pragma once

#include "engine/engine_clock.h"
#include "engine/engine_controls.h"
#include "engine/engine_driver.h"
#include "engine/engine_hash.h"
#include "engine/engine_input.h"
#include "engine/engine_plugin.h"
#include "engine/engine_recording.h"
#include "engine/engine_registry.h"
#include "engine/engine_scheduler.h"
#include "engine/engine_signal_log.h"
#include "engine/engine_signals.h"
#include "engine/engine_simulation.h"
#include "engine/engine_test_plugin.h"
#include "engine/engine_text.h"
