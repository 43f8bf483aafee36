// Keeping the OpenGL driver loaded in sanitizer builds (window/leak_check.hpp).
#include "window/leak_check.hpp"

#if defined(__SANITIZE_ADDRESS__)
#include <dlfcn.h>
#include <link.h>

#include <cstddef>
#endif

namespace iwdsim::window {

void pin_loaded_libraries_for_leak_check() {
#if defined(__SANITIZE_ADDRESS__)
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void*) -> int {
        // The main program has an empty name; the vDSO has no file to open.
        if (info->dlpi_name && info->dlpi_name[0] == '/') {
          // RTLD_NOLOAD: only a library already loaded; the handle it takes is never closed.
          dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
        }
        return 0;
      },
      nullptr);
#endif
}

}  // namespace iwdsim::window
