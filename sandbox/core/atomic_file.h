#pragma once
// Crash-safe output. A run that is interrupted or fails must leave every file it wrote complete and
// readable, so whole files are written to a temporary name in the same directory and renamed into place
// (rename(2) is atomic on POSIX within one file system), and growing logs are appended one whole line
// per write(2) call.
//
// fsync is skipped by default: rename-after-write already protects against the process dying (the
// kernel holds the data), which is the failure that matters here (Ctrl-C, a thrown error, a killed
// job). Only power loss or a kernel crash can then lose data, and an fsync per output step would cost
// milliseconds each. Pass durable=true where a file must survive those too.
#include <sstream>
#include <string>
#include <string_view>

namespace rasp {

/// Replaces `path` with `bytes` atomically: readers see either the old file or the complete new one.
/// Writes `path + ".tmp.<pid>"` first. Throws std::runtime_error naming the path and strerror on failure
/// (the temporary file is removed).
void writeFileAtomic(const std::string& path, std::string_view bytes, bool durable = false);

/// The whole file as bytes. Throws InputError "cannot read 'PATH': reason" (a directory, missing, unreadable).
std::string readWholeFile(const std::string& path);

/// mkdir -p. Throws std::runtime_error naming the path if it cannot be created or is not a directory.
void ensureDirectory(const std::string& dir);

/// A string stream that replaces `path` atomically on commit(). Destroying it without commit() writes
/// nothing, so a failure half-way through formatting leaves the previous file untouched.
class AtomicOfstream : public std::ostringstream {
public:
    explicit AtomicOfstream(std::string path, bool durable = false)
        : path_(std::move(path)), durable_(durable) {}
    void commit() { writeFileAtomic(path_, str(), durable_); }
    const std::string& path() const { return path_; }

private:
    std::string path_;
    bool durable_;
};

/// Append-only line log (e.g. tool_loads.csv, written every output step). Each appendLine() is a single
/// write(2) of one complete line on an O_APPEND descriptor, without buffering in user space, so a
/// process that dies leaves only complete lines. A torn last line is still possible if the disk fills
/// up or the machine loses power mid-write; open() in append mode cuts such a tail off.
/// Not thread-safe; one appender per file.
class LineAppender {
public:
    LineAppender() = default;
    LineAppender(const std::string& path, const std::string& header, bool truncate) {
        open(path, header, truncate);
    }
    ~LineAppender();
    LineAppender(LineAppender&& o) noexcept;
    LineAppender& operator=(LineAppender&& o) noexcept;
    LineAppender(const LineAppender&) = delete;
    LineAppender& operator=(const LineAppender&) = delete;

    /// truncate=true, or the file is missing or empty: the file becomes `header` + '\n' (nothing if
    /// header is empty). truncate=false on a non-empty file (--resume): keeps the existing lines, drops
    /// a trailing incomplete line, and throws std::runtime_error if `header` is non-empty and differs
    /// from the file's first line (appending other columns would corrupt the table).
    void open(const std::string& path, const std::string& header, bool truncate);
    /// Appends `line` plus '\n' (a trailing '\n' in `line` is accepted). Throws std::invalid_argument
    /// if `line` contains an inner '\n', std::runtime_error (naming the path) if the write fails.
    void appendLine(std::string_view line);
    void close();
    bool isOpen() const { return fd_ >= 0; }
    const std::string& path() const { return path_; }

private:
    int fd_ = -1;
    std::string path_;
};

}  // namespace rasp
