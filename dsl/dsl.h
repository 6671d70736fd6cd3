// The content language's public header.
#pragma once

#include "dsl/dsl_desc.h"
