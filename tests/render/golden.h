#pragma once

#include <gtest/gtest.h>

#include <string>

#include "render/image.h"
#include "render/image_compare.h"

namespace teleopsim::render::test {

// What MatchesGolden does, from UPDATE_GOLDENS and UPDATE_GOLDENS_CONFIRM (null: unset).
enum class GoldenAction {
  kCompare,  // UPDATE_GOLDENS unset, empty or 0
  kRewrite,  // UPDATE_GOLDENS=1 and UPDATE_GOLDENS_CONFIRM=yes
  kRefuse,   // anything else: a stray UPDATE_GOLDENS must not turn every golden test into a pass
};
GoldenAction GoldenActionFor(const char* update, const char* confirm);

// Compares `actual` with tests/render/golden/<name>.png. A missing golden fails. With
// UPDATE_GOLDENS=1 and UPDATE_GOLDENS_CONFIRM=yes in the environment the golden (and
// golden/RENDERER.txt, the GL_RENDERER and GL_VERSION of the current context) is rewritten
// instead; UPDATE_GOLDENS alone fails the test and rewrites nothing. On a mismatch the actual,
// expected and amplified diff images are written under the build folder and their paths printed.
::testing::AssertionResult MatchesGolden(const Image& actual, const std::string& name,
                                         const CompareTolerance& tolerance);

}  // namespace teleopsim::render::test
