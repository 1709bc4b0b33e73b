// sandbox/core/subprocess.h: programs run from an argument vector, without a shell.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sandbox/core/subprocess.h"
#include "tests/temp_dir.h"

using namespace rasp;

namespace {

std::string slurpFile(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

/// Runs `body` with our file descriptor `fd` (1 or 2) sent to a file; returns what was written there.
template <class F>
std::string captureFd(int fd, const std::string& file, F body) {
    std::fflush(nullptr);
    const int saved = dup(fd);
    const int to = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    REQUIRE(saved >= 0);
    REQUIRE(to >= 0);
    dup2(to, fd);
    ::close(to);
    body();
    std::fflush(nullptr);
    dup2(saved, fd);
    ::close(saved);
    return slurpFile(file);
}

}  // namespace

TEST_CASE("subprocess: arguments reach the program unchanged (spaces, quotes, $, globs, backslashes)") {
    const std::vector<std::string> tricky = {"two  spaces", "it's", "\"double\"", "$HOME ${PATH} $(id) `id`",
                                             "*.png ?", "back\\slash; a | b & c > d", "", "-n"};
    for (const std::string& a : tricky) {
        ProcessPipe p({"/bin/printf", "%s", a}, ProcessPipe::Mode::ReadStdout);
        CHECK(p.readAll() == a);
        CHECK(p.close().ok());
    }
    ProcessPipe all({"/bin/printf", "[%s]", "a b", "'c'", "$d"}, ProcessPipe::Mode::ReadStdout);
    CHECK(all.readAll() == "[a b]['c'][$d]");
}

TEST_CASE("subprocess: exit codes and signals are returned") {
    CHECK(runProgram({"true"}).ok());
    const ExitStatus seven = runProgram({"/bin/sh", "-c", "exit 7"});
    CHECK(seven.started());
    CHECK(!seven.ok());
    CHECK(seven.code == 7);
    CHECK(describeExit("sh", seven) == "sh: exited with status 7");
    const ExitStatus killed = runProgram({"/bin/sh", "-c", "kill -TERM $$"});
    CHECK(killed.signal == SIGTERM);
    CHECK(describeExit("sh", killed).find("killed by signal 15") != std::string::npos);
    ProcessPipe p({"/bin/sh", "-c", "echo partial; exit 4"}, ProcessPipe::Mode::ReadStdout);
    CHECK(p.readAll() == "partial\n");
    CHECK(p.close().code == 4);
    CHECK(p.close().code == 4);  // the same status again
}

TEST_CASE("subprocess: a missing program is a clear error naming it") {
    const ExitStatus s = runProgram({"rasp-no-such-program", "x"});
    CHECK(!s.started());
    CHECK(s.spawnError == ENOENT);
    CHECK(describeExit("rasp-no-such-program", s) == "rasp-no-such-program: not found on PATH");
    CHECK(describeExit("/nowhere/prog", runProgram({"/nowhere/prog"})) == "/nowhere/prog: not found");
    try {
        ProcessPipe p({"rasp-no-such-program"}, ProcessPipe::Mode::ReadStdout);
        FAIL("no exception");
    } catch (const SubprocessError& e) {
        CHECK(std::string(e.what()) == "rasp-no-such-program: not found on PATH");
    }
    CHECK_THROWS_AS(runProgram({}), std::invalid_argument);
}

TEST_CASE("subprocess: reading a child's output") {
    // More than a pipe's buffer (64 KiB on Linux), in one read call that waits for all of it.
    ProcessPipe zeros({"head", "-c", "1000000", "/dev/zero"}, ProcessPipe::Mode::ReadStdout);
    std::vector<char> buf(1000001, 'x');
    CHECK(zeros.read(buf.data(), buf.size()) == 1000000);
    CHECK(buf[999999] == 0);
    CHECK(zeros.read(buf.data(), buf.size()) == 0);
    CHECK(zeros.close().ok());
    // stderr in the same pipe on request, else ours.
    ProcessPipe merged({"/bin/sh", "-c", "echo out; echo err >&2"}, ProcessPipe::Mode::ReadStdout, true);
    CHECK(merged.readAll() == "out\nerr\n");
    // Stopping early: the child ends by SIGPIPE, which close() reports and the caller may ignore.
    ProcessPipe early({"head", "-c", "10000000", "/dev/zero"}, ProcessPipe::Mode::ReadStdout);
    CHECK(early.read(buf.data(), 10) == 10);
    const ExitStatus s = early.close();
    CHECK((s.signal == SIGPIPE || s.ok()));
}

TEST_CASE("subprocess: writing a child's input") {
    test::TempDir tmp("subprocess");
    const std::string file = tmp / "out $x 'q'.bin";
    std::string data(300000, '\0');
    for (size_t i = 0; i < data.size(); ++i) data[i] = char(i * 7);
    {
        ProcessPipe p({"dd", "of=" + file, "status=none"}, ProcessPipe::Mode::WriteStdin);
        CHECK(p.write(data.data(), data.size() / 2));
        CHECK(p.write(data.data() + data.size() / 2, data.size() - data.size() / 2));
        CHECK(p.close().ok());
    }
    CHECK(slurpFile(file) == data);
    // A child that stops reading: write() returns false, and no SIGPIPE ends or stays pending in us.
    ProcessPipe gone({"true"}, ProcessPipe::Mode::WriteStdin);
    const std::string big(4 << 20, 'x');
    CHECK(!gone.write(big.data(), big.size()));
    CHECK(gone.close().ok());
    sigset_t pending;
    sigpending(&pending);
    CHECK(sigismember(&pending, SIGPIPE) == 0);
}

TEST_CASE("subprocess: stdout to stderr or nowhere; the destructor reports a failure") {
    test::TempDir tmp("subprocess_fd");
    std::string onStdout;
    const std::string onStderr = captureFd(2, tmp / "err", [&] {
        onStdout = captureFd(1, tmp / "out", [] {
            CHECK(runProgram({"/bin/printf", "to-stderr"}, ChildStdout::ToStderr).ok());
            CHECK(runProgram({"/bin/printf", "nowhere"}, ChildStdout::Discard).ok());
            CHECK(runProgram({"/bin/printf", "to-stdout"}).ok());
            ProcessPipe failing({"/bin/sh", "-c", "exit 3"}, ProcessPipe::Mode::ReadStdout);
        });
    });
    CHECK(onStdout == "to-stdout");
    CHECK(onStderr == "to-stderrwarning: /bin/sh: exited with status 3\n");
}

TEST_CASE("subprocess: the command line for messages quotes what a shell would split") {
    CHECK(commandLine({"ffmpeg", "-i", "dir/frame_%06d.png", "-vf", "pad=ceil(iw/2)*2", "it's here", ""}) ==
          "ffmpeg -i dir/frame_%06d.png -vf 'pad=ceil(iw/2)*2' 'it'\\''s here' ''");
}
