// A results directory that a command writes whole (`export`, `convert`): what may be replaced and
// how. An existing --out is replaced only if it is an earlier results directory (nothing of
// anyone else's is lost), never if it holds the store being read, and the swap leaves at every
// instant either the old or the new directory at --out.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace codelevel::results {

// The directory `out_dir` names, lexically normal and without a trailing separator ("theirs/"
// and "./theirs" are "theirs"); throws InputError naming `option` for an empty path, the root, or
// a path ending in "." or "..".
std::filesystem::path output_directory_path(const std::string& out_dir,
                                            const std::string& option = "--out");

// Throws InputError naming `out_dir` unless it is missing, an empty directory, or an earlier
// results directory (runs.csv, study_runs.csv and studies/, nothing but the files of the format
// of reference/results/README.md and a report/ made from them).
void check_replaceable_output(const std::string& out_dir, const std::string& option = "--out");

// Throws InputError naming both unless `out_dir` lies apart from the store at `store_path`: it
// must not be the store, hold it (or a hard link to it), or lie inside the store's path.
void check_output_outside_store(const std::string& out_dir, const std::string& store_path,
                                const std::string& option = "--out");

// Writes a results directory whole: checks `out_dir` with check_replaceable_output, lets `fill`
// write into a new directory beside it (a unique name "<out_dir>.partial-XXXXXX" this call
// creates), then swaps it with out_dir in one step (renameat2 RENAME_EXCHANGE) and removes the
// earlier content. A failed `fill` removes the new directory and leaves out_dir as it was; no
// other name beside out_dir is touched. Throws InputError if the directory cannot be created or
// swapped in.
void replace_directory(const std::string& out_dir,
                       const std::function<void(const std::filesystem::path& partial)>& fill);

}  // namespace codelevel::results
