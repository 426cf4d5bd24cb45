// Subcommands of the `ballast` executable. Each adds itself to the CLI11 app; its callback stores the
// process exit code in `exitCode` (0 success, 2 bad input or parameters, 1 internal failure).
#pragma once

#include <CLI/CLI.hpp>

namespace ballast::apps {

void addIntersectCommand(CLI::App& app, int& exitCode);
void addShapesCommand(CLI::App& app, int& exitCode);
void addRunCommand(CLI::App& app, int& exitCode);
void addOedometerCommand(CLI::App& app, int& exitCode);
void addPlotCommand(CLI::App& app, int& exitCode);

}  // namespace ballast::apps
