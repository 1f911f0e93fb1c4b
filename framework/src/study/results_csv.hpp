// results.csv of a study: one row per case, in the order the study lists them.
//
// Columns: case, id, one per axis (the case's value of that key), seed, status, power_kw,
// power_kw_ci95, power_torque_kw, estimate_gap, balls, bond_kw, torque_arm_kw, then gross_kw
// and gross_kw_ci95 when some case's scene names a no-load model ([power] no_load; empty for
// the cases without one), and wall_s. wall_s is last because it is the one column that
// differs between runs of a study.
#pragma once

#include "study/case_outcome.hpp"
#include "study/study_spec.hpp"

#include <string>
#include <vector>

namespace millsim {

// Whether results.csv carries the gross columns: some case's scene names a no-load model.
bool has_gross_columns(const std::vector<StudyCase>& cases);

std::string results_header(const StudySpec& study, bool gross_columns);
std::string results_row(const StudyCase& c, const CaseOutcome& o, bool gross_columns);

// The gross_kw and gross_kw_ci95 fields of a case's row, each with its leading comma; empty
// fields for a case without a no-load model or one that did not finish.
std::string gross_fields(const StudyCase& c, const CaseOutcome& o);

// A CSV field (RFC 4180): quoted when it holds a comma, a quote or a newline, quotes doubled.
std::string csv_field(const std::string& s);

} // namespace millsim
