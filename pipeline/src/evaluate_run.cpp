// EvaluateRunFolder: read, load the world, evaluate.
#include "marsupial/pipeline/evaluate_run.hpp"

#include <optional>

#include "marsupial/eval/run_folder.hpp"
#include "marsupial/pipeline/load_world.hpp"

namespace marsupial::pipeline {

eval::Evaluation EvaluateRunFolder(const std::filesystem::path& dir) {
  const eval::RunFolder run = eval::LoadRunFolder(dir);
  std::optional<maps::World> world;
  if (!run.config.map.path.empty()) world = LoadWorld(run.config);
  return eval::EvaluateRun(run, world ? &*world : nullptr);
}

}  // namespace marsupial::pipeline
