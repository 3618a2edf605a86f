// The one place that includes the OpenGL and OSMesa headers. libOSMesa
// exports every GL entry point itself, so the prototypes are used directly
// (no loader, no GetProcAddress).
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
