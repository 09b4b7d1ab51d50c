// site_paths.cpp: the rules of site_paths.h.
#include "app/web/site_paths.h"

#include <algorithm>
#include <cctype>
#include <vector>

#include "core/lessons/lesson.h"

namespace gt::web {

namespace {

const char* const kLegal = "legal: a .json file in a folder under the page's own, as lessons/week3.json, or a "
                           "name, as week3 (lessons/week3.json)";

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// %XX decoded once; a '%' not followed by two hex digits stays.
std::string percent_decoded(const std::string& s) {
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size() && hex_digit(s[i + 1]) >= 0 && hex_digit(s[i + 2]) >= 0) {
            out += static_cast<char>(hex_digit(s[i + 1]) * 16 + hex_digit(s[i + 2]));
            i += 2;
        } else {
            out += s[i];
        }
    }
    return out;
}

bool has_scheme(const std::string& s) {
    const size_t colon = s.find(':');
    if (colon == std::string::npos || colon == 0) return false;
    return std::all_of(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(colon), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.';
    });
}

bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

SiteLessonPath refuse(const std::string& asked, const std::string& why) {
    return {"", "", "?lesson=" + asked + ": " + why + "; " + kLegal};
}

}  // namespace

SiteLessonPath site_lesson_path(const std::string& asked) {
    if (asked.empty()) return refuse(asked, "names no lesson");
    if (asked.size() > kMaxSiteLessonChars)
        return {"", "", "?lesson=" + asked.substr(0, 40) + "...: " + std::to_string(asked.size()) +
                            " characters; legal: at most " + std::to_string(kMaxSiteLessonChars)};
    // The query was decoded once already: what is still encoded was encoded twice, to get past
    // a check like this one. Both spellings must pass.
    const std::string decoded = percent_decoded(asked);
    if (decoded.find('%') != std::string::npos && decoded != asked)
        return refuse(asked, "percent-encoded twice");
    for (const std::string& s : {asked, decoded}) {
        if (has_scheme(s) || s.rfind("//", 0) == 0 || s.rfind("\\\\", 0) == 0)
            return refuse(asked, "another site's address: a lesson is a file of this page's own site");
        if (s[0] == '/' || s[0] == '\\') return refuse(asked, "an absolute path");
        if (s.find('\\') != std::string::npos) return refuse(asked, "a backslash");
    }
    std::vector<std::string> parts;
    for (size_t start = 0;;) {
        const size_t slash = decoded.find('/', start);
        parts.push_back(decoded.substr(start, slash == std::string::npos ? std::string::npos : slash - start));
        if (slash == std::string::npos) break;
        start = slash + 1;
    }
    for (const std::string& p : parts) {
        if (p == "..") return refuse(asked, "goes above the page's folder");
        if (p.empty() || p == ".") return refuse(asked, "an empty or \".\" part in the path");
        for (char c : p)
            if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.')
                return refuse(asked, std::string("the character '") + (c >= 32 && c < 127 ? std::string(1, c) : "?") +
                                         "'");
    }
    if (parts.size() == 1 && !ends_with(decoded, ".json")) {
        SiteLessonPath r{"lessons/" + decoded + ".json", "", ""};
        const auto& names = builtin_lesson_names();
        if (std::find(names.begin(), names.end(), decoded) != names.end()) r.builtin = decoded;
        return r;
    }
    if (!ends_with(decoded, ".json") || decoded.size() == 5) return refuse(asked, "not a .json file");
    return {decoded, "", ""};
}

std::string progress_key(const std::string& source, const std::string& title) {
    return "gltutor-lesson-progress:" + source + "\n" + title;
}

}  // namespace gt::web
