// The subcommands of the asip command-line program. Each Add* registers one subcommand on the
// app; the callback does the work through library calls and throws on bad input.
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>

namespace asip::cli {

/// A check the user asked for failed (`evaluate --strict`): the program prints the message
/// and exits 1, where bad input exits 2.
struct CheckFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void AddGenerate(CLI::App& app);
void AddEvaluate(CLI::App& app);
void AddRender(CLI::App& app);
void AddDemo(CLI::App& app);
void AddPlan(CLI::App& app);
void AddBench(CLI::App& app);
void AddImport(CLI::App& app);
/// `import-bag`: a recorded flight as a run (needs the ROS 1 adapter; says so without it).
void AddImportBag(CLI::App& app);
void AddExport(CLI::App& app);
void AddSimulate(CLI::App& app);
void AddInspect(CLI::App& app);
void AddDetect(CLI::App& app);
/// `bench missions` and `bench soak`, on the `bench` subcommand that AddBench made.
void AddBenchMissions(CLI::App& bench);
/// `bench inspect`, on the `bench` subcommand.
void AddBenchInspect(CLI::App& bench);

}  // namespace asip::cli
