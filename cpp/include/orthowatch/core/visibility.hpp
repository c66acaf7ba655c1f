// SPDX-License-Identifier: MIT
// orthowatch — the two visibility models (docs/definitions.md): under "rect" p sees q iff the
// closed axis-parallel rectangle with diagonal pq lies in P; under "axis" iff pq is horizontal or
// vertical and lies in P.
#pragma once

#include <string>

#include "errors.hpp"

namespace orthowatch {

enum class visibility { rect, axis };

inline const char* visibility_name(visibility v) { return v == visibility::rect ? "rect" : "axis"; }

inline visibility parse_visibility(const std::string& name) {
  if (name == "rect") return visibility::rect;
  if (name == "axis") return visibility::axis;
  throw invalid_argument_error("unknown visibility model '" + name + "' (expected 'rect' or 'axis')");
}

}  // namespace orthowatch
