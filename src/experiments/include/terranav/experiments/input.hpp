#pragma once
// The inputs every experiment and command reads: a scenario or a bare map file.

#include <string>

#include "terranav/navigation/scenario.hpp"

namespace terranav {

/// Loads a scenario or a bare map; throws InputError naming the file and the option it came
/// from when it is missing or a folder.
Scenario loadInput(const std::string& path, const std::string& authors_data_dir,
                   const std::string& option = "MAP_OR_SCENARIO");

/// The scenario's task with this id; InputError naming the input and --task otherwise.
const NavTask& findTask(const Scenario& scenario, const std::string& input, int task_id);

/// A display name for a loaded input: the scenario name, else the file name without folder.
std::string displayName(const Scenario& scenario, const std::string& path);

}  // namespace terranav
