// A hypothesis registered before the agents that test it were trained, as a study's [report]
// declares it (reference/studies/README.md, "Report"):
//   [[report.hypothesis]]
//   id = "minimal-above-paper"
//   statement = "PPO-M and TRPO score above the paper's means on Hopper-v2 and Walker2d-v2"
//   cells = ["ppo-m/Hopper-v2", "trpo/Hopper-v2"]   # grid-free cells of the study
//   direction = "above"                            # ours above (or "below") the paper's mean
//   score = "final5"                               # per-agent score of the test
//   held_out_from = 32                             # the test's agents: replicates
//   held_out_agents = 16                           #   held_out_from .. held_out_from + 15
//   registered = "2026-12-22, commit 298e508"      # when, and where the record is
//   family = "session-13"                          # optional: hypotheses Holm-adjusted together
//   test = "cells"                                 # optional: each cell against the paper
//                                                  # ("cells", the default), or "contrast":
//                                                  # cells[0] - cells[1] against the paper's
// The report tests it on the held-out agents only (report/registered_hypotheses.h).
#pragma once

#include <string>
#include <vector>

#include "report/stored_results.h"
#include "stats/scores.h"

namespace codelevel::report {

// One registered hypothesis.
struct HypothesisDeclaration {
  std::string id;                  // unique within the study
  std::string statement;           // the hypothesis in one sentence, as the report prints it
  std::vector<std::string> cells;  // "<algo>/<env>" cells of the study, each with a paper value
  bool above = true;               // true: ours above the paper's mean; false: below
  stats::Score score = stats::Score::final5;  // per-agent score the test uses
  int held_out_from = 0;    // first replicate (0-based agent index) of the test's agents
  int held_out_agents = 0;  // number of consecutive replicates the test uses (>= 2)
  std::string registered;   // when it was registered and where the record is (free text)
  // The family it is Holm-adjusted with: the study's hypotheses with the same name ("" if not
  // declared). A hypothesis registered after others were tested goes in a family of its own, so
  // that it cannot change their adjusted p.
  std::string family;
  // True ("contrast"): the test is of the difference cells[0] - cells[1] (exactly two cells)
  // against the paper's same difference; false ("cells"): of each cell against the paper's mean.
  bool contrast = false;
};

// The `hypothesis` entries of `study`'s [report], in declared order (none if it has none); throws
// InputError naming study.source for a non-array, an unknown or missing key, a wrong type, an id
// used twice, a cell that is not a grid-free cell of the study (or is named twice), a direction
// other than "above"/"below", an unknown score, held_out_from < 0, held_out_agents < 2, a test
// other than "cells"/"contrast", a contrast of other than two cells, or a study without a paper
// table.
std::vector<HypothesisDeclaration> hypothesis_declarations(const Study& study);

}  // namespace codelevel::report
