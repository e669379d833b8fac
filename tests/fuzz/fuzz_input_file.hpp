// SPDX-License-Identifier: Apache-2.0
// tests/fuzz/fuzz_input_file.hpp — the fuzz harnesses' input bytes as a file on disk.
//
// The mesh and height-map readers (assimp, OpenImageIO) take a path and pick the format from its
// extension, so each input is written to <per-process directory>/input.<ext> and read from there.
// The directory is made once per process under $TMPDIR (or /tmp) and removed at exit, so parallel
// fuzzing jobs (-jobs/-workers) never share a file and nothing is left behind.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace lanecast::fuzz {

inline const std::filesystem::path& process_directory() {
    static const std::filesystem::path dir = [] {
        const char* tmp = std::getenv("TMPDIR");
        std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/lanecast-fuzz-XXXXXX";
        if (!::mkdtemp(pattern.data())) {
            std::perror("lanecast fuzz: mkdtemp");
            std::abort();
        }
        std::filesystem::path made(pattern);
        static const std::filesystem::path for_cleanup = made;
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(for_cleanup, ec);
        });
        return made;
    }();
    return dir;
}

// Writes data to the process directory as input.<extension> (replacing the previous input) and
// returns its path.
inline std::string write_input(const std::uint8_t* data, std::size_t size, const char* extension) {
    const std::filesystem::path path = process_directory() / (std::string("input.") + extension);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
        std::fprintf(stderr, "lanecast fuzz: cannot write %s\n", path.c_str());
        std::abort();
    }
    return path.string();
}

// An exception the code under test does not document: report it and abort, so libFuzzer keeps
// the input as a crash.
[[noreturn]] inline void unexpected_exception(const char* harness, const char* what) {
    std::fprintf(stderr, "%s: undocumented exception: %s\n", harness, what);
    std::abort();
}

}  // namespace lanecast::fuzz
