#pragma once
/// \file The OSMesa and OpenGL entry points the renderer uses, loaded from libOSMesa with dlopen on first use, so a
/// process that never renders (run, sweep, bench, the tests that do not draw) never maps Mesa and LLVM: mapping and
/// relocating them costs about 60 ms of CPU at every start.
#include <GL/gl.h>
#include <GL/osmesa.h>

namespace hw {

/// Function pointers into libOSMesa (which exports the gl* functions too), one per entry point used.
struct GlApi {
  decltype(&::OSMesaCreateContextExt) CreateContextExt;    ///< OSMesaCreateContextExt
  decltype(&::OSMesaDestroyContext) DestroyContext;        ///< OSMesaDestroyContext
  decltype(&::OSMesaMakeCurrent) MakeCurrent;              ///< OSMesaMakeCurrent
  decltype(&::OSMesaGetCurrentContext) GetCurrentContext;  ///< OSMesaGetCurrentContext
  decltype(&::OSMesaPixelStore) PixelStore;                ///< OSMesaPixelStore
  decltype(&::glVertexPointer) VertexPointer;              ///< glVertexPointer
  decltype(&::glColorPointer) ColorPointer;                ///< glColorPointer
  decltype(&::glDrawArrays) DrawArrays;                    ///< glDrawArrays
  decltype(&::glViewport) Viewport;                        ///< glViewport
  decltype(&::glMatrixMode) MatrixMode;                    ///< glMatrixMode
  decltype(&::glLoadIdentity) LoadIdentity;                ///< glLoadIdentity
  decltype(&::glOrtho) Ortho;                              ///< glOrtho
  decltype(&::glDisable) Disable;                          ///< glDisable
  decltype(&::glEnable) Enable;                            ///< glEnable
  decltype(&::glBlendFunc) BlendFunc;                      ///< glBlendFunc
  decltype(&::glClearColor) ClearColor;                    ///< glClearColor
  decltype(&::glClear) Clear;                              ///< glClear
  decltype(&::glEnableClientState) EnableClientState;      ///< glEnableClientState
  decltype(&::glScissor) Scissor;                          ///< glScissor
  decltype(&::glFinish) Finish;                            ///< glFinish
};

/// The entry points, loaded on the first call (thread-safe); throws std::runtime_error naming the library and the
/// missing symbol (or dlerror's text) if libOSMesa cannot be loaded.
const GlApi& gl_api();

}  // namespace hw
