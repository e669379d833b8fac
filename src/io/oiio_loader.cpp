// SPDX-License-Identifier: Apache-2.0
// src/io/oiio_loader.cpp — dlopen of liblanecast_oiio.so on first use (see oiio_loader.hpp).
#include "src/io/oiio_loader.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef LANECAST_OIIO_MODULE_NAME
#error "the build defines LANECAST_OIIO_MODULE_NAME, LANECAST_INSTALL_LIBDIR and LANECAST_INSTALL_FULL_LIBDIR"
#endif

namespace lanecast {

namespace {

// The directories the module may sit beside: that of the file holding this code (liblanecast_io.so,
// or the executable it is linked into) and that of the running executable. dladdr names a shared
// library by its path but the main program only by what it was started as, so the executable's
// own path comes from /proc/self/exe.
std::vector<std::filesystem::path> own_directories() {
    std::vector<std::filesystem::path> dirs;
    const auto add = [&](const std::filesystem::path& file) {
        std::error_code ec;
        const std::filesystem::path self = std::filesystem::canonical(file, ec);
        if (ec || self.empty()) return;
        for (const auto& d : dirs)
            if (d == self.parent_path()) return;
        dirs.push_back(self.parent_path());
    };
    Dl_info info{};
    if (::dladdr(reinterpret_cast<const void*>(&oiio_module_table), &info) != 0 && info.dli_fname && *info.dli_fname)
        add(info.dli_fname);
    add("/proc/self/exe");
    return dirs;
}

std::vector<std::string> candidates() {
    std::vector<std::string> paths;
    if (const char* chosen = std::getenv("LANECAST_OIIO_MODULE"); chosen && *chosen) {
        paths.emplace_back(chosen);  // only this one: a user who names a file means it
        return paths;
    }
    for (const std::filesystem::path& dir : own_directories()) {
        paths.push_back((dir / LANECAST_OIIO_MODULE_NAME).string());
        paths.push_back((dir / "lanecast" / LANECAST_OIIO_MODULE_NAME).string());
        paths.push_back((dir / ".." / LANECAST_INSTALL_LIBDIR / "lanecast" / LANECAST_OIIO_MODULE_NAME).string());
    }
    paths.push_back((std::filesystem::path(LANECAST_INSTALL_FULL_LIBDIR) / "lanecast" / LANECAST_OIIO_MODULE_NAME).string());
    return paths;
}

struct Loaded {
    const oiio_module::Table* table = nullptr;
    std::string error;
};

Loaded load() {
    Loaded result;
    std::string tried;
    for (const std::string& path : candidates()) {
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) {
            tried += (tried.empty() ? "" : ", ") + path;
            continue;
        }
        void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char* why = ::dlerror();
            result.error = "cannot load the OpenImageIO module " + path + ": " + (why ? why : "dlopen failed");
            return result;
        }
        using Entry = const oiio_module::Table* (*)();
        const auto entry = reinterpret_cast<Entry>(::dlsym(handle, "lanecast_oiio_module_table"));
        const oiio_module::Table* table = entry ? entry() : nullptr;
        if (!table || table->version != oiio_module::kVersion || table->size != sizeof(oiio_module::Table)) {
            result.error = "the OpenImageIO module " + path + " is from another build of lanecast";
            return result;  // the handle stays open: harmless, and closing a half-checked module is not
        }
        result.table = table;  // never closed: the process may use it until it exits
        return result;
    }
    result.error = "cannot load the OpenImageIO module " + std::string(LANECAST_OIIO_MODULE_NAME) +
                   " (not found in " + tried + "; LANECAST_OIIO_MODULE may name it)";
    return result;
}

}  // namespace

const oiio_module::Table& oiio_module_table() {
    static std::once_flag once;
    static Loaded loaded;
    std::call_once(once, [] { loaded = load(); });
    if (!loaded.table) throw std::runtime_error(loaded.error + "; it reads and writes every image format but PNG output");
    return *loaded.table;
}

}  // namespace lanecast
