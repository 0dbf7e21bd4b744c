#pragma once
// A folder held by one process at a time: an advisory lock (flock) on the folder itself, which
// the system drops when the process ends however it ends, so no lock file is left behind. On a
// file system without locks (some network mounts) the folder is used unlocked.

#include <filesystem>

namespace grainlab {

class FolderLock {
  public:
    /// Locks `folder` (which must exist) for this object's life; throws SetupError naming it
    /// when another process holds it.
    explicit FolderLock(const std::filesystem::path& folder);
    ~FolderLock();
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;

    /// Whether another process holds `folder` now.
    static bool held_elsewhere(const std::filesystem::path& folder);

  private:
    int fd_ = -1;
};

} // namespace grainlab
