// Normal wheel loads of a rigid body on rigid suspension: the load plane of docs/model.md
// §1.1, N_i = c0 + c1 x_i + c2 y_i, with wheel lift (N_i = 0) by an active set.
#pragma once

#include <cstddef>

namespace iwdsim::core {

/// Solves the load plane exactly. Because every tyre force is proportional to its normal load
/// (F_i = N_i · g_i, with g_i from the slip kinematics only), the algebraic loop of
/// docs/model.md §1.1 is linear in (c0, c1, c2):
///   Σ N_i = W,   Σ N_i (x_i + h g_x,i) = 0,   Σ N_i (y_i + h g_y,i) = 0,
/// which is solved directly — no iteration and no dependence on the step size.
/// Wheels whose load would be negative are lifted (N = 0) and the rest re-solved.
/// x_m, y_m: contact points relative to the centre of mass, body axes [m]; gx, gy: body-axes
/// ground force per unit load [-]; weight_n = m g cos α [N]; cg_height_m = h [m].
/// Returns the number of lifted wheels; if the remaining wheels cannot carry the plane
/// (rollover, not modelled) the loads of the last solvable set are scaled to W.
int solve_normal_loads(std::size_t n, const double* x_m, const double* y_m, const double* gx,
                       const double* gy, double weight_n, double cg_height_m, double* normal_n);

}  // namespace iwdsim::core
