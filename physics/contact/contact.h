// Contact (the paper's Sect. II-C, Eqs 14-19): meshes through assimp, oriented bounding boxes and
// their fit, terrain height fields, the ODE broadphase, the 15-axis SAT narrow phase and the
// penalty/friction force element.
#pragma once

#include "physics/contact/contact_broadphase.h"
#include "physics/contact/contact_element.h"
#include "physics/contact/contact_heightfield.h"
#include "physics/contact/contact_mesh.h"
#include "physics/contact/contact_model.h"
#include "physics/contact/contact_obb.h"
#include "physics/contact/contact_sat.h"
#include "physics/contact/contact_mechanism.h"
