// The results layer's types the report is made of (results/study_results.h): a study's definition,
// its cells and the stored runs of each, named in the report's namespace. The report reads stores
// only through load_study_results.
#pragma once

#include "results/cell.h"
#include "results/study.h"
#include "results/study_design.h"
#include "results/study_results.h"

namespace codelevel::report {

using results::AgentRun;
using results::Cell;
using results::CellResults;
using results::DiagnosticPoint;
using results::StoredEpisode;
using results::load_study_results;
using results::Study;
using results::StudyDesign;
using results::StudyGridAxis;
using results::StudyResults;

}  // namespace codelevel::report
