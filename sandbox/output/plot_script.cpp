#include "sandbox/output/plot_script.h"
#include "sandbox/core/build_info.h"
#include "sandbox/core/subprocess.h"

#include <unistd.h>

namespace rasp {

std::string runPlotScript(const std::string& script, const std::vector<std::string>& args, bool quiet) {
    const std::string python = access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
    std::vector<std::string> argv = {python, std::string(sourceDir()) + "/tools/" + script};
    argv.insert(argv.end(), args.begin(), args.end());
    const ExitStatus status = runProgram(argv, quiet ? ChildStdout::Discard : ChildStdout::ToStderr);
    // What failed after a shell comment sign: the line still pastes into a shell as it is.
    return status.ok() ? std::string() : commandLine(argv) + "  # " + describeExit(python, status);
}

}  // namespace rasp
