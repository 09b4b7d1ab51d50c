// builtin_lessons.cpp: the registry of the lessons compiled in (one file each beside it).
#include "core/lessons/builtin_lessons.h"

namespace gt {

const std::vector<BuiltinLesson>& builtin_lessons() {
    static const std::vector<BuiltinLesson> all = {{"lecture11", lecture11_json()}};
    return all;
}

}  // namespace gt
