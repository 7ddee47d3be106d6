#pragma once

// GL 3.3 core entry points, linked directly from the context library (libOSMesa exports every
// GL function; the GUI links libGL instead, never both).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
