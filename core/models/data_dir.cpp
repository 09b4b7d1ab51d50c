// data_dir.cpp: the data folder, relative to /proc/self/exe (gltutor runs on Linux only).
#include "core/models/data_dir.h"

namespace gt {

namespace fs = std::filesystem;

std::vector<fs::path> data_dir_candidates() {
#ifdef __EMSCRIPTEN__
    return {"/share/gltutor"};  // the web page's files, packed in at build time (cmake/web.cmake)
#endif
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec || exe.empty()) return {};
    std::vector<fs::path> out;
    fs::path dir = exe.parent_path();
    for (int up = 0; up < 3 && !dir.empty(); ++up) {
        out.push_back(dir / "share" / "gltutor");
        if (dir == dir.root_path()) break;
        dir = dir.parent_path();
    }
    return out;
}

std::optional<fs::path> data_dir() {
    for (const fs::path& d : data_dir_candidates()) {
        std::error_code ec;
        if (fs::is_directory(d / "models", ec)) return d;
    }
    return std::nullopt;
}

}  // namespace gt
