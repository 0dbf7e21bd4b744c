// A folder held by one process at a time (folder_lock.hpp).

#include "grainlab/base/folder_lock.hpp"

#include "grainlab/base/errors.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

namespace grainlab {

namespace {
/// The folder opened and locked, or -1 with errno set (EWOULDBLOCK: another process holds it).
int lock(const std::filesystem::path& folder) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return -1;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return fd;
    // A file system without locks (some network mounts): the folder is used unlocked.
    if (errno == ENOLCK || errno == EOPNOTSUPP) return fd;
    const int error = errno;
    ::close(fd);
    errno = error;
    return -1;
}
} // namespace

FolderLock::FolderLock(const std::filesystem::path& folder) : fd_(lock(folder)) {
    if (fd_ >= 0) return;
    if (errno == EWOULDBLOCK)
        throw SetupError(fmt::format("{}: another grainlab process is writing it (a run or a "
                                     "resume); wait for it to end or choose another folder",
                                     folder.string()));
    throw SetupError(
        fmt::format("{}: cannot be locked: {}", folder.string(), std::strerror(errno)));
}

FolderLock::~FolderLock() {
    if (fd_ >= 0) ::close(fd_); // closing drops the lock
}

bool FolderLock::held_elsewhere(const std::filesystem::path& folder) {
    const int fd = lock(folder);
    if (fd >= 0) {
        ::close(fd);
        return false;
    }
    return errno == EWOULDBLOCK;
}

} // namespace grainlab
