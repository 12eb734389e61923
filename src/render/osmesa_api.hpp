#pragma once
// The OSMesa and OpenGL 1.x functions the off-screen renderer calls, taken from Mesa's libOSMesa
// when the first renderer is made instead of linked: a process that draws nothing (a walk
// without --video, a search's evaluation) never loads libOSMesa, nor the LLVM, Z3 and ICU that
// come with it, about 20 ms of every process start.
#include <GL/gl.h>
#include <GL/osmesa.h>

namespace naowalk::render {

// X(name) for each function the renderer calls, by its C name.
// clang-format off
#define NAOWALK_OSMESA_FUNCTIONS(X)                                                           \
  X(OSMesaCreateContextExt) X(OSMesaMakeCurrent) X(OSMesaDestroyContext)                      \
  X(glBegin) X(glEnd) X(glVertex3d) X(glVertex3dv) X(glNormal3dv) X(glColor4f)                \
  X(glEnable) X(glDisable) X(glLineWidth) X(glPointSize) X(glBlendFunc) X(glShadeModel)       \
  X(glLightfv) X(glLightModelfv) X(glColorMaterial) X(glDepthMask) X(glDepthFunc)             \
  X(glGenLists) X(glNewList) X(glEndList) X(glCallList)                                       \
  X(glMatrixMode) X(glLoadMatrixd) X(glLoadIdentity) X(glMultMatrixd) X(glScaled)             \
  X(glPushMatrix) X(glPopMatrix) X(glViewport) X(glClear) X(glClearColor) X(glClearDepth)     \
  X(glFinish)
// clang-format on

// One pointer per function, named as the function and typed by its declaration in Mesa's headers.
struct OsMesaApi {
#define NAOWALK_OSMESA_POINTER(name) decltype(&::name) name = nullptr;
  NAOWALK_OSMESA_FUNCTIONS(NAOWALK_OSMESA_POINTER)
#undef NAOWALK_OSMESA_POINTER
};

// libOSMesa's functions, the library loaded on the first call (from any thread) and kept for the
// process. RenderError naming the library or the function if it cannot be loaded.
const OsMesaApi& LoadedOsMesa();

}  // namespace naowalk::render
