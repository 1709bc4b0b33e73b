// The `sandbox` command line (sandbox/cli/command_line.h): the CLI11 app of all commands, the parse,
// and the dispatch to the command functions of the layers below.
#include "sandbox/cli/command_line.h"

#include <cstdio>
#include <exception>
#include <sstream>

#include "sandbox/cli/command_options.h"
#include "sandbox/core/build_info.h"
#include "sandbox/core/errors.h"
#include "sandbox/geometry/bullet_settings.h"

namespace rasp::cli {

namespace {

std::string versionText() { return std::string("rasp-dem ") + gitVersion(); }

/// "sandbox COMMAND: what is wrong" and where to look, for the command that was being parsed.
std::string failureMessage(const CLI::App* app, const CLI::Error& e) {
    const std::vector<CLI::App*> commands = app->get_subcommands();
    if (commands.empty()) {
        // No command was recognised: CLI11 would only say that one is required; name what was given instead.
        const std::vector<std::string> rest = app->remaining();
        if (!rest.empty() && !rest.front().empty())
            return "sandbox: unknown " + std::string(rest.front()[0] == '-' ? "option" : "command") + " '" +
                   rest.front() + "'\nRun 'sandbox --help' for the commands.\n";
    }
    const std::string where = commands.empty() ? "sandbox" : "sandbox " + commands.front()->get_name();
    return where + ": " + e.what() + "\nRun '" + where + " --help' for " + (commands.empty() ? "the commands" : "its options") +
           ".\n";
}

/// The app with every command, bound to `cl`'s structs.
void buildApp(CLI::App& app, CommandLine& cl) {
    app.description("rasp-dem: a discrete element method sandbox (scenes, runs, comparisons, sweeps, footage).");
    app.footer("Run 'sandbox COMMAND --help' for a command's options. Exit codes: 0 ok, 2 bad input, 130 interrupted.");
    app.set_version_flag("--version", versionText(), "print the version and exit");
    app.require_subcommand(1, 1);
    // As before CLI11: an option given twice keeps its last value (scripts append to a base command line).
    // The repeatable ones (--set, --camera, compare's designs) say TakeAll themselves.
    app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    app.failure_message(failureMessage);

    addRunCommand(app, cl.run);
    addCheckCommand(app, cl.check);
    addCompareCommand(app, cl.compare);
    addRenderCommand(app, cl.render);
    addSweepCommand(app, cl.sweep);
    addTrackCommand(app, cl.track);
    addDiagnoseCommand(app, cl.diagnose);
    addMakeCutterCommand(app, cl.makeCutter);
    addExportCommand(app, cl.exportLiggghts);
    addImportCommand(app, cl.importLiggghts);
    app.add_subcommand("version", "print the version (as --version)");
}

}  // namespace

ParseOutcome parseCommandLine(const std::vector<std::string>& args, CommandLine& cl) {
    CLI::App app("", "sandbox");
    buildApp(app, cl);
    ParseOutcome r;
    if (args.empty()) {  // no command: the overview, as an error (nothing was asked for)
        r.exitCode = 2;
        r.error = app.help();
        return r;
    }
    std::vector<const char*> argv{"sandbox"};
    for (const std::string& a : args) argv.push_back(a.c_str());
    try {
        app.parse(int(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {
        std::ostringstream out, err;
        const int code = app.exit(e, out, err);
        r.output = out.str();
        r.error = err.str();
        // CLI11's exit codes (104, 106, 109...) say which kind of error; callers of this program have
        // always had 2 for any bad command line.
        r.exitCode = code == 0 ? 0 : 2;
        return r;
    }
    cl.command = app.get_subcommands().front()->get_name();
    r.run = true;
    return r;
}

int runCommand(const CommandLine& cl) {
    try {
        std::string why;
        if (!bulletPrecisionSelfCheck(&why)) {
            std::fprintf(stderr, "sandbox: Bullet precision self-check failed: %s\n", why.c_str());
            return 3;
        }
        const std::string& c = cl.command;
        if (c == "version") {
            std::printf("%s\n", versionText().c_str());
            return 0;
        }
        if (c == "run") return runScene(cl.run);
        if (c == "check") return checkScene(cl.check);
        if (c == "compare") return compareCommand(cl.compare);
        if (c == "render") return renderCommand(cl.render);
        if (c == "sweep") return sweepCommand(cl.sweep);
        if (c == "track") return trackCommand(cl.track);
        if (c == "diagnose") return diagnoseCommand(cl.diagnose);
        if (c == "make-cutter") return makePartCommand(cl.makeCutter);
        if (c == "export") return exportLiggghts(cl.exportLiggghts);
        if (c == "import") return importLiggghts(cl.importLiggghts);
        std::fprintf(stderr, "sandbox: unknown command '%s'\n", c.c_str());
        return 2;
    } catch (const InputError& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
}

int runCommandLine(int argc, const char* const* argv) {
    CommandLine cl;
    const ParseOutcome p = parseCommandLine(std::vector<std::string>(argv + 1, argv + argc), cl);
    if (!p.output.empty()) std::fputs(p.output.c_str(), stdout);
    if (!p.error.empty()) std::fputs(p.error.c_str(), stderr);
    if (!p.run) return p.exitCode;
    return runCommand(cl);
}

}  // namespace rasp::cli
