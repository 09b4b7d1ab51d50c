// test_helpers.h: running the real executables from tests and reading what they wrote.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace gt::test {

struct RunResult {
    int status = -1;  // exit status, or -1 if killed
    std::string out, err;
};

inline std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline std::string temp_dir() {
    static const std::string dir = [] {
        std::string d = std::filesystem::temp_directory_path() / ("gltutor-test-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

// Runs a shell command line with stdout and stderr captured to files.
inline RunResult run(const std::string& cmd) {
    static int n = 0;
    const std::string base = temp_dir() + "/run" + std::to_string(n++);
    const std::string full = cmd + " >" + base + ".out 2>" + base + ".err";
    const int rc = std::system(full.c_str());
    RunResult r;
    r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    r.out = slurp(base + ".out");
    r.err = slurp(base + ".err");
    return r;
}

inline std::string gltutor() { return std::string(GLTUTOR_BINARY_DIR) + "/gltutor"; }

inline void write_text(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

}  // namespace gt::test
