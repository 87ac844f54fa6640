#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "runtime/io/oiio_module.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#include <sanitizer/lsan_interface.h>
#define SHADETREE_LEAK_CHECK_BEFORE_THE_MODULE_STOPS 1
#endif
#endif

namespace shadetree::io {

namespace fs = std::filesystem;

namespace {

constexpr const char* kModuleFile = "libshadetree_oiio.so";

std::atomic<bool> loaded{false};

std::vector<std::string> candidatePaths() {
    if (const char* env = std::getenv("SHADETREE_OIIO_MODULE"); env && *env) return {env};
    std::vector<std::string> paths;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) paths.push_back((exe.parent_path().parent_path() / "lib" / kModuleFile).string());
#ifdef SHADETREE_OIIO_MODULE_PATH
    if (paths.empty() || paths[0] != SHADETREE_OIIO_MODULE_PATH) paths.push_back(SHADETREE_OIIO_MODULE_PATH);
#endif
    return paths;
}

struct LoadResult {
    const OiioModule* module = nullptr;
    std::string error;
};

LoadResult load() {
    LoadResult r;
    std::string tried;
    for (const std::string& path : candidatePaths()) {
        void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char* why = dlerror();
            tried += (tried.empty() ? "" : "; ") + std::string(why ? why : path.c_str());
            continue;
        }
        using Entry = const OiioModule* (*)();
        auto entry = reinterpret_cast<Entry>(dlsym(handle, "shadetree_oiio_module"));
        const OiioModule* module = entry ? entry() : nullptr;
        if (!module || module->abiVersion != kOiioModuleAbiVersion) {
            tried += (tried.empty() ? "" : "; ") + path + ": not a module of this build (rebuild shadetree_oiio)";
            dlclose(handle);
            continue;
        }
        r.module = module;
        loaded = true;
#ifdef SHADETREE_LEAK_CHECK_BEFORE_THE_MODULE_STOPS
        // The module's libraries stop threads of their own at exit (log4cplus, which DCMTK
        // brings, has a pool of four). LeakSanitizer's end-of-process check can crash on a
        // thread that is exiting while it runs ("Tracer caught signal 11"). Registered after
        // those libraries' exit handlers, this runs before them: the check, done once, sees
        // their threads still waiting.
        std::atexit([] { __lsan_do_leak_check(); });
#endif
        return r;
    }
    r.error = std::string("cannot load the OpenImageIO module ") + kModuleFile + " (" + tried + ")";
    return r;
}

}  // namespace

const OiioModule* oiioModule(std::string& error) {
    static const LoadResult result = load();  // once per process, thread-safe
    if (!result.module) error = result.error;
    return result.module;
}

bool oiioModuleLoaded() { return loaded; }

}  // namespace shadetree::io
