// SPDX-License-Identifier: Apache-2.0
// src/io/output_file.hpp — an output file that is either replaced whole or left untouched.
//
// An OutputFile is opened before any work, so that a path that cannot be written is refused
// before the render, and committed once with the complete bytes of the file:
// - A regular file, or a path that does not exist yet, is replaced atomically. Opening creates
//   an unnamed file (O_TMPFILE) in the target's directory, which also proves the directory
//   exists and is writable (access(2) cannot: it says yes to root and knows nothing of read-only
//   mounts); until commit() it has no name, so no signal, not even SIGKILL, can leave it
//   behind. Where the file system has no O_TMPFILE, a named temporary file (".lc-XXXXXX",
//   mkstemp) is created instead. commit() writes every byte with checked write(2) calls, fsyncs
//   the file, gives it a short hidden name (".lc-" and 6 letters), closes it (checked), renames
//   it over the target and fsyncs the directory. On any failure the temporary file is removed and the old target is unchanged;
//   the destructor removes a temporary file that was never committed.
// - A symlink is followed to the file it names (chains too, relative links against their own
//   directory): that file is replaced, the link itself stays.
// - Anything else is written through, never replaced or renamed over: a FIFO, a character or
//   block device (/dev/null, a terminal), and the standard streams. "-", /dev/stdout,
//   /dev/stderr, /dev/fd/N and /proc/self/fd/N write to the process's own descriptor N, sharing
//   its file offset, so `> file` and `>> file` redirections keep their meaning.
// - A directory is refused.
// While temporary files exist, SIGINT, SIGTERM and SIGHUP remove them (a fixed table of paths
// and unlink(2), both async-signal-safe) and then re-raise the signal with its default action,
// so the exit status is still the signal's. A signal the process inherited as ignored (nohup)
// stays ignored.
//
// Test hook: if the environment sets LANECAST_TEST_PAUSE_BEFORE_RENAME=SECONDS, commit() sleeps
// that long after the temporary file is complete and before the rename, so tests can deliver a
// signal in the write phase deterministically. It has no other effect.
#pragma once

#include "lanecast/io.hpp"

#include <sys/types.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace lanecast {

// what() is a complete message: "PATH: error: ...". The public type (lanecast/io.hpp), so an
// embedder catches what the internal writers throw.
using OutputError = io::OutputError;

class OutputFile {
public:
    // Throws OutputError when the path is a directory, its directory is missing or not
    // writable, or a write-through target cannot be opened.
    explicit OutputFile(std::string path);
    ~OutputFile();
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    // Writes the whole file (once). Throws OutputError on any failure, with the old target
    // unchanged where it is replaced.
    void commit(std::string_view bytes);

    // The path as given, for messages.
    const std::string& path() const noexcept { return path_; }
    // True when both name the same file (device and inode where it exists, the canonical path
    // otherwise). Character devices never count: writing two outputs to /dev/null is fine.
    bool same_file_as(const OutputFile& other) const;

private:
    [[noreturn]] void fail(const std::string& what);
    void link_temporary();
    void discard_temporary() noexcept;

    std::string path_;       // as given
    std::string target_;     // symlinks resolved: the file that is replaced
    std::string temporary_;  // the temporary file's name once it has one; empty when writing through
    bool replaces_ = false;  // the target is replaced by rename (not written through)
    bool unnamed_ = false;   // the temporary file is still unnamed (O_TMPFILE)
    int fd_ = -1;
    int slot_ = -1;          // index in the signal handler's table
    bool committed_ = false;
    bool character_device_ = false;
    bool has_identity_ = false;
    dev_t device_ = 0;
    ino_t inode_ = 0;
    std::string canonical_;  // identity of a file that does not exist yet
};

}  // namespace lanecast
