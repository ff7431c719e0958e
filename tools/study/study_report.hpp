#pragma once
// A study's outputs, NAME the study file's name without .yaml:
//   NAME.csv   one row per run (the options, run statistics, the error and each
//              signal's, summaries, energy balance);
//   NAME.md    the resolved options, every run, and per variant and method the
//              tightest setting;
//   NAME.json  the same as data, with the reference run (for the plots);
//   NAME-histories[-CUT].csv  (histories: true) per modal cut, time then every
//              run's derived signals at the reference's sample times, columns
//              "LABEL:SIGNAL:COLUMN" (LABEL "reference", the variant's name,
//              "CASE/NAME" with cases).
#include <map>
#include <string>
#include <vector>

#include "tools/study/study_runs.hpp"

namespace fmbd::tools::study {

std::string csv_text(const Study& st, const StudyResult& res);
std::string markdown_text(const Study& st, const StudyResult& res, const std::map<std::string, std::string>& options);
std::string json_text(const Study& st, const StudyResult& res, const std::map<std::string, std::string>& options);

/// The histories files: file name -> text (none unless st.histories).
std::map<std::string, std::string> histories_texts(const Study& st, const StudyResult& res, const std::string& name);

/// Every file a study may write (checked before any run).
std::vector<std::string> output_names(const Study& st, const std::string& name, bool plot);

}  // namespace fmbd::tools::study
