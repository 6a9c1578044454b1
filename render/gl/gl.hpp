#pragma once
// The GL API as render/ sees it: core-profile prototypes, resolved at link time by the executable's one
// GL provider (libOSMesa headless, libGL in the editor).
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
