// Keeping the OpenGL driver loaded in sanitizer builds, so that LeakSanitizer can name it
// (docs/drive.md, "Tests").
#pragma once

namespace iwdsim::window {

/// In AddressSanitizer builds, marks every shared library loaded at this moment as never to be
/// unloaded (`RTLD_NODELETE`); elsewhere does nothing. Call it before SDL destroys a window or
/// quits, which is when it unloads the OpenGL driver.
///
/// Mesa's EGL unloads its driver (`swrast_dri.so`, with llvmpipe and LLVM) when the display is
/// terminated. Blocks the driver allocated and keeps until exit are then reported from
/// "<unknown module>", which no suppression in tests/lsan.supp can match. With the driver
/// pinned, its stacks keep their module names and the suppressions apply; the project's own
/// allocations are checked as everywhere else.
void pin_loaded_libraries_for_leak_check();

}  // namespace iwdsim::window
