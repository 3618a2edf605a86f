#include <dlfcn.h>

#include <mutex>
#include <stdexcept>
#include <string>

#include "gl.h"

namespace stplan::render::internal {

void loadOpenGl() {
  static std::once_flag once;
  static std::string error;
  std::call_once(once, [] {
    // RTLD_GLOBAL: Mesa's drivers resolve symbols of libOSMesa itself.
    void* lib = dlopen(STPLAN_OSMESA_SONAME, RTLD_NOW | RTLD_GLOBAL);
    if (!lib) {
      error = std::string("OSMesa: cannot open ") + STPLAN_OSMESA_SONAME + " (" + dlerror() +
              "); install Debian's libosmesa6";
      return;
    }
#define STPLAN_GL_RESOLVE(name)                                                           \
  name = reinterpret_cast<decltype(name)>(dlsym(lib, #name));                             \
  if (!name && error.empty()) error = std::string("OSMesa: ") + STPLAN_OSMESA_SONAME + " has no " #name;
    STPLAN_GL_FUNCTIONS(STPLAN_GL_RESOLVE)
#undef STPLAN_GL_RESOLVE
  });
  if (!error.empty()) throw std::runtime_error(error);
}

}  // namespace stplan::render::internal
