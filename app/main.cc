// lynxstack: optimisation-driven control for the MEAM 520 pick-and-stack
// competition. Exceptions are caught only in RunCommandLine (command.h).

#include "command.h"

int main(int argc, char** argv) { return lynxstack::app::RunCommandLine(argc, argv); }
