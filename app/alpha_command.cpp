#include "alpha_command.h"

#include <cmath>
#include <cstdio>

#include "cli_common.h"
#include "stsopt/io.h"
#include "stsopt/scenario.h"

namespace stsopt::cli {

CLI::App* AddAlphaCommand(CLI::App* app, AlphaArguments* args) {
  CLI::App* command = app->add_subcommand(
      "alpha", "Print the alpha at which alpha * t_f / time_scale + (1 - alpha) * E / "
               "energy_scale is proportional to what the move costs, for a price of crane time "
               "and a price of energy (in one currency), with the scenario's objective scales.");
  command->add_option("scenario", args->scenario, "Scenario JSON file or a built-in name")
      ->required();
  command->add_option("--time-price", args->time_price,
                      "What an hour of crane time costs (labour, equipment, the ship waiting)")
      ->required();
  command->add_option("--energy-price", args->energy_price, "What a kWh from the grid costs")
      ->required();
  return command;
}

int RunAlpha(const AlphaArguments& args) {
  Scenario scenario;
  std::string error;
  if (!LoadScenario(args.scenario, &scenario, &error)) return Fail(kExitBadInput, error);
  if (!(std::isfinite(args.time_price) && args.time_price > 0))
    return Fail(kExitBadInput, "--time-price: must be a price > 0 per hour");
  if (!(std::isfinite(args.energy_price) && args.energy_price > 0))
    return Fail(kExitBadInput, "--energy-price: must be a price > 0 per kWh");
  const double per_second = args.time_price / 3600.0, per_joule = args.energy_price / 3.6e6;
  const double alpha = AlphaForPrices(scenario.objective, per_second, per_joule);
  std::printf("alpha %.6g\n", alpha);
  std::printf("  %s: time_scale %.6g s, energy_scale %.6g J (%.6g kWh); a crane second at %.6g "
              "and a kWh at %.6g make the cost %.6g per unit of the objective\n",
              scenario.name.c_str(), scenario.objective.time_scale,
              scenario.objective.energy_scale, scenario.objective.energy_scale / 3.6e6,
              per_second, args.energy_price,
              per_second * scenario.objective.time_scale / alpha);
  return kExitSolved;
}

}  // namespace stsopt::cli
