// asip bench: the scenario benchmarks (tsp so far), printing a table and optionally JSON.
#include <iostream>
#include <memory>

#include "commands.h"
#include "io/json_util.h"
#include "io/tsp_bench.h"

namespace asip::cli {

void AddBench(CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "Scenario benchmarks (tables on stdout, --json)");
  bench->require_subcommand(1);
  {
    auto* cmd = bench->add_subcommand("tsp", "TSP solver against TSPLIB instances in DIR");
    struct Args {
      std::string dir, json;
      TspBenchOptions opts;
    };
    auto a = std::make_shared<Args>();
    cmd->add_option("DIR", a->dir, "Folder of *.tsp / *.atsp files and optimal.txt")->required();
    cmd->add_option("--json", a->json, "Also write the figures as JSON (SPEC section 7)");
    cmd->add_option("--time-limit-s", a->opts.time_limit_s, "Time limit per instance, s")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--seed", a->opts.seed, "Solver seed")->capture_default_str();
    cmd->callback([a] {
      const TspBenchReport report = RunTspBench(a->dir, a->opts, &std::cerr);
      PrintTspBenchTable(report, std::cout);
      if (!a->json.empty()) WriteFileAtomic(a->json, TspBenchToJson(report).dump(2) + "\n");
    });
  }
}

}  // namespace asip::cli
