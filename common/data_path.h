// Location of codelevel's data files (MJCF models, presets, studies, paper numbers).
#pragma once

#include <string>

namespace codelevel {

// Absolute path of `relative` under the data root: $CODELEVEL_DATA_DIR if set, else the source
// tree the binary was built from.
std::string data_path(const std::string& relative);

// The code version recorded with every result: git commit at build time + network precision,
// e.g. "5cbe60ac6adf+float32" (cmake/code_version.cmake).
const char* code_version();

}  // namespace codelevel
