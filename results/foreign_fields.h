// Fields of another implementation's CSV logs (results/foreign_runs.h and its format readers): the
// columns and numbers they must have, each error naming the file and line.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "results/csv_text.h"

namespace codelevel::results {

// "<file>:<line>" of record `record`.
std::string foreign_at(const CsvTable& t, std::size_t record);

// The one of `names` (one field's names) that is a column of `t`, or -1; throws InputError
// naming the file if two of them are.
int first_foreign_column(const CsvTable& t, const std::vector<std::string>& names);

// A column that must be there; the InputError lists the names accepted.
int required_foreign_column(const CsvTable& t, const std::vector<std::string>& names);

// A finite number, or an InputError naming the field as `what`.
double finite_foreign_field(const CsvTable& t, std::size_t record, int column, const char* what);

// A whole number >= 1 (written as an integer or as a float such as "1000.0"), or an InputError.
std::int64_t count_foreign_field(const CsvTable& t, std::size_t record, int column,
                                 const char* what);

// True for a field that holds no value: empty, "nan" or "NaN" (pandas writes both for a gap).
bool empty_foreign_field(const std::string& text);

}  // namespace codelevel::results
