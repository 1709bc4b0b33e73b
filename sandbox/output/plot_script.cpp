#include "sandbox/output/plot_script.h"
#include "sandbox/core/build_info.h"

#include <unistd.h>

#include <cstdlib>

namespace rasp {

std::string runPlotScript(const std::string& script, const std::vector<std::string>& args, bool quiet) {
    const char* python = access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
    std::string cmd = std::string(python) + " '" + sourceDir() + "/tools/" + script + "'";
    for (const std::string& a : args) cmd += " '" + a + "'";
    return std::system((cmd + (quiet ? " > /dev/null" : " >&2")).c_str()) == 0 ? std::string() : cmd;
}

}  // namespace rasp
