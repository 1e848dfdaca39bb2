#include "cli/params_command.h"

#include "cli/exit_codes.h"
#include "core/params.h"

#include <CLI/CLI.hpp>
#include <iostream>

namespace shadelab {

namespace {

struct ParamsOptions {};  // none

// `params` has no options: only words CLI11 could not place can be wrong.
struct ParamsArguments {
    void add_to(CLI::App&) {}
    ParamsOptions read(const CLI::App& app, std::vector<std::string>& errors) const {
        report_left_over(app, "params takes no arguments", errors);
        return {};
    }
};

int list_params(const ParamsOptions&) {
    const LabState defaults;
    std::cout << "Parameters of the lab state (use with --set KEY=VALUE, in state files and lessons):\n\n";
    for (const Param& p : params()) {
        std::cout << "  " << p.name << " (" << p.type_name() << ", default " << p.format(defaults) << ")\n"
                  << "      " << p.meaning << "\n"
                  << "      accepts " << p.accepted() << "\n";
    }
    return kExitOk;
}

}  // namespace

Subcommand add_params_command(CLI::App& shadelab) {
    return add_subcommand<ParamsArguments>(shadelab, "params", "list every state parameter, its values and meaning",
                                           list_params);
}

}  // namespace shadelab
