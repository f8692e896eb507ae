// `--display window` in the CLI: loads the preview window module (display_window_module.hpp) from
// next to the executable or from the installed library folder, once, and keeps it loaded for the
// life of the process (the window's code lives in it).
#include <dlfcn.h>

#include <string>

#include "display_window_module.hpp"
#include "gazelight/platform/companion_file.hpp"
#include "gazelight/platform/display_restore.hpp"
#include "gazelight/platform/display_sdl.hpp"

namespace gazelight::platform {
namespace {

Result<const WindowModule*> load_window_module() {
#if GAZELIGHT_HAS_WINDOW_MODULE
  // The build tree puts the module next to the CLI; an installed tree in <prefix>/lib/gazelight.
  const CompanionSearch search =
      find_companion_file(kWindowModuleFile, {".", GAZELIGHT_INSTALLED_WINDOW_MODULE_FROM_BINDIR});
  if (search.found.empty()) {
    return Error{
        std::string(kWindowModuleFile) + " not found (looked for " + describe_tried(search) +
        "): the preview window is that module, built where SDL2 is found (libsdl2-dev) and installed "
        "with gazelight by cmake --install"};
  }
  const std::string path = search.found.string();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    return Error{"cannot load " + path + ": " + (why != nullptr ? why : "unknown dlopen error") +
                 " (the preview window needs SDL2: install libsdl2-2.0-0)"};
  }
  auto* entry = reinterpret_cast<const WindowModule* (*)()>(dlsym(handle, kWindowModuleEntry));
  const WindowModule* module = entry != nullptr ? entry() : nullptr;
  if (module == nullptr || module->version != kWindowModuleVersion || module->open == nullptr) {
    dlclose(handle);
    return Error{path + " is not the preview window module of this gazelight (rebuild or reinstall both)"};
  }
  return module;
#else
  return Error{
      std::string("this gazelight was built without SDL2, so it has no preview window (install "
                  "libsdl2-dev, e.g. with tools/install-deps.sh, and configure the build again)")};
#endif
}

}  // namespace

Result<OpenedWindow> open_window_display(std::string_view spec, const DisplayRequest& request) {
  static const Result<const WindowModule*> kLoaded = load_window_module();
  if (!kLoaded.ok()) return Error{"--display '" + std::string(spec) + "': " + kLoaded.error().message};
  // The module has its own copy of the platform code: the CLI's handlers (display_restore.hpp) are
  // the ones that stop the run when the window is closed, so they are installed here.
  install_display_signal_handlers();
  return kLoaded.value()->open(spec, request);
}

}  // namespace gazelight::platform
