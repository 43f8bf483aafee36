// Output paths checked before any work (docs/interface.md, "Errors"): a run that cannot write
// its result is refused at once (exit status 2), not after its simulation.
#pragma once

#include <filesystem>
#include <string>

namespace iwdsim::io {

/// Checks that `-o DIR` can be written: a name the file system takes, its nearest existing
/// ancestor a folder this user may write into, and DIR itself (when it exists) a writable
/// folder. Throws InputError naming the path and why. What DIR may hold is ResultDir's check.
void check_output_folder(const std::filesystem::path& dir);

/// The same for an output file (`iwdsim route -o ROUTE.csv`, `--xodr`): not a folder, and its
/// folder writable (it is written beside, under a temporary name, and renamed). `option` is
/// the command-line option that names it, for the message and its hint.
void check_output_file(const std::filesystem::path& file, const std::string& option);

}  // namespace iwdsim::io
