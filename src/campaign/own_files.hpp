// The files a campaign writes and reads back (docs/campaigns.md §3): campaign-state.json, the job
// records in rows/, an earlier merge's campaign.json. Each may be damaged (a full disk, an edit,
// a crash of another program) or foreign, so each is read as input, through io's one JSON reader
// (io/json_file.hpp: a regular file of bounded size opened without blocking, parse errors at
// their line and column, typed getters naming file and key); a symbolic link in its place is
// refused too, since iwdsim writes these files in place. Every problem is io::InputError (exit
// status 2) naming the file and the key.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "io/json_file.hpp"

namespace iwdsim::campaign {

/// Reads a file the campaign wrote: `what` it must be, with its article ("a campaign-state.json
/// written by iwdsim campaign"), `hint` what to do about a refusal ("" for none).
io::JsonDocument read_own_json(const std::filesystem::path& file, const std::string& what,
                               const std::string& hint, std::uintmax_t max_bytes);

/// Why `p` is not a regular file, as lstat sees it ("a fifo (named pipe)", "a symbolic link",
/// "a folder"); "" when it is one, "absent" when there is nothing.
std::string not_regular(const std::filesystem::path& p);

}  // namespace iwdsim::campaign
