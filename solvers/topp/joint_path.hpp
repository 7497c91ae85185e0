// A sampled pen path mapped into joint space with its derivatives by arc length: what the phase-plane
// constraints need (q, dq/ds, d²q/ds², degrees and millimetres).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "kinematics/uarm_kinematics.hpp"
#include "kinematics/workcell.hpp"
#include "solvers/corner_blending.hpp"

namespace aisketch {

struct JointPath {
  std::vector<double> s;
  std::vector<Eigen::Vector3d> q, dq, ddq;  // (base, θa, θb)
};

// Throws std::invalid_argument naming the sample when a point is out of reach.
JointPath joint_path(const SampledPath& path, const Workcell& cell, const UarmKinematics& kin,
                     double height_above_paper_mm = 0.0);

}  // namespace aisketch
