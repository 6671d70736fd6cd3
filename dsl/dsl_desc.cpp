// Placeholder translation unit; replaced as the library grows.
#include "dsl/dsl_desc.h"
