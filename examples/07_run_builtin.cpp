// Example 07: plan, fly and evaluate the built-in corridor world with the pipeline, as
// `marsupial run --world corridor` does, and print where each stage left its files.
#include <filesystem>
#include <iostream>

#include "marsupial/pipeline/builtin_scenario.hpp"
#include "marsupial/pipeline/load_world.hpp"
#include "marsupial/pipeline/run.hpp"

int main() {
  using namespace marsupial;  // NOLINT(google-build-using-namespace): a short example
  Scenario scenario = pipeline::BuiltinScenario("corridor");
  scenario.seed = 3;
  scenario.Validate();
  const maps::World world = pipeline::LoadWorld(scenario);

  pipeline::RunOptions options;
  options.output_dir = std::filesystem::temp_directory_path() / "marsupial_example_07";
  options.on_stage = [](eval::RunStage stage, bool began, const std::string& line) {
    if (!began) std::cout << eval::ToString(stage) << ": " << line << "\n";
  };
  const pipeline::RunResult result = pipeline::Run(scenario, world, options);
  std::cout << (result.ok ? "ok" : "not ok: " + result.reason) << "\n";
  for (const std::filesystem::path& file : result.files) std::cout << "  " << file.string() << "\n";
  return result.ok ? 0 : 1;
}
