// Reduced equations of motion (paper Eq 9) by accumulation, one backward pass:
//   MA_j = Mbar_j + sum_children MA_c,   QA_j = (Qbar_j - Mbar_j D_j) + sum_children QA_c,
//   Mz(i,k) = b_i^T MA_k b_k (i on the path of k),  Qz(i) = b_i^T QA_i + joint forces.
// Never forms R. Requires fwd_position/velocity and the applied loads in ws.loads / ws.Qjoint, and
// ws.has_dense_matrices() (every model with cut joints; open trees of at most kDenseTreeCoordinates).
#pragma once

#include "physics/multibody/mb_state.h"

namespace hudsim::physics {

void mass_matrix_tip_to_base(const Model& m, Workspace& ws);

// For tests: the explicit velocity transformation R (6 nbody x nv, bodies 1..n in Z form) and the
// block-diagonal Mbar (6 nbody x 6 nbody) at the current kinematics (allocates).
Eigen::MatrixXd velocity_transformation(const Model& m, const Workspace& ws);
Eigen::MatrixXd body_mass_matrix(const Model& m, const Workspace& ws);

}  // namespace hudsim::physics
