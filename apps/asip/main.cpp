// asip: plan and fly UAV surface inspections of indoor spaces. The program is thin: every
// subcommand is a few library calls; errors become one line on stderr and exit status 2.
#include <cstdio>
#include <exception>
#include <iostream>

#include "commands.h"
#include "formats/json_util.h"

int main(int argc, char** argv) {
  CLI::App app{
      "asip: adaptive surface inspection planning for UAVs in partially known indoor "
      "spaces"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "asip 0.1.0");
  asip::cli::AddGenerate(app);
  asip::cli::AddPlan(app);
  asip::cli::AddEvaluate(app);
  asip::cli::AddSimulate(app);
  asip::cli::AddInspect(app);
  asip::cli::AddDetect(app);
  asip::cli::AddRender(app);
  asip::cli::AddImport(app);
  asip::cli::AddImportBag(app);
  asip::cli::AddExport(app);
  asip::cli::AddBench(app);
  asip::cli::AddBenchMissions(*app.get_subcommand("bench"));
  asip::cli::AddBenchInspect(*app.get_subcommand("bench"));
  asip::cli::AddDemo(app);
  std::string names;
  bool known = false;
  for (const CLI::App* sub : app.get_subcommands({})) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
    known = known || (argc > 1 && sub->get_name() == argv[1]);
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::cerr << "asip: unknown subcommand '" << asip::Printable(argv[1]) << "' (one of: " << names
              << ")\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "asip: " << asip::Printable(e.what(), 4096) << " (see asip --help)\n";
    return 2;
  } catch (const asip::cli::CheckFailed& e) {
    std::cerr << "asip: " << asip::Printable(e.what(), 4096) << "\n";
    return 1;
  } catch (const std::exception& e) {
    // One line even when a file name or a flag value holds a line break.
    std::cerr << "asip: " << asip::Printable(e.what(), 4096) << "\n";
    return 2;
  }
  return 0;
}
