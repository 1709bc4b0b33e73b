// sandbox: the rasp-dem command line (its commands and options: sandbox/cli/command_line.h).
#include "sandbox/cli/command_line.h"

int main(int argc, char** argv) { return rasp::cli::runCommandLine(argc, argv); }
