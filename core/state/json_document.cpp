// json_document.cpp: where a field of a document was read, and its errors. Parsing a document
// and the states inside it is the state file's own code (state_json.cpp).
#include "core/state/json_document.h"

#include <algorithm>

namespace gt {

int JsonDocument::line_of(const std::string& path) const {
    const auto it = where.find(path);
    if (it == where.end()) return 1;
    // The offset is just past the value's first character: count the lines before it.
    const size_t pos = std::min(it->second > 0 ? it->second - 1 : 0, text.size());
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

void JsonDocument::fail(const std::string& path, const std::string& what) const {
    if (path.empty()) throw StateError(source + ":1: " + what);  // the document as a whole
    std::string loc = source;
    if (where.count(path)) loc += ":" + std::to_string(line_of(path));
    throw StateError(loc + ": field " + path + ": " + what);
}

std::string describe_json(const nlohmann::json& v) {
    std::string s = v.dump();
    if (s.size() > 40) s = s.substr(0, 37) + "...";
    return s;
}

}  // namespace gt
