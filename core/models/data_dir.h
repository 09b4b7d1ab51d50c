// data_dir.h: where gltutor's data files (the classic OBJ models) are, found relative to the
// running executable so that neither an install prefix nor a build tree is baked into it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gt {

// The folders searched, nearest first: share/gltutor in the executable's directory, its parent
// and its grandparent. That covers PREFIX/bin/gltutor and PREFIX/libexec/gltutor/gltutor-headless
// (both reach PREFIX/share/gltutor) and the build tree, where build/share/gltutor holds a copy
// for build/gltutor and for the tests and benchmarks in build/tests and build/bench.
std::vector<std::filesystem::path> data_dir_candidates();

// The first candidate that holds a models/ folder, if any.
std::optional<std::filesystem::path> data_dir();

}  // namespace gt
