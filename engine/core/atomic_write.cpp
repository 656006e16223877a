#include "core/atomic_write.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <string>
#include <system_error>

#include "core/error.hpp"

namespace vs {
namespace fs = std::filesystem;

namespace {

// Together with the process id this makes temporary names unique across threads and
// processes; O_EXCL below catches the rest (a stale file from a dead process with our pid).
std::atomic<uint64_t> temporaryCounter{0};

std::string osReason(int error) {
    return std::error_code(error, std::generic_category()).message();
}

/// Closes a POSIX descriptor on every path out of a scope.
class FileDescriptor {
public:
    explicit FileDescriptor(int fd) : fd_(fd) {}
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    ~FileDescriptor() {
        if (fd_ >= 0) {
            ::close(fd_);
        }
    }
    int get() const { return fd_; }
    /// Closes now so that a failing close (which can report a lost write) is seen.
    int close() {
        int result = ::close(fd_);
        fd_ = -1;
        return result;
    }

private:
    int fd_;
};

fs::path directoryOf(const fs::path& target) {
    fs::path directory = target.parent_path();
    return directory.empty() ? fs::path(".") : directory;
}

/// Creates an empty temporary file that nobody else owns and returns its path.
fs::path createTemporary(const fs::path& target) {
    const std::string name = target.filename().string();
    const std::string extension = target.extension().string();
    constexpr int kAttempts = 100;
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
        const uint64_t n = temporaryCounter.fetch_add(1, std::memory_order_relaxed);
        const fs::path temporary =
            target.parent_path() / fmt::format(".{}.tmp-{}-{}{}", name, ::getpid(), n, extension);
        FileDescriptor fd(::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666));
        if (fd.get() >= 0) {
            return temporary;
        }
        if (errno != EEXIST) {
            fail("cannot write '{}': cannot create a file in directory '{}': {}", target.string(),
                 directoryOf(target).string(), osReason(errno));
        }
    }
    fail("cannot write '{}': {} temporary names in '{}' were all taken", target.string(), kAttempts,
         directoryOf(target).string());
}

/// Without this, a crash shortly after the rename can leave an empty file under the target's
/// name on file systems that commit the rename before the data.
void syncFile(const fs::path& temporary, const fs::path& target) {
    FileDescriptor fd(::open(temporary.c_str(), O_RDONLY | O_CLOEXEC));
    if (fd.get() < 0) {
        fail("cannot write '{}': the writer left no temporary file '{}': {}", target.string(),
             temporary.string(), osReason(errno));
    }
    if (::fsync(fd.get()) != 0) {
        fail("cannot write '{}': flushing '{}' to disk failed: {}", target.string(),
             temporary.string(), osReason(errno));
    }
}

/// Makes the rename itself durable. Best effort: some file systems refuse fsync on a directory,
/// and by now the new file is complete and in place either way.
void syncDirectory(const fs::path& directory) {
    FileDescriptor fd(::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (fd.get() >= 0) {
        ::fsync(fd.get());
    }
}

}  // namespace

void writeFileAtomically(const fs::path& target,
                         const std::function<void(const fs::path& temporary)>& writeTo) {
    if (!target.has_filename()) {
        fail("cannot write '{}': the path names a directory, not a file", target.string());
    }
    const fs::path temporary = createTemporary(target);
    try {
        writeTo(temporary);
        syncFile(temporary, target);
        if (::rename(temporary.c_str(), target.c_str()) != 0) {
            fail("cannot write '{}': renaming '{}' into place failed: {}", target.string(),
                 temporary.string(), osReason(errno));
        }
    } catch (...) {
        std::error_code ignored;  // the original exception is the one worth reporting
        fs::remove(temporary, ignored);
        throw;
    }
    syncDirectory(directoryOf(target));
}

void writeTextFileAtomically(const fs::path& target, std::string_view text) {
    writeFileAtomically(target, [&](const fs::path& temporary) {
        FileDescriptor fd(::open(temporary.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC));
        if (fd.get() < 0) {
            fail("cannot write '{}': cannot open '{}': {}", target.string(), temporary.string(),
                 osReason(errno));
        }
        size_t written = 0;
        while (written < text.size()) {
            const ssize_t n = ::write(fd.get(), text.data() + written, text.size() - written);
            if (n < 0) {
                if (errno == EINTR) {
                    continue;
                }
                fail("cannot write '{}': writing '{}' failed: {}", target.string(),
                     temporary.string(), osReason(errno));
            }
            written += static_cast<size_t>(n);
        }
        if (fd.close() != 0) {
            fail("cannot write '{}': closing '{}' failed: {}", target.string(), temporary.string(),
                 osReason(errno));
        }
    });
}

}  // namespace vs
