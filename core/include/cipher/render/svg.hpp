#pragma once

#include <string>
#include <string_view>

#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"

namespace cipher {

struct SvgOptions {
  double pixelsPerMeter = 12.0;
  double animationSpeed = 4.0;  ///< plan seconds per animation second
  bool animate = true;
};

/// An SVG picture of the workspace, obstacles, starts (solid) and goals (dashed) as footprints,
/// each robot's path in its own colour and, when `plan` has trajectories, the robots moving
/// along them as a looping SMIL animation that plays in a browser. `plan` may be null.
std::string renderSvg(const Problem& problem, const Plan* plan, const SvgOptions& options = {});

/// Escapes text for SVG/XML element content and attribute values (control characters dropped).
std::string escapeXml(std::string_view text);

}  // namespace cipher
