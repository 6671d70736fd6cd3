// Placeholder translation unit; replaced as the library grows.
#include "hud/hud.h"
