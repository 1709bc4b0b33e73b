#include "sandbox/run/bed_cache.h"
#include "sandbox/core/build_info.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "sandbox/core/atomic_file.h"
#include "sandbox/core/errors.h"

namespace rasp {

namespace {
namespace fs = std::filesystem;

/// An exclusive lock on a file for the lifetime of the object (two runs that need the same bed, e.g.
/// tests in parallel: the second waits and then finds the bed made).
class FileLock {
public:
    explicit FileLock(const std::string& path) : fd_(::open(path.c_str(), O_CREAT | O_RDWR, 0644)) {
        if (fd_ < 0) throw InputError("cannot open the lock file '" + path + "'");
        ::flock(fd_, LOCK_EX);
    }
    ~FileLock() {
        ::flock(fd_, LOCK_UN);
        ::close(fd_);
    }
    FileLock(const FileLock&) = delete;
    FileLock& operator=(const FileLock&) = delete;

private:
    int fd_;
};

/// FNV-1a, 64 bit: a stable key across runs and machines (std::hash is not).
uint64_t fnv1a(const std::string& s) {
    uint64_t h = 1469598103934665603ULL;
    for (unsigned char c : s) {
        h ^= c;
        h *= 1099511628211ULL;
    }
    return h;
}

/// The scene of realisation k > 0 of a bed scene: `extends:` it and re-seeds each fill group with
/// seed + k. Written into the cache (beds/variants/), so its text, and with it the cache key, names the
/// base scene's content through extends.
std::string realisationScene(const std::string& bedScene, int k) {
    const Scene bed = loadScene(bedScene, {});
    std::string text = "# realisation " + std::to_string(k) + " of " + bedScene + " (written by rasp-dem)\n";
    text += "extends: " + fs::absolute(bedScene).lexically_normal().string() + "\nset:\n";
    int fills = 0;
    for (size_t j = 0; j < bed.particles.size(); ++j) {
        if (bed.particles[j].kind != ParticleGroupDef::Kind::Fill) continue;
        text += "  particles." + std::to_string(j) + ".fill.seed: " + std::to_string(bed.particles[j].seed + uint64_t(k)) + "\n";
        ++fills;
    }
    if (fills == 0)
        throw InputError("realisation " + std::to_string(k) + " of bed scene '" + bedScene +
                         "': the scene has no 'fill' group whose seed could make another bed");
    char tag[32];
    std::snprintf(tag, sizeof tag, "%08llx", static_cast<unsigned long long>(fnv1a(fs::absolute(bedScene).string()) & 0xffffffffULL));
    ensureDirectory(bedCacheRoot());
    ensureDirectory(bedCacheRoot() + "/beds");
    ensureDirectory(bedCacheRoot() + "/beds/variants");
    const std::string path = bedCacheRoot() + "/beds/variants/" + fs::path(bedScene).stem().string() + "-" + tag + "-r" +
                             std::to_string(k) + ".yaml";
    writeFileAtomic(path, text);
    return path;
}
}  // namespace

std::string bedCacheRoot() {
    if (const char* d = std::getenv("RASP_CACHE_DIR"); d && *d) return d;
    if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::string(d) + "/rasp-dem";
    if (const char* d = std::getenv("HOME"); d && *d) return std::string(d) + "/.cache/rasp-dem";
    return ".rasp-cache";
}

bool prepareBeds(Scene& scene, const BedRunner& run, bool quiet) {
    bool all = true;
    for (ParticleGroupDef& g : scene.particles) {
        if (g.bedScene.empty()) continue;
        if (g.bedRealisation > 0) {
            g.bedScene = realisationScene(g.bedScene, g.bedRealisation);
            g.bedRealisation = 0;
        }
        char key[32];
        std::snprintf(key, sizeof key, "%016llx",
                      static_cast<unsigned long long>(fnv1a(sceneSourceText(g.bedScene) + "\n" + gitVersion())));
        const std::string dir = bedCacheRoot() + "/beds/" + fs::path(g.bedScene).stem().string() + "-" + key;
        const std::string csv = dir + "/particles_final.csv";
        if (fs::exists(csv)) {
            g.file = csv;
            continue;
        }
        if (!run) {
            all = false;
            continue;
        }
        ensureDirectory(bedCacheRoot());
        ensureDirectory(bedCacheRoot() + "/beds");
        const FileLock lock(dir + ".lock");
        if (fs::exists(csv)) {  // made by another process while we waited for the lock
            g.file = csv;
            continue;
        }
        // Run into a work directory and rename it when complete: a cache entry is whole or absent. An
        // interrupted bed run is resumed from its restart the next time.
        const std::string work = dir + ".partial";
        const bool resume = fs::exists(work + "/restart") && !fs::is_empty(work + "/restart");
        if (!quiet)
            std::fprintf(stderr, "[bed] %s is not cached yet: running it into %s%s\n", g.bedScene.c_str(), work.c_str(),
                         resume ? " (resuming)" : "");
        const int rc = run(g.bedScene, work, resume, quiet);
        if (rc != 0)
            throw InputError("bed scene '" + g.bedScene + "' did not complete (exit " + std::to_string(rc) +
                             "); run the same command again to resume it");
        std::error_code ec;
        fs::remove_all(dir, ec);
        fs::rename(work, dir, ec);
        if (ec) throw InputError("cannot move the bed '" + work + "' to '" + dir + "': " + ec.message());
        if (!quiet) std::fprintf(stderr, "[bed] cached %s\n", csv.c_str());
        g.file = csv;
    }
    return all;
}

}  // namespace rasp
