#pragma once

namespace shadelab {

// Exit statuses of every shadelab subcommand.
enum ExitCode : int {
    kExitOk = 0,
    kExitFailure = 1,   // the program could not do its job (no GL context, a shader error)
    kExitBadInput = 2,  // the user asked for something invalid; the message says what
};

}  // namespace shadelab
