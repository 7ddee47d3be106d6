#pragma once

#include <string_view>

namespace teleopsim::app {

// The project version (CMake's project(VERSION)), baked in at build time.
std::string_view Version();

// `git describe --always --dirty` of the source tree when the binary was built, or "unknown"
// when it was built outside a git checkout. Never read at run time: an installed binary has no
// source tree to ask.
std::string_view Revision();

}  // namespace teleopsim::app
