// Reading and writing scenario files (schema: docs/scenario.md).
#pragma once

#include <filesystem>
#include <string>

#include "marsupial/mission/scenario.hpp"

namespace marsupial {

/// Reads and validates a scenario file. Relative paths (map files, and the `file` references of
/// the start, goal and workspace blocks) resolve against the file's folder and come back absolute.
/// Throws InputError naming the file, line, field, value and rule.
Scenario LoadScenario(const std::filesystem::path& path);

/// As LoadScenario, from text; `source` names it in errors and its folder anchors relative paths.
Scenario ParseScenario(const std::string& yaml_text, const std::filesystem::path& source);

/// The fully resolved scenario as YAML: every field with its value, defaults included, in the
/// schema ParseScenario reads (start, goal and workspace written as values, not file references).
std::string FormatScenario(const Scenario& scenario);

/// Sets the field at dotted path `path` ("planner.iterations", "sim.step") of `scenario` to the
/// YAML value `value_yaml` (a scalar, or a flow sequence for a vector). Does not validate the
/// scenario. Throws InputError naming the field, without a source, for an unknown field or a
/// value of the wrong kind.
void SetScenarioField(Scenario& scenario, const std::string& path, const std::string& value_yaml);

/// Writes FormatScenario(scenario) to `path` atomically; throws std::runtime_error on I/O failure.
void SaveScenario(const std::filesystem::path& path, const Scenario& scenario);

}  // namespace marsupial
