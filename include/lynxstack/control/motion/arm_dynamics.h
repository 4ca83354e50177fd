#pragma once

// The joint efforts the arm's own dynamics ask for along a desired motion:
//   tau = M(q) qdd + c(q, qd) + g(q),
// from the course model's masses (LynxModel: each link's mass, isotropic
// inertia and centre of mass in its DH frame; the two fingers as one point
// mass on the gripper axis). Each body's centre-of-mass acceleration is
//   a_c = J_c(q) qdd + d^2/ds^2 p_c(q + s qd) at s = 0,
// both terms by central differences of the forward kinematics, and
//   tau = sum_bodies J_c^T m (a_c + g e_z) + J_w^T I (J_w qdd)
// (isotropic inertia: no gyroscopic term; the angular Jdot qd term, of the
// order of I |qd|^2, is left out: 1e-3 kg m^2 against m r^2 ~ 1e-2).

#include "lynxstack/core/lynx_model.h"

namespace lynxstack::control {

JointVector InverseDynamics(const LynxModel& model, const JointVector& q, const JointVector& qd,
                            const JointVector& qdd, double gravity_m_per_s2 = 9.81);

}  // namespace lynxstack::control
