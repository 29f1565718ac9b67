// REAL values as the store holds them. SQLite turns a bound NaN into NULL, which the NOT NULL
// result columns refuse, so a NaN is stored as its text ("nan", "-nan"; the report's reader and
// results/study_results.cpp read such text back as NaN); every other double is stored as itself.
#pragma once

#include <string>

#include "results/sqlite.h"

namespace codelevel::results {

// Binds `v` to parameter `i`: a REAL, or for a NaN its text.
void bind_real(Stmt& s, int i, double v);

// Column `c` of the current row as a double: a REAL as stored, a text ("nan", "NaN", "-nan", "inf",
// a decimal) as the number it spells, else NaN (hexadecimal text such as "0x10" spells none);
// sqlite3_column_double would read such a text as 0 (or 16).
double stored_real(const Stmt& s, int c);

// `v` as exact text in the form the store gives it back: exact_number, except that a zero has no
// sign (SQLite stores an integral REAL as an integer, so -0.0 reads back as 0.0).
std::string real_text(double v);

// Column `c` of the current row as real_text (a text column is read as a number first, so a stored
// "NaN" and "nan" are the same): equal texts mean equal bits, except that NaNs compare by sign
// only and zeros not at all.
std::string stored_real_text(const Stmt& s, int c);

}  // namespace codelevel::results
