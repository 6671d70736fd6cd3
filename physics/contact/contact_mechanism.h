// Bridge from the multibody model to the contact model: body names, centres of mass and the
// pairs joined by tree or cut joints (floating joints constrain nothing and join nothing).
// Body indices follow the built Model (parent-before-child order), so build the mechanism first:
//   Model m0 = builder.build();                          // without the contact element
//   auto contact = std::make_shared<ContactElement>(compile_contact(desc, contact_bodies(m0)), terrain);
//   builder.add_element(contact);  Model m = builder.build();   // same bodies, same order
#pragma once

#include "physics/contact/contact_model.h"
#include "physics/multibody/mb_model.h"

namespace hudsim::physics::contact {

ContactBodies contact_bodies(const Model& m);

}  // namespace hudsim::physics::contact
