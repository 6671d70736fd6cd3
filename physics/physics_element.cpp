// Placeholder translation unit; replaced as the library grows.
#include "physics/physics_element.h"
