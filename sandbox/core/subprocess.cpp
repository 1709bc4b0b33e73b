#include "sandbox/core/subprocess.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>

extern char** environ;

namespace rasp {

namespace {

/// posix_spawn's file actions and attributes, destroyed on every path.
struct SpawnSetup {
    posix_spawn_file_actions_t actions;
    posix_spawnattr_t attr;
    SpawnSetup() {
        posix_spawn_file_actions_init(&actions);
        posix_spawnattr_init(&attr);
        // The child starts with nothing blocked and SIGPIPE at its default action, whatever the calling
        // thread does: the signal mask and an ignored disposition survive exec (POSIX exec, "signals set
        // to be ignored ... shall be set to be ignored by the new process image"), and a caller may
        // ignore SIGPIPE while it writes to a pipe. A decoder whose reader went away should then stop
        // at once, as under a shell.
        sigset_t none, pipe;
        sigemptyset(&none);
        sigemptyset(&pipe);
        sigaddset(&pipe, SIGPIPE);
        posix_spawnattr_setsigmask(&attr, &none);
        posix_spawnattr_setsigdefault(&attr, &pipe);
        posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    }
    ~SpawnSetup() {
        posix_spawn_file_actions_destroy(&actions);
        posix_spawnattr_destroy(&attr);
    }
    SpawnSetup(const SpawnSetup&) = delete;
    SpawnSetup& operator=(const SpawnSetup&) = delete;
};

/// Starts argv; returns 0 or the errno of posix_spawnp. glibc reports a failed exec (ENOENT, EACCES)
/// here rather than as an exit status of the child (posix_spawn(3), since glibc 2.24).
int spawn(const std::vector<std::string>& argv, SpawnSetup& s, pid_t& pid) {
    std::vector<char*> args;
    args.reserve(argv.size() + 1);
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    return posix_spawnp(&pid, args[0], &s.actions, &s.attr, args.data(), environ);
}

ExitStatus waitFor(pid_t pid) {
    ExitStatus st;
    int w = 0;
    pid_t r;
    do r = waitpid(pid, &w, 0);
    while (r < 0 && errno == EINTR);
    if (r < 0) return st;  // not ours to wait for (SIGCHLD ignored elsewhere): code -1, signal 0
    if (WIFEXITED(w)) st.code = WEXITSTATUS(w);
    else if (WIFSIGNALED(w)) st.signal = WTERMSIG(w);
    return st;
}

void checkArgv(const std::vector<std::string>& argv) {
    if (argv.empty() || argv[0].empty()) throw std::invalid_argument("subprocess: no program given");
}

}  // namespace

std::string describeExit(const std::string& program, const ExitStatus& s) {
    if (!s.started()) {
        if (s.spawnError == ENOENT)
            return program + (program.find('/') == std::string::npos ? ": not found on PATH" : ": not found");
        if (s.spawnError == EACCES) return program + ": cannot be started: permission denied";
        return program + ": cannot be started: " + std::strerror(s.spawnError);
    }
    if (s.signal != 0) return program + ": killed by signal " + std::to_string(s.signal) + " (" + strsignal(s.signal) + ")";
    if (s.code < 0) return program + ": ended, its exit status unknown";
    return program + ": exited with status " + std::to_string(s.code);
}

std::string commandLine(const std::vector<std::string>& argv) {
    std::string line;
    for (const std::string& a : argv) {
        if (!line.empty()) line += ' ';
        const bool plain = !a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                             "0123456789_@%+=:,./-") == std::string::npos;
        if (plain) {
            line += a;
            continue;
        }
        line += '\'';
        for (char c : a) line += c == '\'' ? std::string("'\\''") : std::string(1, c);
        line += '\'';
    }
    return line;
}

ExitStatus runProgram(const std::vector<std::string>& argv, ChildStdout out) {
    checkArgv(argv);
    SpawnSetup s;
    if (out == ChildStdout::ToStderr) posix_spawn_file_actions_adddup2(&s.actions, STDERR_FILENO, STDOUT_FILENO);
    if (out == ChildStdout::Discard)
        posix_spawn_file_actions_addopen(&s.actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    pid_t pid = -1;
    ExitStatus st;
    st.spawnError = spawn(argv, s, pid);
    if (!st.started()) return st;
    return waitFor(pid);
}

ProcessPipe::ProcessPipe(const std::vector<std::string>& argv, Mode mode, bool mergeStderr) : mode_(mode) {
    checkArgv(argv);
    program_ = argv[0];
    // Close-on-exec on both ends: a child started meanwhile by another thread must not hold our end,
    // or a reader would never see the end of the output. The dup2 below clears the flag on the copy
    // that becomes the child's stdin or stdout.
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0)
        throw SubprocessError(program_ + ": cannot be started: pipe: " + std::strerror(errno));
    const bool reading = mode == Mode::ReadStdout;
    const int ours = reading ? fds[0] : fds[1];
    const int theirs = reading ? fds[1] : fds[0];
    SpawnSetup s;
    posix_spawn_file_actions_adddup2(&s.actions, theirs, reading ? STDOUT_FILENO : STDIN_FILENO);
    if (reading && mergeStderr) posix_spawn_file_actions_adddup2(&s.actions, theirs, STDERR_FILENO);
    pid_t pid = -1;
    status_.spawnError = spawn(argv, s, pid);
    ::close(theirs);
    if (!status_.started()) {
        ::close(ours);
        waited_ = true;
        throw SubprocessError(describeExit(program_, status_));
    }
    fd_ = ours;
    pid_ = pid;
}

ProcessPipe::~ProcessPipe() {
    if (waited_) return;
    const ExitStatus s = close();
    if (!s.ok()) std::fprintf(stderr, "warning: %s\n", describeExit(program_, s).c_str());
}

size_t ProcessPipe::read(void* buffer, size_t bytes) {
    if (mode_ != Mode::ReadStdout || fd_ < 0) throw std::logic_error(program_ + ": read from a pipe not open for reading");
    char* p = static_cast<char*>(buffer);
    size_t got = 0;
    while (got < bytes) {
        const ssize_t r = ::read(fd_, p + got, bytes - got);
        if (r > 0) got += size_t(r);
        else if (r == 0) break;
        else if (errno != EINTR) throw std::runtime_error(program_ + ": reading its output: " + std::strerror(errno));
    }
    return got;
}

std::string ProcessPipe::readAll() {
    std::string all;
    char buf[4096];
    while (const size_t got = read(buf, sizeof buf)) all.append(buf, got);
    return all;
}

bool ProcessPipe::write(const void* buffer, size_t bytes) {
    if (mode_ != Mode::WriteStdin || fd_ < 0) throw std::logic_error(program_ + ": write to a pipe not open for writing");
    // Writing to a pipe without a reader raises SIGPIPE in the writing thread as well as failing with
    // EPIPE (POSIX write()); the default action would end this process. Block it in this thread for the
    // write and take the one we caused off the pending set (sigtimedwait with a zero timeout), unless
    // one was pending already. Other threads and the process's dispositions are left alone.
    sigset_t pipeSet, previous, pending;
    sigemptyset(&pipeSet);
    sigaddset(&pipeSet, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipeSet, &previous);
    sigpending(&pending);
    const bool wasPending = sigismember(&pending, SIGPIPE) == 1;
    const char* p = static_cast<const char*>(buffer);
    size_t done = 0;
    int error = 0;
    while (done < bytes) {
        const ssize_t w = ::write(fd_, p + done, bytes - done);
        if (w >= 0) done += size_t(w);
        else if (errno != EINTR) {
            error = errno;
            break;
        }
    }
    if (error == EPIPE && !wasPending) {
        const timespec zero{0, 0};
        while (sigtimedwait(&pipeSet, nullptr, &zero) < 0 && errno == EINTR) {
        }
    }
    pthread_sigmask(SIG_SETMASK, &previous, nullptr);
    if (error != 0 && error != EPIPE) throw std::runtime_error(program_ + ": writing its input: " + std::strerror(error));
    return error == 0;
}

ExitStatus ProcessPipe::close() {
    if (waited_) return status_;
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    status_ = waitFor(pid_);
    waited_ = true;
    return status_;
}

}  // namespace rasp
