// What this build of iwdsim is (iwdsim --version, campaign folders): set at build time by
// cmake/build_id.cmake, never read from the running executable (under a Python interpreter
// /proc/self/exe is the interpreter).
#pragma once

namespace iwdsim::io {

/// iwdsim's version (CMake's PROJECT_VERSION), e.g. "0.1.0".
const char* version();

/// SHA-256 (64 hex digits) of every source file under src/ and of the build's configuration
/// (compiler, build type, flags, options, SUNDIALS version): two builds with the same id give
/// the same results. A campaign folder is resumed only by the build that started it.
const char* build_id();

/// The git commit the sources came from (40 hex digits, "-modified" appended when the checkout
/// had changes), or "unknown" outside a git checkout. Not part of build_id().
const char* build_commit();

}  // namespace iwdsim::io
