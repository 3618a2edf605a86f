// The one place that includes the OpenGL and OSMesa headers. libOSMesa is
// opened at run time (dlopen) when the first GL context is made, not linked:
// it brings LLVM's dozens of shared libraries, which every stplan process
// would otherwise load at start-up although only rendering needs them.
//
// Every entry point the renderer uses is a function pointer of the same name
// in namespace stplan::render, which hides the header's declaration for the
// code inside that namespace: call sites read as plain GL.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1  // declarations only: their types name the pointers below
#endif
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#define STPLAN_GL_FUNCTIONS(X)                                                                          \
  X(OSMesaCreateContextAttribs) X(OSMesaDestroyContext) X(OSMesaGetCurrentContext) X(OSMesaMakeCurrent) \
  X(glBegin) X(glBindFramebuffer) X(glBindRenderbuffer) X(glBindTexture) X(glBlendFuncSeparate)         \
  X(glBlitFramebuffer) X(glCheckFramebufferStatus) X(glClear) X(glClearColor) X(glClearDepth)           \
  X(glColor4ub) X(glColorPointer) X(glDeleteFramebuffers) X(glDeleteRenderbuffers) X(glDeleteTextures)  \
  X(glDepthFunc) X(glDepthMask) X(glDisable) X(glDisableClientState) X(glDrawArrays) X(glEnable)        \
  X(glEnableClientState) X(glEnd) X(glFramebufferRenderbuffer) X(glGenFramebuffers)                    \
  X(glGenRenderbuffers) X(glGenTextures) X(glGetError) X(glGetIntegerv)                                \
  X(glGetRenderbufferParameteriv) X(glGetString) X(glLineWidth) X(glLoadIdentity) X(glLoadMatrixf)      \
  X(glMatrixMode) X(glOrtho) X(glPixelStorei) X(glPolygonOffset) X(glReadPixels)                       \
  X(glRenderbufferStorage) X(glRenderbufferStorageMultisample) X(glScalef) X(glScissor)                 \
  X(glTexCoordPointer) X(glTexEnvi) X(glTexImage2D) X(glTexParameteri) X(glVertex3d)                   \
  X(glVertexPointer) X(glViewport)

namespace stplan::render {

#define STPLAN_GL_POINTER(name) inline decltype(&::name) name = nullptr;
STPLAN_GL_FUNCTIONS(STPLAN_GL_POINTER)
#undef STPLAN_GL_POINTER

namespace internal {
/// Opens libOSMesa and resolves every pointer above, once per process (thread
/// safe). Throws std::runtime_error naming the library or the missing symbol.
void loadOpenGl();
}  // namespace internal

}  // namespace stplan::render
