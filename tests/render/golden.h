#pragma once

#include <gtest/gtest.h>

#include <string>

#include "render/image.h"
#include "render/image_compare.h"

namespace teleopsim::render::test {

// Compares `actual` with tests/render/golden/<name>.png. A missing golden fails. With
// UPDATE_GOLDENS=1 in the environment the golden (and golden/RENDERER.txt, the GL_RENDERER and
// GL_VERSION of the current context) is rewritten instead. On a mismatch the actual, expected
// and amplified diff images are written under the build folder and their paths printed.
::testing::AssertionResult MatchesGolden(const Image& actual, const std::string& name,
                                         const CompareTolerance& tolerance);

}  // namespace teleopsim::render::test
