// SPDX-License-Identifier: Apache-2.0
// src/io/output_file.cpp — temporary file + fsync + rename, write-through, signal clean-up.
#include "src/io/output_file.hpp"

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <random>
#include <system_error>

namespace lanecast {

namespace {

// ---- the signal handler's table of temporary files -------------------------------------------
// A slot is published by writing its path first and setting `used` last, and retired by
// clearing `used` after the rename or unlink, so the handler only ever unlinks complete paths
// (at worst one that was just renamed away, which then no longer exists).
constexpr int kTemporarySlots = 8;
char g_temporary_path[kTemporarySlots][PATH_MAX];
volatile std::sig_atomic_t g_temporary_used[kTemporarySlots];
std::mutex g_slots_mutex;  // between threads only; the handler never takes it

extern "C" void remove_temporaries_and_reraise(int signal_number) {
    for (int i = 0; i < kTemporarySlots; ++i)
        if (g_temporary_used[i]) ::unlink(g_temporary_path[i]);
    ::signal(signal_number, SIG_DFL);
    ::raise(signal_number);  // delivered with the default action when the handler returns
}

void install_signal_handlers() {
    static std::once_flag once;
    std::call_once(once, [] {
        for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
            struct sigaction old {};
            if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
            struct sigaction sa {};
            sa.sa_handler = remove_temporaries_and_reraise;
            sigemptyset(&sa.sa_mask);
            for (int other : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&sa.sa_mask, other);
            ::sigaction(sig, &sa, nullptr);
        }
    });
}

int claim_slot(const std::string& path) {
    if (path.size() >= PATH_MAX) return -1;  // no path the kernel accepts is this long
    install_signal_handlers();
    std::lock_guard<std::mutex> lock(g_slots_mutex);
    for (int i = 0; i < kTemporarySlots; ++i)
        if (!g_temporary_used[i]) {
            std::memcpy(g_temporary_path[i], path.c_str(), path.size() + 1);
            g_temporary_used[i] = 1;
            return i;
        }
    return -1;
}

void release_slot(int slot) {
    if (slot < 0) return;
    std::lock_guard<std::mutex> lock(g_slots_mutex);
    g_temporary_used[slot] = 0;
}

// ---- paths ----------------------------------------------------------------------------------
std::string error_text(int err) { return std::generic_category().message(err); }

// "-", /dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N: the descriptor they stand for.
int standard_stream_alias(const std::string& path) {
    if (path == "-" || path == "/dev/stdout") return 1;
    if (path == "/dev/stderr") return 2;
    for (std::string_view prefix : {"/dev/fd/", "/proc/self/fd/"}) {
        if (path.rfind(prefix, 0) != 0) continue;
        const char* first = path.c_str() + prefix.size();
        const char* last = path.c_str() + path.size();
        int fd = -1;
        const auto [end, ec] = std::from_chars(first, last, fd);
        if (ec == std::errc() && end == last && first != last) return fd;
    }
    return -1;
}

// Follows symlinks (at most 40, like the kernel) to the path that is finally opened or created.
std::string resolve_symlinks(std::string path) {
    for (int hops = 0; hops < 40; ++hops) {
        struct stat st {};
        if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return path;
        std::string link(static_cast<std::size_t>(PATH_MAX), '\0');
        const ssize_t n = ::readlink(path.c_str(), link.data(), link.size());
        if (n < 0) return path;
        link.resize(static_cast<std::size_t>(n));
        const std::filesystem::path next(link);
        path = next.is_absolute() ? link : (std::filesystem::path(path).parent_path() / next).string();
    }
    return path;
}

std::string directory_of(const std::string& path) {
    const std::string dir = std::filesystem::path(path).parent_path().string();
    return dir.empty() ? "." : dir;
}

// Seconds from LANECAST_TEST_PAUSE_BEFORE_RENAME (the test hook described in the header).
unsigned test_pause_before_rename() {
    const char* v = std::getenv("LANECAST_TEST_PAUSE_BEFORE_RENAME");
    return v ? static_cast<unsigned>(std::strtoul(v, nullptr, 10)) : 0u;
}

mode_t creation_mode() {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return 0666 & ~mask;
}

}  // namespace

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
    if (path_.empty()) throw OutputError("lanecast: error: an output path is empty");
    struct stat st {};
    if (const int alias = standard_stream_alias(path_); alias >= 0) {
        fd_ = ::fcntl(alias, F_DUPFD_CLOEXEC, 3);
        if (fd_ < 0) throw OutputError(path_ + ": error: cannot write: descriptor " + std::to_string(alias) + " is not open");
    } else {
        target_ = resolve_symlinks(path_);
        const bool exists = ::stat(target_.c_str(), &st) == 0;
        if (exists && S_ISDIR(st.st_mode)) throw OutputError(path_ + ": error: is a directory");
        if (exists && !S_ISREG(st.st_mode)) {
            fd_ = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
            if (fd_ < 0) throw OutputError(path_ + ": error: cannot open for writing: " + error_text(errno));
        } else {
            const std::string dir = directory_of(target_);
            replaces_ = true;
            // An unnamed file first (O_TMPFILE): it has no name until commit() links it, so even
            // SIGKILL (the OOM killer) cannot leave it behind. File systems without O_TMPFILE
            // get a named temporary file at once.
            fd_ = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0600);
            if (fd_ >= 0) {
                unnamed_ = true;
            } else if (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL) {
                std::string pattern = dir + "/.lc-XXXXXX";
                if (pattern.size() >= PATH_MAX) throw OutputError(path_ + ": error: the path is too long");
                fd_ = ::mkostemp(pattern.data(), O_CLOEXEC);
                if (fd_ < 0)
                    throw OutputError(path_ + ": error: cannot create a file in directory " + dir + ": " + error_text(errno));
                temporary_ = pattern;
                slot_ = claim_slot(temporary_);
            } else {
                throw OutputError(path_ + ": error: cannot create a file in directory " + dir + ": " + error_text(errno));
            }
            // mkstemp creates mode 0600; the result gets the old file's mode, or a new file's.
            if (::fchmod(fd_, exists ? (st.st_mode & 07777) : creation_mode()) != 0) fail("cannot set the file mode: " + error_text(errno));
            if (exists) {
                has_identity_ = true;
                device_ = st.st_dev;
                inode_ = st.st_ino;
            } else {
                std::error_code ec;
                canonical_ = std::filesystem::weakly_canonical(target_, ec).string();
                if (ec) canonical_ = target_;
            }
            return;
        }
    }
    if (::fstat(fd_, &st) == 0) {
        has_identity_ = true;
        device_ = st.st_dev;
        inode_ = st.st_ino;
        character_device_ = S_ISCHR(st.st_mode);
    }
}

OutputFile::~OutputFile() {
    if (!committed_) discard_temporary();
    if (fd_ >= 0) ::close(fd_);
}

void OutputFile::discard_temporary() noexcept {
    if (temporary_.empty()) return;
    ::unlink(temporary_.c_str());
    release_slot(slot_);
    slot_ = -1;
    temporary_.clear();
}

void OutputFile::fail(const std::string& what) {
    discard_temporary();
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    committed_ = true;  // nothing left to do, nothing to retry
    throw OutputError(path_ + ": error: " + what);
}

bool OutputFile::same_file_as(const OutputFile& other) const {
    if (character_device_ || other.character_device_) return false;
    if (has_identity_ && other.has_identity_) return device_ == other.device_ && inode_ == other.inode_;
    if (has_identity_ || other.has_identity_) return false;
    return canonical_ == other.canonical_;
}

// Gives the unnamed file a short hidden name beside the target (".lc-" and 6 random letters),
// registered with the signal handler, for the rename that follows.
void OutputFile::link_temporary() {
    static constexpr char kLetters[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    std::random_device entropy;
    const std::string dir = directory_of(target_);
    const std::string self = "/proc/self/fd/" + std::to_string(fd_);
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::string name = dir + "/.lc-";
        for (int k = 0; k < 6; ++k) name += kLetters[entropy() % (sizeof(kLetters) - 1)];
        if (name.size() >= PATH_MAX) fail("the path is too long");
        temporary_ = name;
        slot_ = claim_slot(temporary_);
        // /proc/self/fd/N names the open file; without /proc, AT_EMPTY_PATH does (it needs
        // CAP_DAC_READ_SEARCH).
        int linked = ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW);
        if (linked != 0 && errno == ENOENT) linked = ::linkat(fd_, "", AT_FDCWD, name.c_str(), AT_EMPTY_PATH);
        if (linked == 0) {
            unnamed_ = false;
            return;
        }
        const int err = errno;
        release_slot(slot_);
        slot_ = -1;
        temporary_.clear();
        if (err != EEXIST) fail("cannot name the new file: " + error_text(err) + " (the old file is unchanged)");
    }
    fail("cannot name the new file: every name tried exists (the old file is unchanged)");
}

void OutputFile::commit(std::string_view bytes) {
    if (committed_ || fd_ < 0) throw OutputError(path_ + ": error: written twice");
    const bool replacing = replaces_;
    const char* p = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(fd_, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) fail(std::string("cannot write: ") + (n < 0 ? error_text(errno) : "no progress") +
                         (replacing ? " (the old file is unchanged)" : ""));
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    if (!replacing) {
        committed_ = true;
        return;
    }
    if (::fsync(fd_) != 0) fail("cannot write: " + error_text(errno) + " (the old file is unchanged)");
    if (unnamed_) link_temporary();
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail("cannot write: " + error_text(errno) + " (the old file is unchanged)");
    if (const unsigned pause = test_pause_before_rename(); pause > 0) ::sleep(pause);
    if (::rename(temporary_.c_str(), target_.c_str()) != 0)
        fail("cannot move the new file into place: " + error_text(errno) + " (the old file is unchanged)");
    release_slot(slot_);
    slot_ = -1;
    temporary_.clear();
    committed_ = true;
    // The rename is durable only once the directory is on disk too.
    const int dir = ::open(directory_of(target_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        const bool synced = ::fsync(dir) == 0 || errno == EINVAL;
        const int err = errno;
        ::close(dir);
        if (!synced) throw OutputError(path_ + ": error: written, but its directory could not be synced: " + error_text(err));
    }
}

}  // namespace lanecast
