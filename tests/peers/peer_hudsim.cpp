// hudsim column: our semi-recursive solver (physics/multibody, branch `multibody`).
// Until its model builders (physics/multibody/mb_examples.h) are merged here, this column is empty: the
// runner then prints that our solver is not part of this build instead of any number.
#include "peers.h"

namespace hudsim::peers {

PeerList make_hudsim_peers() { return {}; }

}  // namespace hudsim::peers
