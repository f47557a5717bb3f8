#include "render/gl_api.hpp"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace hw {
namespace {

// The runtime library of Debian's libosmesa6 first; the development symlink as a fallback.
constexpr const char* kLibraries[] = {"libOSMesa.so.8", "libOSMesa.so"};

template <class F>
void resolve(void* lib, F& slot, const char* name) {
  void* p = dlsym(lib, name);
  if (!p) throw std::runtime_error(std::string("OSMesa: libOSMesa has no symbol ") + name);
  slot = reinterpret_cast<F>(p);
}

GlApi load() {
  void* lib = nullptr;
  std::string errors;
  for (const char* name : kLibraries) {
    lib = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (lib) break;
    const char* e = dlerror();
    errors += std::string(errors.empty() ? "" : "; ") + (e ? e : name);
  }
  if (!lib) throw std::runtime_error("OSMesa: cannot load libOSMesa (install libosmesa6): " + errors);
  GlApi a{};
  resolve(lib, a.CreateContextExt, "OSMesaCreateContextExt");
  resolve(lib, a.DestroyContext, "OSMesaDestroyContext");
  resolve(lib, a.MakeCurrent, "OSMesaMakeCurrent");
  resolve(lib, a.GetCurrentContext, "OSMesaGetCurrentContext");
  resolve(lib, a.PixelStore, "OSMesaPixelStore");
  resolve(lib, a.VertexPointer, "glVertexPointer");
  resolve(lib, a.ColorPointer, "glColorPointer");
  resolve(lib, a.DrawArrays, "glDrawArrays");
  resolve(lib, a.Viewport, "glViewport");
  resolve(lib, a.MatrixMode, "glMatrixMode");
  resolve(lib, a.LoadIdentity, "glLoadIdentity");
  resolve(lib, a.Ortho, "glOrtho");
  resolve(lib, a.Disable, "glDisable");
  resolve(lib, a.Enable, "glEnable");
  resolve(lib, a.BlendFunc, "glBlendFunc");
  resolve(lib, a.ClearColor, "glClearColor");
  resolve(lib, a.Clear, "glClear");
  resolve(lib, a.EnableClientState, "glEnableClientState");
  resolve(lib, a.Scissor, "glScissor");
  resolve(lib, a.Finish, "glFinish");
  return a;  // the library stays loaded for the life of the process
}

}  // namespace

const GlApi& gl_api() {
  static const GlApi api = load();
  return api;
}

}  // namespace hw
