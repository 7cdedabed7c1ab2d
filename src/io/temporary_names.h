// What the atomic file writes, the staged output folders and their lock share: temporary names
// beside the final one, syncing a folder so that renames in it survive a crash, and the folder a
// path names.
#pragma once

#include <filesystem>
#include <string>

namespace stsopt::io {

// Six random letters and digits, for a "NAME.tmp-XXXXXX" beside NAME.
std::string TemporarySuffix();

// fsync of a folder, so that the entries just renamed or created in it survive a crash; 0 or
// the errno. EINVAL (a file system that cannot sync a folder: some network and FUSE ones)
// counts as done.
int SyncDirectory(const std::filesystem::path& folder);

// The folder a path is in ("." for a bare name).
std::filesystem::path FolderOf(const std::string& path);

// `directory` made absolute ("" is the working folder), with links resolved as far as it
// exists: a link to a folder names the folder, whose replacement would otherwise leave it behind.
std::filesystem::path ResolvedFolder(const std::string& directory);

}  // namespace stsopt::io
