// iwdsim's version (src/io/build_info.hpp); build_id() and build_commit() are generated at
// build time (cmake/build_id.cmake).
#include "io/build_info.hpp"

#ifndef IWDSIM_VERSION
#define IWDSIM_VERSION "unknown"
#endif

namespace iwdsim::io {

const char* version() {
  return IWDSIM_VERSION;
}

}  // namespace iwdsim::io
