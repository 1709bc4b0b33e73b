#pragma once
// Helper programs (ffmpeg, ffprobe, python3) run from an argument vector with posix_spawnp: no shell
// runs, so every argument reaches the program exactly as given (spaces, quotes, `$`, `*`) and nothing
// has to be quoted. The program is looked up on PATH unless its name contains a '/'.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace rasp {

/// Where a child's standard output goes (its stdin and stderr are ours).
enum class ChildStdout {
    Inherit,   ///< our stdout
    ToStderr,  ///< our stderr (keeps a command's stdout free for its own output)
    Discard,   ///< /dev/null
};

/// How a child ended, or why it did not start.
struct ExitStatus {
    int spawnError = 0;  ///< errno from posix_spawnp (ENOENT: no such program); 0 if it started
    int code = -1;       ///< exit code, when it exited
    int signal = 0;      ///< the signal that ended it, when one did
    bool started() const { return spawnError == 0; }
    bool ok() const { return started() && signal == 0 && code == 0; }
};

/// What happened, naming the program: "ffmpeg: not found (not on PATH)", "ffmpeg exited with status 1",
/// "ffmpeg was killed by signal 13 (Broken pipe)", "ffmpeg exited with status 0".
std::string describeExit(const std::string& program, const ExitStatus& status);

/// The argument vector as one line for messages, arguments with spaces or shell characters in single
/// quotes so that a user can paste it into a shell. Nothing runs it.
std::string commandLine(const std::vector<std::string>& argv);

/// Runs argv[0] with the arguments argv[1..] and waits for it. A program that cannot be started or that
/// fails is reported in the status, never thrown. Throws std::invalid_argument for an empty argv.
ExitStatus runProgram(const std::vector<std::string>& argv, ChildStdout out = ChildStdout::Inherit);

/// A program that could not be started (the message names it and says why).
struct SubprocessError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// A child whose stdout we read or whose stdin we write. The destructor closes our end and waits for the
/// child; if close() was not called and the child failed, it says so on stderr.
class ProcessPipe {
public:
    enum class Mode {
        ReadStdout,  ///< we read what the child writes to its stdout
        WriteStdin,  ///< we write what the child reads from its stdin
    };
    /// Starts the program. With `mergeStderr` (ReadStdout only) its stderr goes into the pipe too.
    /// Throws SubprocessError if it cannot be started (e.g. not found), std::invalid_argument for an
    /// empty argv.
    ProcessPipe(const std::vector<std::string>& argv, Mode mode, bool mergeStderr = false);
    ~ProcessPipe();
    ProcessPipe(const ProcessPipe&) = delete;
    ProcessPipe& operator=(const ProcessPipe&) = delete;

    /// ReadStdout: reads up to `bytes`, fewer only at the end of the child's output; 0 at the end.
    /// Throws std::runtime_error on a read error.
    size_t read(void* buffer, size_t bytes);
    /// ReadStdout: everything up to the end of the child's output.
    std::string readAll();
    /// WriteStdin: writes all `bytes`; false if the child no longer reads (it exited: see close()).
    /// A closed reader gives EPIPE here, never a SIGPIPE that would end our process.
    bool write(const void* buffer, size_t bytes);
    /// Closes our end and waits for the child; returns its status (the same on later calls). A child
    /// we stopped reading from early ends by SIGPIPE, which the caller may expect.
    ExitStatus close();

    const std::string& program() const { return program_; }

private:
    std::string program_;
    Mode mode_;
    int fd_ = -1;
    int pid_ = -1;
    bool waited_ = false;
    ExitStatus status_;
};

}  // namespace rasp
