// The machine kind's core fragment: the machine's name and file. The machine's sections
// (sensors, mechanism, hydraulics, vehicle, contact) are fragments in their own schema_*.cpp.
#include "dsl/dsl.h"

namespace hudsim::dsl {
namespace {

void lower_machine(Block& b, MachineDesc& m) {
  m.name = b.label_text(0);
  m.source_file = b.session().sources.file(b.file()).path;
}

const bool registered = register_schema<MachineDesc>("machine", "The machine: its name.", {}, &lower_machine);

}  // namespace
}  // namespace hudsim::dsl
