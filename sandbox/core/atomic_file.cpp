#include "sandbox/core/atomic_file.h"

#include "sandbox/core/errors.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace rasp {

namespace {

[[noreturn]] void throwErrno(const std::string& what, const std::string& path, int err) {
    throw std::runtime_error(what + " '" + path + "': " + std::strerror(err));
}

/// write(2) until everything is out: a regular file may take a short write (signal, nearly full disk).
/// Returns 0 or the errno.
int writeAll(int fd, const char* data, size_t n) {
    while (n > 0) {
        ssize_t w = ::write(fd, data, n);
        if (w < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        data += w;
        n -= static_cast<size_t>(w);
    }
    return 0;
}

/// Offset one past the last '\n' in the first `size` bytes of fd (0 if there is none).
off_t endOfLastCompleteLine(int fd, off_t size) {
    char buf[4096];
    off_t end = size;
    while (end > 0) {
        off_t begin = end > off_t(sizeof buf) ? end - off_t(sizeof buf) : 0;
        ssize_t r = ::pread(fd, buf, size_t(end - begin), begin);
        if (r != end - begin) return -1;
        for (off_t i = end - begin; i > 0; --i)
            if (buf[i - 1] == '\n') return begin + i;
        end = begin;
    }
    return 0;
}

/// First line of fd without its '\n' (the whole content if there is no '\n').
std::string firstLine(int fd) {
    std::string line;
    char buf[4096];
    for (off_t at = 0;; ) {
        ssize_t r = ::pread(fd, buf, sizeof buf, at);
        if (r <= 0) return line;
        const char* nl = static_cast<const char*>(std::memchr(buf, '\n', size_t(r)));
        if (nl) return line.append(buf, size_t(nl - buf));
        line.append(buf, size_t(r));
        at += r;
    }
}

}  // namespace

void writeFileAtomic(const std::string& path, std::string_view bytes, bool durable) {
    // Same directory as the target, so rename() never crosses a file system.
    const std::string tmp = path + ".tmp." + std::to_string(::getpid());
    int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throwErrno("cannot create temporary file for", path, errno);
    int err = writeAll(fd, bytes.data(), bytes.size());
    if (!err && durable && ::fsync(fd) != 0) err = errno;
    // close() can report a deferred write error (NFS, quota); a file we could not close is not complete.
    if (::close(fd) != 0 && !err) err = errno;
    if (!err && ::rename(tmp.c_str(), path.c_str()) != 0) err = errno;
    if (err) {
        ::unlink(tmp.c_str());
        throwErrno("cannot write", path, err);
    }
}

std::string readWholeFile(const std::string& path) {
    if (std::filesystem::is_directory(path)) throw InputError("cannot read '" + path + "': it is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("cannot read '" + path + "': " + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw InputError("cannot read '" + path + "': read error");
    return ss.str();
}

void ensureDirectory(const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw std::runtime_error("cannot create directory '" + dir + "': " + ec.message());
    if (!std::filesystem::is_directory(dir, ec))
        throw std::runtime_error("cannot create directory '" + dir + "': a file of that name exists");
}

LineAppender::~LineAppender() { close(); }

LineAppender::LineAppender(LineAppender&& o) noexcept : fd_(o.fd_), path_(std::move(o.path_)) { o.fd_ = -1; }

LineAppender& LineAppender::operator=(LineAppender&& o) noexcept {
    if (this != &o) {
        close();
        fd_ = o.fd_;
        path_ = std::move(o.path_);
        o.fd_ = -1;
    }
    return *this;
}

void LineAppender::close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
}

void LineAppender::open(const std::string& path, const std::string& header, bool truncate) {
    close();
    path_ = path;
    bool fresh = truncate;
    if (!fresh) {
        int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
        if (fd < 0 && errno != ENOENT) throwErrno("cannot open", path, errno);
        if (fd < 0) {
            fresh = true;
        } else {
            struct stat st {};
            int err = ::fstat(fd, &st) != 0 ? errno : 0;
            off_t keep = err ? 0 : endOfLastCompleteLine(fd, st.st_size);
            if (!err && keep < 0) err = EIO;
            if (!err && keep != st.st_size && ::ftruncate(fd, keep) != 0) err = errno;
            std::string first = (!err && keep > 0) ? firstLine(fd) : std::string();
            ::close(fd);
            if (err) throwErrno("cannot repair", path, err);
            if (keep == 0) {
                fresh = true;
            } else if (!header.empty() && first != header) {
                throw std::runtime_error("cannot append to '" + path + "': its header '" + first +
                                         "' differs from the expected '" + header + "'");
            }
        }
    }
    if (fresh) writeFileAtomic(path, header.empty() ? std::string() : header + "\n");
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd_ < 0) throwErrno("cannot open", path, errno);
}

void LineAppender::appendLine(std::string_view line) {
    if (fd_ < 0) throw std::logic_error("LineAppender::appendLine: not open");
    if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
    if (line.find('\n') != std::string_view::npos)
        throw std::invalid_argument("LineAppender::appendLine('" + path_ + "'): line contains a newline");
    std::string buf;
    buf.reserve(line.size() + 1);
    buf.append(line).push_back('\n');
    if (int err = writeAll(fd_, buf.data(), buf.size())) throwErrno("cannot append to", path_, err);
}

}  // namespace rasp
