// Making the folders an output needs, as `mkdir -p` would: a user who asks for
// `--out renders/room1` expects the missing `renders/` to be made. Only what cannot be made is
// refused, naming the folder and why (a file in its place, no permission, a read-only disk).
#pragma once

#include <filesystem>
#include <vector>

namespace radbake {

// Creates `folder` and each missing folder above it. Returns the folders it made, outermost first,
// so a caller whose work then fails can take them away again (remove_made_folders). Throws
// std::runtime_error "cannot make folder X for OUTPUT: why" naming the first one it could not make;
// the folders it made before that are removed again first.
std::vector<std::filesystem::path> make_missing_folders(const std::filesystem::path& folder, const std::filesystem::path& output);

// Removes what make_missing_folders made, innermost first, each only while it is empty: a folder
// something else has written into since is left as it is.
void remove_made_folders(const std::vector<std::filesystem::path>& made);

}  // namespace radbake
