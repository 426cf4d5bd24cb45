// `ballast`: one executable, one subcommand per job.
#include "commands.hpp"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  CLI::App app{"ballast — DEM of railway ballast with convex polyhedral grains"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ballast 0.1.0");
  int exitCode = 0;
  ballast::apps::addIntersectCommand(app, exitCode);
  ballast::apps::addShapesCommand(app, exitCode);
  ballast::apps::addRunCommand(app, exitCode);
  ballast::apps::addOedometerCommand(app, exitCode);
  ballast::apps::addPlotCommand(app, exitCode);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "ballast: %s\nRun 'ballast --help' for usage.\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ballast: internal error: %s\n", e.what());
    return 1;
  }
  return exitCode;
}
