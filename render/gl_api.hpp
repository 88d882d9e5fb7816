#pragma once
// The one place that includes OpenGL: legacy fixed-function GL plus the
// framebuffer-object entry points and OSMesa's own. Only render/*.cpp
// include this; no public header does.
//
// Why a loader: libOSMesa brings LLVM with it, and linking it costs every
// process about 90 ms at start (measured: an empty C program linked with
// -lOSMesa takes 97-121 ms, without 5-6 ms), though most runs draw no frame.
// So libOSMesa is not linked; glApi() opens it with dlopen the first time a
// GL context is made, and the macros below send every gl* and OSMesa* call
// through its table (the way GL loaders such as GLAD do). A run without
// --video or --frames, and a sweep, never load it.

#define GL_GLEXT_PROTOTYPES 1  // declarations only: decltype() takes their types
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

// Every entry point Lookout calls. Adding a call means adding its name here.
#define LOOKOUT_GL_FUNCTIONS(X)                                                                            \
  X(OSMesaCreateContextAttribs) X(OSMesaDestroyContext) X(OSMesaMakeCurrent) X(OSMesaGetCurrentContext)    \
  X(glBegin) X(glEnd) X(glVertex2d) X(glColor4f) X(glTexCoord2f) X(glRectd) X(glEnable) X(glDisable)        \
  X(glHint) X(glLineWidth) X(glBlendFuncSeparate) X(glClearColor) X(glClear) X(glViewport) X(glMatrixMode)  \
  X(glLoadIdentity) X(glOrtho) X(glGetIntegerv) X(glGetString) X(glPixelStorei) X(glReadPixels)             \
  X(glEnableClientState) X(glDisableClientState) X(glVertexPointer) X(glColorPointer) X(glDrawArrays)       \
  X(glGenTextures) X(glDeleteTextures) X(glBindTexture) X(glTexParameteri) X(glTexImage2D) X(glTexEnvi)     \
  X(glGenerateMipmap) X(glGenFramebuffers) X(glDeleteFramebuffers) X(glBindFramebuffer)                     \
  X(glGenRenderbuffers) X(glDeleteRenderbuffers) X(glBindRenderbuffer) X(glRenderbufferStorage)             \
  X(glRenderbufferStorageMultisample) X(glFramebufferRenderbuffer) X(glCheckFramebufferStatus)              \
  X(glBlitFramebuffer)

namespace lookout::render {

struct GlApi {
#define LOOKOUT_GL_MEMBER(name) decltype(&::name) name = nullptr;
  LOOKOUT_GL_FUNCTIONS(LOOKOUT_GL_MEMBER)
#undef LOOKOUT_GL_MEMBER
};

// Opens libOSMesa and resolves every entry point, once per process. Throws
// std::runtime_error naming the library or the missing function (install
// libosmesa6).
const GlApi& loadGlApi();

inline const GlApi& glApi() {
  static const GlApi& api = loadGlApi();
  return api;
}

// True once loadGlApi() has opened the library (for tests of the lazy load).
bool glLoaded();

}  // namespace lookout::render

#ifndef LOOKOUT_GL_LOADER
#define LOOKOUT_GL_CALL(name) ::lookout::render::glApi().name
#define OSMesaCreateContextAttribs LOOKOUT_GL_CALL(OSMesaCreateContextAttribs)
#define OSMesaDestroyContext LOOKOUT_GL_CALL(OSMesaDestroyContext)
#define OSMesaMakeCurrent LOOKOUT_GL_CALL(OSMesaMakeCurrent)
#define OSMesaGetCurrentContext LOOKOUT_GL_CALL(OSMesaGetCurrentContext)
#define glBegin LOOKOUT_GL_CALL(glBegin)
#define glEnd LOOKOUT_GL_CALL(glEnd)
#define glVertex2d LOOKOUT_GL_CALL(glVertex2d)
#define glColor4f LOOKOUT_GL_CALL(glColor4f)
#define glTexCoord2f LOOKOUT_GL_CALL(glTexCoord2f)
#define glRectd LOOKOUT_GL_CALL(glRectd)
#define glEnable LOOKOUT_GL_CALL(glEnable)
#define glDisable LOOKOUT_GL_CALL(glDisable)
#define glHint LOOKOUT_GL_CALL(glHint)
#define glLineWidth LOOKOUT_GL_CALL(glLineWidth)
#define glBlendFuncSeparate LOOKOUT_GL_CALL(glBlendFuncSeparate)
#define glClearColor LOOKOUT_GL_CALL(glClearColor)
#define glClear LOOKOUT_GL_CALL(glClear)
#define glViewport LOOKOUT_GL_CALL(glViewport)
#define glMatrixMode LOOKOUT_GL_CALL(glMatrixMode)
#define glLoadIdentity LOOKOUT_GL_CALL(glLoadIdentity)
#define glOrtho LOOKOUT_GL_CALL(glOrtho)
#define glGetIntegerv LOOKOUT_GL_CALL(glGetIntegerv)
#define glGetString LOOKOUT_GL_CALL(glGetString)
#define glPixelStorei LOOKOUT_GL_CALL(glPixelStorei)
#define glReadPixels LOOKOUT_GL_CALL(glReadPixels)
#define glEnableClientState LOOKOUT_GL_CALL(glEnableClientState)
#define glDisableClientState LOOKOUT_GL_CALL(glDisableClientState)
#define glVertexPointer LOOKOUT_GL_CALL(glVertexPointer)
#define glColorPointer LOOKOUT_GL_CALL(glColorPointer)
#define glDrawArrays LOOKOUT_GL_CALL(glDrawArrays)
#define glGenTextures LOOKOUT_GL_CALL(glGenTextures)
#define glDeleteTextures LOOKOUT_GL_CALL(glDeleteTextures)
#define glBindTexture LOOKOUT_GL_CALL(glBindTexture)
#define glTexParameteri LOOKOUT_GL_CALL(glTexParameteri)
#define glTexImage2D LOOKOUT_GL_CALL(glTexImage2D)
#define glTexEnvi LOOKOUT_GL_CALL(glTexEnvi)
#define glGenerateMipmap LOOKOUT_GL_CALL(glGenerateMipmap)
#define glGenFramebuffers LOOKOUT_GL_CALL(glGenFramebuffers)
#define glDeleteFramebuffers LOOKOUT_GL_CALL(glDeleteFramebuffers)
#define glBindFramebuffer LOOKOUT_GL_CALL(glBindFramebuffer)
#define glGenRenderbuffers LOOKOUT_GL_CALL(glGenRenderbuffers)
#define glDeleteRenderbuffers LOOKOUT_GL_CALL(glDeleteRenderbuffers)
#define glBindRenderbuffer LOOKOUT_GL_CALL(glBindRenderbuffer)
#define glRenderbufferStorage LOOKOUT_GL_CALL(glRenderbufferStorage)
#define glRenderbufferStorageMultisample LOOKOUT_GL_CALL(glRenderbufferStorageMultisample)
#define glFramebufferRenderbuffer LOOKOUT_GL_CALL(glFramebufferRenderbuffer)
#define glCheckFramebufferStatus LOOKOUT_GL_CALL(glCheckFramebufferStatus)
#define glBlitFramebuffer LOOKOUT_GL_CALL(glBlitFramebuffer)
#endif
