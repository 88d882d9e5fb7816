#pragma once
// The one place that includes OpenGL: legacy fixed-function GL plus the
// framebuffer-object entry points, which libOSMesa exports directly (so no
// loader is needed). Only render/*.cpp include this; no public header does.

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
