// web_page.h: where the page's tests find the built page (scripts/web.sh's build-web/, or
// GLTUTOR_WEB_DIR) and why they cannot run here (test_web.cpp, test_web_a11y.cpp, test_web_site.cpp).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include "test_helpers.h"

namespace gt::test {

inline std::string web_dir() {
    const char *d = std::getenv("GLTUTOR_WEB_DIR");
    return d ? d : std::string(GLTUTOR_SOURCE_DIR) + "/build-web";
}

// Why the page cannot be tested here, or "".
inline std::string missing() {
    namespace fs = std::filesystem;
    const std::string web = web_dir();
    for (const char *f : {"gltutor.html", "gltutor.js", "gltutor.wasm", "gltutor.data"})
        if (!fs::exists(web + "/" + f))
            return web + "/" + f + " is not built (scripts/web.sh builds it)";
    if (!fs::exists("/usr/bin/chromium"))
        return "no /usr/bin/chromium (Debian's chromium package)";
    if (!fs::exists(std::string(GLTUTOR_SOURCE_DIR) + "/tests/web/node_modules/puppeteer-core"))
        return "no tests/web/node_modules/puppeteer-core (npm ci in tests/web)";
    if (run("node --version").status != 0)
        return "no node";
    return "";
}

} // namespace gt::test
