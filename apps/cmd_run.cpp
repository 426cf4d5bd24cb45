// `ballast run SCENE.toml [--threads N] [--out DIR]`: runs a scene file (docs/scene-format.md) stage by
// stage, writing the CSV history and the final state into DIR (default: the scene's name without its
// extension, next to the working directory).
#include "commands.hpp"

#include "ballast/io/files.hpp"
#include "ballast/io/scene.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

namespace ballast::apps {
namespace {

int run(const std::string& file, int threads, std::string out) {
  try {
    const io::Scene scene = io::loadScene(file);
    if (out.empty()) out = std::filesystem::path(file).stem().string();
    std::unique_ptr<solver::Simulation> sim;
    try {
      sim = io::buildSimulation(scene, threads);
    } catch (const std::invalid_argument& e) {
      throw io::InputError(file, 0, e.what());
    }
    std::printf("scene %s: %d grains, %d shapes, %d walls, %zu stages, %d thread(s); output in %s\n", file.c_str(),
                sim->bodies().size(), static_cast<int>(scene.shapes.size()), sim->wallCount(), scene.stages.size(),
                sim->options().threads, out.c_str());
    io::runScene(scene, *sim, out, stdout);
    return 0;
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "ballast run: %s\n", e.what());
    return 2;
  } catch (const io::OutputError& e) {
    std::fprintf(stderr, "ballast run: %s\n", e.what());
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    std::fprintf(stderr, "ballast run: %s\n", e.what());
    return 1;
  }
}

}  // namespace

void addRunCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand("run", "Run a scene file: grains, walls, stages, outputs (docs/scene-format.md)");
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto threads = std::make_shared<int>(0);
  cmd->add_option("scene", *file, "Scene file (TOML)")->required();
  cmd->add_option("--threads", *threads, "Worker threads (default: the scene's, else 1)")->check(CLI::Range(1, 256));
  cmd->add_option("--out", *out, "Output folder (default: the scene file's name without extension)");
  cmd->callback([&exitCode, file, out, threads] { exitCode = run(*file, *threads, *out); });
}

}  // namespace ballast::apps
