#include "cli/params_command.h"

#include "cli/exit_codes.h"
#include "core/params.h"

#include <iostream>

namespace shadelab {

int run_params_command() {
    const LabState defaults;
    std::cout << "Parameters of the lab state (use with --set KEY=VALUE, in state files and lessons):\n\n";
    for (const Param& p : params()) {
        std::cout << "  " << p.name << " (" << p.type_name() << ", default " << p.format(defaults) << ")\n"
                  << "      " << p.meaning << "\n"
                  << "      accepts " << p.accepted() << "\n";
    }
    return kExitOk;
}

}  // namespace shadelab
