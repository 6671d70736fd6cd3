// The physics core's public header: Model, State and step of the semi-recursive multibody solver
// with its force elements. A plain library: it never includes engine/.
#pragma once

#include "physics/physics_element.h"
#include "physics/contact/contact.h"
