#pragma once

#include <string>
#include <vector>

#include "app/command_spec.h"

namespace povbench {

// Dispatches `povbench COMMAND ...`; with no command, the main job.
int RunCommand(const std::vector<std::string>& args);

// Every command's name, in the order `povbench help` lists them, and a
// command's declaration (nullptr for an unknown name): the one table of
// app/commands.cc.
std::vector<std::string> CommandNames();
const CommandSpec* FindCommandSpec(const std::string& name);

// One function per command (one file each: app/COMMAND_command.cc); each
// takes the arguments after the command's name, and each command declares
// its usage and options once (its COMMANDCommandSpec), from which both its
// parsing and its help come.

const CommandSpec& RunCommandSpec();
const CommandSpec& MergeCommandSpec();
const CommandSpec& PlannersCommandSpec();
const CommandSpec& GateCommandSpec();
const CommandSpec& TableCommandSpec();
const CommandSpec& PowerCommandSpec();
const CommandSpec& ImportCommandSpec();
const CommandSpec& RenderCommandSpec();
const CommandSpec& ViewCommandSpec();
const CommandSpec& HtmlCommandSpec();
const CommandSpec& ExportCommandSpec();
const CommandSpec& ImportBarnCommandSpec();

// `povbench run FILE... [options]`: runs suites or scenarios.
int RunRunCommand(const std::vector<std::string>& argv);
// `povbench` alone: the paper suite, reports/latest.json, the table.
int RunMainJob(const std::vector<std::string>& argv);
// `povbench merge --out R.json A.json B.json...`: joins shards.
int RunMergeCommand(const std::vector<std::string>& argv);
// `povbench planners [--plugin lib.so]`: planners and their parameters.
int RunPlannersCommand(const std::vector<std::string>& argv);
// `povbench gate --baseline B.json R.json [--rules G.json]`: exit 1 on a
// regression.
int RunGateCommand(const std::vector<std::string>& argv);
// `povbench table R.json... [--format md|csv|latex] [--layout long|wide]`.
int RunTableCommand(const std::vector<std::string>& argv);
// `povbench power R.json [--effect D] [--alpha A] [--power P] [--format
// md|csv|json]`: start/goal pairs needed to detect each two planners'
// difference in success rate (report/power.h).
int RunPowerCommand(const std::vector<std::string>& argv);
// `povbench export --barn R.json [--planner P] [--out results.txt]`: a
// report's BARN trials as the lines BARN's report_test.py reads.
int RunExportCommand(const std::vector<std::string>& argv);
// `povbench import WORLD.world [--barn] [--path path_N.npy] --out
// SCENARIO.json`: a scenario from a Gazebo world's static cylinders and
// boxes, with the BARN protocol's pair and limits under --barn and BARN's
// reference length (for the BARN score) from --path.
int RunImportCommand(const std::vector<std::string>& argv);
// `povbench import-barn CHECKOUT --out DIR`: every world of a BARN
// checkout, and the suites that run them.
int RunImportBarnCommand(const std::vector<std::string>& argv);
// `povbench render map|tick|video|scenario ...`: top-down maps with
// trajectories, the planning image of a tick, episode videos; episodes are
// run again from the report's echo of its suite (runs are deterministic),
// so a failed episode renders straight from the report line that names it.
int RunRenderCommand(const std::vector<std::string>& argv);
// `povbench html R.json... --out results.html`: the results page
// (report/html_page.h).
int RunHtmlCommand(const std::vector<std::string>& argv);
// `povbench view SCENARIO.json --pose x,y,yaw --out DIR`: what the camera
// sees with the robot's body origin at the pose.
int RunViewCommand(const std::vector<std::string>& argv);

}  // namespace povbench
