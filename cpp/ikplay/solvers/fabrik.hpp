// FABRIK (Aristidou and Lasenby 2011) for position goals, with the joints' own constraints as in their hinge and
// rotational constraint work (Aristidou, Chrysanthou and Lasenby 2016), on the model's joints (kFabrikMethod).
//
// The points are the moving joints on the paths to the goals' effectors (where each joint's frame sits before its
// motion) and the effectors, a tree. One iteration is the two passes:
//  - forward reaching, leaf to root: each effector is put on its target, each joint point on the line to where its
//    child was put, at the child's distance; a sub-base (a joint several goal branches share) goes to the weighted
//    centroid of the positions its branches ask for (the paper's multiple end effectors).
//  - backward reaching, root to leaf, in joint space: the first joints stay on the base; each joint then turns (or
//    slides) so that its next two bones head for the points the forward pass gave them: the points projected onto the
//    joint's plane of rotation, which is the paper's hinge constraint, and the angle clamped to the joint's limits,
//    which is its rotational constraint. A point on the joint's axis (a twist joint, zero-length links) passes the
//    turn on to the points below it. The joint also turns the effectors it carries toward their targets (see
//    kEffectorWeight), without which a branch whose sub-base had to move was outvoted by its sibling branches.
//    Each joint's frame follows from its parent's new one, so the pass yields joint values within the limits
//    directly. The angle is the best within the limits (AxisAlignment::bestWithin), not the best clamped.
//    (Issue 11, measured on the 4-effector tree: the targets FABRIK misses stall at fixed points of these passes that
//    are no minimum of the error, joints at their limits, and would need restarts; over-relaxing the joints shared by
//    branches as ccd does (kSharedOverRelaxation) raised its 5 ms success from 82 to 92 %, but warm-started on the
//    100-joint scene, whose 20 spine joints all carry several effectors, it reached 61 of 120 frames (1.25: 77)
//    against 93, so FABRIK does not.)
// Both passes and the final forward kinematics cost O(links + joints x goals below them) per iteration.
#pragma once
