// Opening libOSMesa at the first GL context (see gl_api.hpp).

#define LOOKOUT_GL_LOADER 1
#include "lookout/render/gl_api.hpp"

#include <dlfcn.h>

#include <atomic>
#include <stdexcept>
#include <string>

namespace lookout::render {

namespace {

std::atomic<bool> loaded{false};

// The runtime name first (libosmesa6), the development link as a fallback.
void* openLibrary() {
  for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
    if (void* handle = dlopen(name, RTLD_NOW | RTLD_LOCAL)) return handle;
  }
  const char* why = dlerror();
  throw std::runtime_error(std::string("frames need OSMesa, and libOSMesa.so.8 cannot be opened") +
                           (why ? std::string(": ") + why : std::string()) + " (install libosmesa6)");
}

}  // namespace

const GlApi& loadGlApi() {
  static const GlApi api = [] {
    void* library = openLibrary();  // kept open for the life of the process
    GlApi table;
#define LOOKOUT_GL_RESOLVE(name)                                                                      \
  table.name = reinterpret_cast<decltype(table.name)>(dlsym(library, #name));                         \
  if (!table.name) throw std::runtime_error("libOSMesa has no " #name " (Mesa too old for Lookout)");
    LOOKOUT_GL_FUNCTIONS(LOOKOUT_GL_RESOLVE)
#undef LOOKOUT_GL_RESOLVE
    loaded = true;
    return table;
  }();
  return api;
}

bool glLoaded() { return loaded; }

}  // namespace lookout::render
