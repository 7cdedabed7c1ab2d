#include "plan_merge_command.h"

#include <filesystem>
#include <string>
#include <vector>

#include "cli_common.h"
#include "plan_command.h"
#include "stsopt/io.h"
#include "stsopt/leg_journal.h"
#include "stsopt/output_directory_lock.h"
#include "stsopt/plan.h"

namespace stsopt::cli {

CLI::App* AddPlanMergeCommand(CLI::App* plan, PlanMergeArguments* args) {
  CLI::App* command = plan->add_subcommand(
      "merge", "Join the shard folders of `stsopt plan --shard I/N` (every I of one N, once "
               "each) into the plan.csv, plan.json, summary.md, figures and report.html one run "
               "writes.");
  command->add_option("shards", args->shards, "The shards' output folders")->required();
  command->add_option("--out", args->out,
                      "Output folder (default results/<bay name>-plan), replaced as a whole; it "
                      "gets the shards' journals too");
  command->add_flag("--no-report", args->no_report,
                    "Do not write OUT/report.html, the interactive HTML report (stsopt report)");
  command->add_flag("--quiet", args->quiet, "No summary on success");
  args->figures.AddTo(command, "Write the plan's files only");
  return command;
}

int RunPlanMerge(const PlanMergeArguments& args) {
  Bay bay;
  BayPlan plan;
  std::string error;
  if (!MergePlanShards(args.shards, &bay, &plan, &error)) return Fail(kExitBadInput, error);
  FigureOptions figures;
  if (!args.figures.ApplyTo(&figures, &error)) return Fail(kExitBadInput, error);
  const std::string out = args.out.empty() ? "results/" + bay.name + "-plan" : args.out;
  if (!CheckReplaceableOutputDirectory(out, &error)) return Fail(kExitOutputFailed, error);
  OutputDirectoryLock lock(out);
  if (!lock.Acquire("stsopt plan merge", &error)) return Fail(kExitOutputFailed, error);
  // The folder's own journal, then the shards': a later unsharded rerun into it finds every leg
  // it found before and every leg of the shards.
  std::vector<std::string> journals{out};
  journals.insert(journals.end(), args.shards.begin(), args.shards.end());
  std::string journal_text;
  if (!JoinedJournals(journals, &journal_text, &error)) return Fail(kExitOutputFailed, error);
  const auto keep_journal = [&](const std::string& staging, std::string* write_error) {
    return WriteFileAtomically((std::filesystem::path(staging) / kLegJournalName).string(),
                               journal_text, write_error);
  };
  return WritePlanFolder(out, bay, plan, "", keep_journal, args.figures, args.no_report,
                         args.quiet);
}

}  // namespace stsopt::cli
