#pragma once
// Subcommands of the terranav program. Each lives in its own <name>_command.cpp and registers
// itself on the main App through one function here (called from main.cpp).

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace terranav::apps {

/// `terranav render`: elevation figure with hillshade, overlays, colour bar and axes.
void addRenderCommand(CLI::App& app);
/// `terranav analyze`: terrain analysis summary, optional export of every layer.
void addAnalyzeCommand(CLI::App& app);
/// `terranav follow`: one task with the MPPI path follower, rendered.
void addFollowCommand(CLI::App& app);
/// `terranav navigate`: a task or the route in the closed loop on the map being built.
void addNavigateCommand(CLI::App& app);
/// `terranav sim`: a task, the route or a path on the Bullet plant, with its events.
void addSimCommand(CLI::App& app);
/// `terranav bench table1`: the paper's Table 1 experiment; `command_line` (the program's
/// arguments) goes into the provenance of its results.
void addBenchTable1Command(CLI::App& app, const std::vector<std::string>& command_line);
/// `terranav bench table2`: the paper's closed-loop experiment on sim_world.
void addBenchTable2Command(CLI::App& app, const std::vector<std::string>& command_line);
/// `terranav bench variants`: randomised Table 1 maps, straight-line and global reference.
void addBenchVariantsCommand(CLI::App& app, const std::vector<std::string>& command_line);
/// `terranav bench physics`: the paper's robot claims and critical slope angles in Bullet.
void addBenchPhysicsCommand(CLI::App& app, const std::vector<std::string>& command_line);

/// `terranav study`: a cost-function study from a study file; `study merge`, `study report`.
void addStudyCommand(CLI::App& app, const std::vector<std::string>& command_line);

/// `terranav plan`: one global planning query (grid or OMPL planner), printed and rendered.
void addPlanCommand(CLI::App& app);
/// `terranav map`: elevation mapping from simulated depth scans, compared with the ground truth.
void addMapCommand(CLI::App& app, const std::vector<std::string>& command_line);
/// `terranav fuse`: an elevation map from point cloud files.
void addFuseCommand(CLI::App& app, const std::vector<std::string>& command_line);
/// `terranav bench mapping`: the map-quality experiment (fused maps against the ground truth).
void addBenchMappingCommand(CLI::App& app, const std::vector<std::string>& command_line);
/// `terranav bench ompl`: OMPL benchmark of every registered planner on the authors' maps.
void addBenchOmplCommand(CLI::App& app, const std::vector<std::string>& command_line);

}  // namespace terranav::apps
