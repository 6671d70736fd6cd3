// Placeholder translation unit; replaced as the library grows.
#include "engine/engine_plugin.h"
