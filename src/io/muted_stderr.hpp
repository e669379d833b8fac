// SPDX-License-Identifier: Apache-2.0
// src/io/muted_stderr.hpp — standard error redirected to /dev/null for one scope.
//
// Image libraries behind OpenImageIO print their own diagnostics on stderr (libpng: "libpng
// error: IDAT: Read error", "No IDATs written") besides returning them through OpenImageIO's
// geterror(). lanecast reports every failure as one line of its own, with the reason from
// geterror(), so those prints are muted while such a library runs. The program's I/O phases
// (loading, encoding) are single-threaded; nothing else writes to stderr meanwhile.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>

namespace lanecast {

class MutedStderr {
public:
    MutedStderr() noexcept {
        std::fflush(stderr);
        saved_ = ::fcntl(2, F_DUPFD_CLOEXEC, 3);
        const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
        if (saved_ >= 0 && null >= 0) ::dup2(null, 2);
        if (null >= 0) ::close(null);
    }
    ~MutedStderr() {
        std::fflush(stderr);
        if (saved_ >= 0) {
            ::dup2(saved_, 2);
            ::close(saved_);
        }
    }
    MutedStderr(const MutedStderr&) = delete;
    MutedStderr& operator=(const MutedStderr&) = delete;

private:
    int saved_ = -1;
};

}  // namespace lanecast
