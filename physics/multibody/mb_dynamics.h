// One evaluation of the equations of motion at (t, q, v, x):
//   evaluate_terms:      kinematics, applied loads, Mz and Qz (Eq 9), loop-closure terms
//   penalty_dynamics:    (Mz + Phi_z^T a Phi_z) zddot = Qz - Phi_z^T a (Phidot_z zdot + 2 xi om Phidot + om^2 Phi)
//   forward_dynamics:    the two above; open trees (no closure rows) take the O(n) articulated-body
//                        recursion instead (mb_articulated.h), which gives the zddot of Mz zddot = Qz
// and the mechanical energy.
#pragma once

#include "physics/multibody/mb_state.h"

namespace hudsim::physics {

bool evaluate_terms(const Model& m, double t, const double* q, const double* v, const double* x, Workspace& ws);
// Solves for zddot after evaluate_terms (penalty closure). Returns false with ws.status on failure.
bool penalty_dynamics(const Model& m, double* a, Workspace& ws);
// Solves for zddot after evaluate_terms with Lagrange multipliers (no penalty factor): the
// constraint accelerations follow Baumgarte's Phiddot + 2 xi om Phidot + om^2 Phi = 0 exactly,
//   Mz a = Qz - Phi_z^T lambda,  (Phi_z Mz^-1 Phi_z^T) lambda = Phi_z Mz^-1 Qz + bias + 2 xi om Phidot + om^2 Phi
// (the Schur complement regularised by 1e-12 of its largest diagonal for redundant rows).
bool lagrange_dynamics(const Model& m, double* a, Workspace& ws);
// ALI3-P's consistent accelerations at a state (the trapezoidal rule's start): the
// acceleration-level augmented Lagrangian with the model's h^2/4 alpha = alpha_a,
//   (Mz + alpha_a Phi_z^T Phi_z) a_k+1 = Qz - Phi_z^T (lambda_k + alpha_a bias),
//   lambda_k+1 = lambda_k + alpha_a (Phi_z a_k+1 + bias),
// iterated to round-off: Phi_z a + bias = 0 with Mz a = Qz - Phi_z^T lambda, also for a singular
// Mz or redundant rows. Leaves lambda (the constraint-force multipliers) in ws.tmp_c.
bool ali3p_start_dynamics(const Model& m, double* a, Workspace& ws);
// The model's closed-loop solve: lagrange_dynamics for LoopMethod::kLagrange, ali3p_start_dynamics
// for kAli3p, else penalty_dynamics.
bool closed_loop_dynamics(const Model& m, double* a, Workspace& ws);
bool forward_dynamics(const Model& m, double t, const double* q, const double* v, const double* x, double* a,
                      Workspace& ws);

// Kinetic + gravity potential + spring + element stored energy at (q, v, x) (recomputes kinematics).
double mechanical_energy(const Model& m, double t, const double* q, const double* v, const double* x, Workspace& ws);
double mechanical_energy(const Model& m, const State& s, Workspace& ws);

// Over the dynamic rows (Model::dynamic_rows):
// A += s * Phi_z^T Phi_z (row-major nv x nv; the upper triangle only, which the LDL^T reads).
void add_constraint_stiffness(const Model& m, double s, const double* Phi_z, double* A);
// y += s * Phi_z^T c
void add_constraint_force(const Model& m, double s, const double* Phi_z, const double* c, double* y);

}  // namespace hudsim::physics
