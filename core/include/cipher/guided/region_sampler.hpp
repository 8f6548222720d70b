#pragma once

// Sampling inside a robot's region path (CIPHER phase 3), shared by the region-guided planners:
// the geometric RRT-Connect of planDiskPath and the OMPL control planner of kino-cipher.

#include <Eigen/Core>
#include <cstddef>
#include <functional>

#include "cipher/guided/guided_path.hpp"
#include "cipher/kinodynamic/control_planner.hpp"
#include "cipher/model/problem.hpp"

namespace cipher {

/// Random numbers uniform in [0, 1); the only source of randomness of the functions below.
using Uniform01 = std::function<double()>;

/// The cell of `guide` (non-empty) that a guided sample drawn with `u` in [0, 1) goes to.
///
/// Weighting: every cell of the region path has the same weight, whatever its position along the
/// path or its size (cell k with probability 1 / cells). This is the limiting case of "cells
/// later on the path no less often than earlier ones": a tree grows from the start, so the early
/// cells already hold its nodes and need no extra pull, while weighting cells by area would starve
/// the small refined cells where the path squeezes through a passage. Index = floor(cells * u),
/// which is exactly what OMPL's RNG::uniformInt(0, cells - 1) computes from the same uniform.
std::size_t guideCellIndex(const RegionGuide& guide, double u);

/// A point uniform in the cell guideCellIndex() picks (three numbers of `uniform01`: the cell,
/// then x, then y). `guide.cells` must not be empty.
Eigen::Vector2d sampleGuideCell(const RegionGuide& guide, const Uniform01& uniform01);

/// A guided position: with probability `guide.bias` sampleGuideCell(), otherwise uniform in the
/// workspace bounds (so the planner is never confined); always uniform when the guide is empty.
/// Draws first the bias decision, then the point. This is the rule of both guided planners:
/// planDiskPath's sampler and, through guideControlPlanner(), planControl's state sampler.
Eigen::Vector2d sampleGuided(const RegionGuide& guide, const Workspace& workspace,
                             const Uniform01& uniform01);

/// Makes planControl sample as sampleGuided() does: its position sampler draws sampleGuideCell()
/// of a copy of `guide` and its bias share is `guide.bias` (planControl draws the uniform share
/// from the workspace itself). Leaves `options` unguided when the guide is empty.
void guideControlPlanner(kino::ControlPlanningOptions& options, const RegionGuide& guide);

}  // namespace cipher
