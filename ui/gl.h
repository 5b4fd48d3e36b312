#pragma once
// OpenGL 3.3 core without a loader library: Mesa's and NVIDIA's libGL on Linux export every
// core entry point, so the prototypes of glext.h link directly.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
